// The in-memory form of a case file (format v1, docs/case-format.md). Read by `talus gencase`
// and again by `talus run` from the copy of the XML that case.h5 carries, so both see the same
// validated definition.
#pragma once
#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/rigid_body_def.hpp"
#include "core/xml_elem.hpp"

namespace tinyxml2 {
class XMLDocument;
}

namespace talus {

enum class ShapeKind { Box, Circle, Polygon };
enum class FillMode { Solid, Shell };

struct GeometryCmd {
  ShapeKind shape = ShapeKind::Box;
  bool carve = false;         // remove particles inside instead of filling
  int material = -1;          // index into CaseDef::materials; -1 for carve
  std::vector<int> carve_only;  // carve only these materials (empty: all)
  FillMode fill = FillMode::Solid;
  double thickness = 0;       // shell thickness (m)
  Eigen::Vector3d lo{0, 0, 0}, hi{0, 0, 0};  // box
  unsigned open_faces = 0;    // box shell: bit 2d = min face along d open, 2d+1 = max face
  Eigen::Vector3d center{0, 0, 0};
  double radius = 0;          // circle / sphere
  std::vector<Eigen::Vector2d> polygon;
  Eigen::Vector3d vel{0, 0, 0};  // initial velocity of the particles it makes
  // A fill of a rigid-body material (a rock) makes one body: its index (in fill order), name,
  // total mass (0: from the material's density) and initial angular velocity (2D: z only).
  int body = -1;
  std::string body_name;
  double body_mass = 0;
  Eigen::Vector3d omega{0, 0, 0};
  std::string where;          // file:line: <element>, for errors found later
};

enum class ProbeKind { Point, Material, Front, Energy, Force };

struct ProbeDef {
  ProbeKind kind = ProbeKind::Point;
  std::string name;
  Eigen::Vector3d pos{0, 0, 0};
  std::vector<std::string> vars;  // point probes: vel, rho, p
  double radius = 0;              // material probes: particles within radius of pos at t = 0
  int material = -1;              // front, energy: which material (-1 all continuum); force: the wall
  int axis = 0;                   // front probes: 0 x, 1 y, 2 z
  double sign = 1;                // front probes: +1 the largest coordinate, -1 the smallest
  std::string where;
};

struct CaseDef {
  std::string file;  // path of the XML, for messages
  std::string name;
  std::string xml_text;  // the whole case file, embedded in case.h5
  Constants constants;
  std::vector<MaterialDef> materials;
  std::vector<GeometryCmd> geometry;
  int num_bodies = 0;  // fills of rigid-body materials (GeometryCmd::body = 0 .. num_bodies-1)
  std::string geometry_where;  // the <geometry> element, for errors about the whole fill
  bool domain_given = false;
  Eigen::Vector3d domain_lo{0, 0, 0}, domain_hi{0, 0, 0};
  bool periodic_x = false;  // <domain periodic="x">: the x extent is a period
  Execution execution;
  std::vector<ProbeDef> probes;
  std::vector<BodyMotion> motions;  // <motion>: prescribed motions of rigid bodies
  std::shared_ptr<tinyxml2::XMLDocument> doc;  // keeps MaterialDef::elem alive

  int material_index(const std::string& name) const;
};

// Reads and validates a case. Throws InputError("file:line: <element>: ...") on any problem.
CaseDef read_case_file(const std::string& path);
CaseDef read_case_text(const std::string& text, const std::string& file_label);

}  // namespace talus
