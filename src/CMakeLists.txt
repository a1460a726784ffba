# Layers, dependencies pointing down (docs/design.md):
#   app -> run, post -> io, case -> physics modules -> core
add_library(talus_core STATIC
  core/xml_elem.cpp
  core/registry.cpp
  core/solid.cpp
  core/simulation.cpp)
target_include_directories(talus_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(talus_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX tinyxml2::tinyxml2)
target_compile_definitions(talus_core PUBLIC TALUS_VERSION="${PROJECT_VERSION}")

# Physics modules: each directory builds talus_module_<name> and defines register_<name>().
set(_register_decls "")
set(_register_calls "")
foreach(mod IN LISTS TALUS_MODULES)
  add_subdirectory(${mod})
  string(APPEND _register_decls "void register_${mod}(Registry& r);\n")
  string(APPEND _register_calls "  register_${mod}(r);\n")
endforeach()
configure_file(core/builtin_modules.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_modules.cpp @ONLY)

add_library(talus_lib STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_modules.cpp
  case/case_reader.cpp
  case/xml_well_formed.cpp
  case/particle_generator.cpp
  io/h5.cpp
  io/case_file.cpp
  io/snapshot.cpp
  io/run_summary.cpp
  run/probes.cpp
  run/run_driver.cpp
  run/sweep.cpp
  post/measure.cpp
  post/vtk_export.cpp
  post/slope_stability.cpp)
target_include_directories(talus_lib PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(talus_lib PUBLIC talus_core ${HDF5_C_LIBRARIES} EXPAT::EXPAT
                      PRIVATE nlohmann_json::nlohmann_json)
# The build that run.json names: the commit when CMake configured the build (none outside git),
# the build type and the compiler. Only run_summary.cpp sees them, so a new commit rebuilds one file.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE TALUS_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_source_files_properties(io/run_summary.cpp PROPERTIES COMPILE_DEFINITIONS
  "TALUS_GIT_DESCRIBE=\"${TALUS_GIT_DESCRIBE}\";TALUS_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";TALUS_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
foreach(mod IN LISTS TALUS_MODULES)
  target_link_libraries(talus_lib PUBLIC talus_module_${mod})
endforeach()

add_executable(talus app/main.cpp app/args.cpp app/wait_policy.cpp)
target_link_libraries(talus PRIVATE talus_lib)
set_target_properties(talus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
