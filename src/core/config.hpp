// Case settings that the core and the physics modules read: constants, the material table and
// the execution parameters. Filled by the case reader (src/case), never by the modules.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/kernel.hpp"
#include "core/xml_elem.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace talus {

// Continuum particles belong to a physics module (fluid, soil); solid particles (walls and
// rigid bodies such as rocks) carry extrapolated values for their continuum neighbours.
enum class MaterialKind { Continuum, Solid };

struct MaterialDef {
  std::string name;
  std::string tag;     // element name in <materials>: fluid, wall, ...
  std::string module;  // module that owns it ("fluid/wcsph"); empty for core solids
  MaterialKind kind = MaterialKind::Continuum;
  double density = 0;  // reference density for the particle mass (0 for walls)
  bool rigid_body = false;  // each geometry fill of this (solid) material is one rigid body
  const tinyxml2::XMLElement* elem = nullptr;  // the module reads its parameters from it
  std::string file;    // case file, for the module's error messages
  XmlElem xml() const { return XmlElem(elem, &file); }
};

struct Constants {
  int dim = 2;
  Eigen::Vector3d gravity{0, -9.81, 0};  // z = 0 in 2D
  double dp = 0;
  double hdp = 1.5;  // h = hdp * dp
  KernelKind kernel = KernelKind::WendlandC2;
  double cfl = 0.2;
  double h() const { return hdp * dp; }
};

struct Execution {
  double tmax = 1;
  double tout = 0.1;
  std::string integrator = "symplectic";
  double dtmin = 1e-9;
  double dtmax = 1e-2;
  double dtini = 0;             // 0: from the CFL conditions at t = 0
  double probe_every = 0;       // 0: every step
  double progress_every = 2.0;  // wall seconds between progress lines on stderr
  bool vtk = false;             // also write a VTU per snapshot while running
  double bodies_every = 0;      // bodies.csv interval; 0: the probes' `every`, else tout / 10
};

}  // namespace talus
