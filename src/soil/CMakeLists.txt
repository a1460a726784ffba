# Pure soil laws (Drucker-Prager), and the soil/drucker-prager module built on them.
add_library(talus_soil_laws STATIC drucker_prager.cpp)
target_link_libraries(talus_soil_laws PUBLIC talus_core)

# The <soil> parameters and the constitutive models, each registered by name
# (soil/soil_model.hpp).
add_library(talus_soil_models STATIC soil_params.cpp soil_model.cpp models/builtin_models.cpp
            models/stress_update.cpp models/drucker_prager_models.cpp models/mu_i.cpp models/dp_softening.cpp)
target_link_libraries(talus_soil_models PUBLIC talus_soil_laws)

add_library(talus_module_soil STATIC soil_module.cpp soil_materials.cpp)
target_link_libraries(talus_module_soil PUBLIC talus_soil_models)
