// How a Drucker-Prager-family model keeps the stress on or inside its cone, the `plasticity`
// attribute of <soil> (docs/case-format.md, "Plasticity").
#pragma once
#include "core/xml_elem.hpp"

namespace talus::soil {

enum class SoilPlasticity {
  BuiRate,           // "bui-rate": Bui 2008 rate form, then tension cracking + scaling
  ReturnBui,         // "return-bui": elastic Jaumann trial, then tension cracking + scaling
  ReturnConsistent,  // "return-consistent": elastic trial, closest-point return
};

const char* plasticity_name(SoilPlasticity p);
SoilPlasticity parse_plasticity(const XmlElem& e);  // the attribute, default bui-rate

}  // namespace talus::soil
