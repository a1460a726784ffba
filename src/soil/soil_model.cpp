#include "soil/soil_model.hpp"

#include <map>
#include <mutex>

#include "core/errors.hpp"

namespace talus::soil {

void register_builtin_soil_models();  // soil/models/builtin_models.cpp

namespace {

std::map<std::string, SoilModelType>& table() {
  static std::map<std::string, SoilModelType> t;
  return t;
}

void ensure_builtins() {
  static std::once_flag once;
  std::call_once(once, register_builtin_soil_models);
}

}  // namespace

void register_soil_model(SoilModelType t) {
  const std::string name = t.name;
  if (!table().emplace(name, std::move(t)).second)
    throw std::logic_error("soil model '" + name + "' registered twice");
}

const SoilModelType* find_soil_model(const std::string& name) {
  ensure_builtins();
  const auto it = table().find(name);
  return it == table().end() ? nullptr : &it->second;
}

std::vector<std::string> soil_model_names() {
  ensure_builtins();
  std::vector<std::string> out;
  for (const auto& kv : table()) out.push_back(kv.first);
  return out;
}

}  // namespace talus::soil
