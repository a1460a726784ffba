#include "core/solid.hpp"

#include "core/registry.hpp"

namespace talus {

WallParams parse_wall(const XmlElem& e) {
  WallParams w;
  e.str("name");
  w.noslip = e.choice("slip", "noslip", {"noslip", "freeslip"}) == "noslip";
  e.only_children({});
  e.finish();
  return w;
}

void register_core_materials(Registry& r) {
  r.add(MaterialType{"wall", "", MaterialKind::Solid, [](const XmlElem& e, const Constants&) {
                       parse_wall(e);
                       return 0.0;
                     },
                     false, {}, {}, {}});
}

}  // namespace talus
