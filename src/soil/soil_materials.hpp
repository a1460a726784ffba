// The checks across the <soil> materials of one case (soil_materials.cpp).
#pragma once
#include <vector>

#include "core/xml_elem.hpp"
#include "soil/soil_params.hpp"

namespace talus {

// `where`: the materials' elements, `ps`: their parameters, `dkd`: the case runs
// integrator="dkd". Fails on the offending element (file:line).
void check_soil_set(const std::vector<XmlElem>& where, const std::vector<SoilParams>& ps, bool dkd);

}  // namespace talus
