# Module rigid/bodies: rocks as rigid bodies of solid particles, moved by the continuum's
# reactions and gravity (Newton-Euler; rigid_motion.hpp). The pure laws (talus_rigid_laws) are
# built by src/CMakeLists.txt whatever TALUS_MODULES says.
add_library(talus_module_rigid STATIC rock_params.cpp bodies_module.cpp)
target_link_libraries(talus_module_rigid PUBLIC talus_rigid_laws)
