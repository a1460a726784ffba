// The soil models built into Talus. A new model adds its file to src/soil/CMakeLists.txt and
// one line here (docs/design.md, "Adding a soil model").
namespace talus::soil {

void register_drucker_prager_model();  // drucker_prager_models.cpp
void register_mu_i_model();            // mu_i.cpp
void register_dp_softening_model();    // dp_softening.cpp

void register_builtin_soil_models() {
  register_drucker_prager_model();
  register_mu_i_model();
  register_dp_softening_model();
}

}  // namespace talus::soil
