cmake_minimum_required(VERSION 3.25)
project(Talus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TALUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TALUS_SANITIZE_FULL "With TALUS_SANITIZE: every ASan and UBSan check (slower)" OFF)
option(TALUS_NATIVE "Optimise for the build machine's CPU (-march=native)" OFF)
option(TALUS_LTO "Link-time optimisation in Release builds (docs/performance.md, step 8)" ON)
option(TALUS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TALUS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; the fuzz preset)" OFF)
# Physics modules: each is a plug-in; a build without one has no trace of it (docs/design.md).
set(TALUS_MODULES "fluid;soil;rigid" CACHE STRING "Physics modules to build (semicolon-separated)")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tinyxml2 REQUIRED)
# expat checks that a case is well-formed XML, which TinyXML2 does not (src/case/xml_well_formed.hpp).
find_package(EXPAT REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# run.json, the machine-readable run summary (src/io/run_summary.cpp).
find_package(nlohmann_json 3.9 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(TALUS_NATIVE)
  add_compile_options(-march=native)
endif()
if(TALUS_LTO)
  # Lets the soil law's small pure functions (src/soil/drucker_prager.cpp) inline into the
  # module's loops; results bitwise the same (docs/performance.md, step 8).
  include(CheckIPOSupported)
  check_ipo_supported(RESULT talus_ipo_ok OUTPUT talus_ipo_msg LANGUAGES CXX)
  if(talus_ipo_ok)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
  else()
    message(STATUS "TALUS_LTO: link-time optimisation not supported here: ${talus_ipo_msg}")
  endif()
endif()
if(TALUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(NOT TALUS_SANITIZE_FULL)
    # The checks that make the sanitized verification tests fit CI (docs/validation.md,
    # "Sanitizers"): ASan's stack redzones and UBSan's per-access checks (alignment, null,
    # object-size, pointer-overflow, vptr) cost 7.6x and 3.9x on a soil column against 2.6x and
    # 1.4x without them. Heap and global bounds, use-after-free, leaks and the arithmetic UBSan
    # checks stay on; TALUS_SANITIZE_FULL=ON restores the rest for by-hand runs.
    add_compile_options(--param=asan-stack=0 -fno-sanitize-address-use-after-scope
                        -fno-sanitize=alignment,null,object-size,pointer-overflow,vptr)
  endif()
endif()

if(TALUS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TALUS_FUZZ needs clang (libFuzzer); use the fuzz preset")
  endif()
  # Everything gets the coverage the fuzzer steers by, and ASan + UBSan to catch what it finds.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)

if(TALUS_FUZZ)
  # The fuzz target runs the case reader only (read_case_text and the material parsers). The
  # physics loops and the output code it links but never executes are compiled at -O0, which
  # takes a fraction of -O1's time for these template-heavy files (the soil module alone took
  # 144 s of a 280 s fuzz build on 2 cores).
  foreach(f soil/soil_module.cpp fluid/wcsph_module.cpp rigid/bodies_module.cpp)
    get_filename_component(d src/${f} DIRECTORY)
    set_source_files_properties(src/${f} DIRECTORY ${d} PROPERTIES COMPILE_OPTIONS -O0)
  endforeach()
  set_source_files_properties(src/rigid/dem_contacts.cpp src/rigid/rigid_motion.cpp
    src/core/simulation.cpp src/io/snapshot.cpp src/io/run_summary.cpp src/run/run_driver.cpp src/run/probes.cpp
    src/run/sweep.cpp src/post/measure.cpp src/post/vtk_export.cpp
    DIRECTORY src PROPERTIES COMPILE_OPTIONS -O0)
  add_executable(fuzz_case_reader tests/fuzz/fuzz_case_reader.cpp)
  target_link_libraries(fuzz_case_reader PRIVATE talus_lib)
  target_link_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer)
endif()

if(TALUS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
