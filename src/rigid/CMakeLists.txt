# Module rigid/bodies: rocks as rigid bodies of solid particles, moved by the continuum's
# reactions and gravity (Newton-Euler; rigid_motion.hpp). The pure laws (talus_rigid_laws: mass
# properties, rigid motion, shapes, DEM contacts, prescribed motion; README.md) are a library of
# their own for the unit tests; like the module, they are built only when TALUS_MODULES names
# rigid, so a build without it holds no rigid-body code.
add_library(talus_rigid_laws STATIC mass_properties.cpp body_mass.cpp rigid_motion.cpp body_shape.cpp
  contact_law.cpp dem_contacts.cpp prescribed_motion.cpp)
target_link_libraries(talus_rigid_laws PUBLIC talus_core)
add_library(talus_module_rigid STATIC rock_params.cpp bodies_module.cpp)
target_link_libraries(talus_module_rigid PUBLIC talus_rigid_laws)
