// Case format v1 reader: <talus version="1" name dim> with <constants>, <materials>,
// <geometry>, <domain>, <execution>, <probes>, <output>, <motion>. Every element and attribute
// is checked; the first problem ends the read with "file:line: <element>: what was expected".
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "case/case_def.hpp"
#include "case/xml_well_formed.hpp"
#include "core/errors.hpp"
#include "core/module.hpp"
#include "core/registry.hpp"

namespace talus {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

Eigen::Vector3d to3(const std::vector<double>& v) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < v.size() && i < 3; ++i) out[i] = v[i];
  return out;
}

void read_constants(const XmlElem& e, Constants& c) {
  const int D = c.dim;
  std::vector<double> gdef(D, 0.0);
  gdef[D - 1] = -9.81;
  c.gravity = to3(e.vec("gravity", D, gdef));
  c.dp = e.num_in("dp", std::nullopt, 0, kInf, true);
  c.hdp = e.num_in("hdp", 1.5, 1.0, 3.0);
  c.kernel = kernel_from_name(e.choice("kernel", "wendland", {"wendland", "cubic"}));
  c.cfl = e.num_in("cfl", 0.2, 0, 1, true);
  e.only_children({});
  e.finish();
}

void read_materials(const XmlElem& e, CaseDef& cd) {
  const Registry& reg = Registry::instance();
  e.finish();
  for (const XmlElem& m : e.children()) {
    const MaterialType* type = reg.material(m.tag());
    if (!type) {
      std::string list;
      for (const auto& t : reg.material_tags()) list += (list.empty() ? "<" : ", <") + t + ">";
      m.fail("unknown material type in this build, expected one of " + list);
    }
    MaterialDef md;
    md.name = m.str("name");
    // Names are referred to in lists (only="a,b"), so they hold no separators.
    if (md.name.empty() || md.name.find_first_of(", \t\"") != std::string::npos)
      m.fail("attribute 'name': use a non-empty name without spaces, commas or quotes");
    if (cd.material_index(md.name) >= 0) m.fail("material '" + md.name + "' is defined twice");
    // Refuse a second material of a one-per-case type here, with its line, not at `talus run`.
    if (type->one_per_case)
      for (const auto& other : cd.materials)
        if (other.tag == type->tag)
          m.fail("case format v1 allows one <" + type->tag + "> material per case ('" +
                 other.name + "' is already one)");
    md.tag = type->tag;
    md.module = type->module;
    md.kind = type->kind;
    md.rigid_body = static_cast<bool>(type->body_mass);
    md.density = type->parse(m, cd.constants);
    md.elem = m.raw();
    md.file = cd.file;
    cd.materials.push_back(std::move(md));
  }
  if (cd.materials.empty()) e.fail("no materials defined");
  if (cd.materials.size() > 65535) e.fail("too many materials");
}

int material_ref(const XmlElem& e, const CaseDef& cd, const std::string& name) {
  const int m = cd.material_index(name);
  if (m < 0) {
    std::string list;
    for (const auto& md : cd.materials) list += (list.empty() ? "" : ", ") + md.name;
    e.fail("unknown material '" + name + "', defined materials: " + list);
  }
  return m;
}

unsigned open_faces(const XmlElem& e, int D) {
  unsigned bits = 0;
  for (const auto& f : e.names("open", "")) {
    int b = -1;
    if (f == "left") b = 0;
    else if (f == "right") b = 1;
    else if (D == 2 && f == "bottom") b = 2;
    else if (D == 2 && f == "top") b = 3;
    else if (D == 3 && f == "front") b = 2;
    else if (D == 3 && f == "back") b = 3;
    else if (D == 3 && f == "bottom") b = 4;
    else if (D == 3 && f == "top") b = 5;
    if (b < 0)
      e.fail("attribute 'open': unknown face '" + f + "', expected " +
             (D == 2 ? "left, right, bottom, top" : "left, right, front, back, bottom, top"));
    bits |= 1u << b;
  }
  return bits;
}

GeometryCmd read_shape(const XmlElem& e, CaseDef& cd) {
  const int D = cd.constants.dim;
  GeometryCmd g;
  g.where = e.where();
  const std::string tag = e.tag();
  if (tag == "box") {
    g.shape = ShapeKind::Box;
    g.lo = to3(e.vec("min", D));
    g.hi = to3(e.vec("max", D));
    for (int d = 0; d < D; ++d)
      if (!(g.hi[d] > g.lo[d])) e.fail("'max' must exceed 'min' along every axis");
  } else if (tag == "circle" || tag == "sphere") {
    if (tag == "sphere" && D != 3) e.fail("<sphere> needs dim=\"3\"; use <circle> in 2D");
    if (tag == "circle" && D != 2) e.fail("<circle> needs dim=\"2\"; use <sphere> in 3D");
    g.shape = ShapeKind::Circle;
    g.center = to3(e.vec("center", D));
    g.radius = e.num_in("radius", std::nullopt, 0, kInf, true);
  } else {  // polygon
    if (D != 2) e.fail("<polygon> is 2D only");
    g.shape = ShapeKind::Polygon;
    const auto pts = e.list("points", 2, 6);
    for (std::size_t i = 0; i < pts.size(); i += 2) g.polygon.emplace_back(pts[i], pts[i + 1]);
    double area2 = 0;
    for (std::size_t i = 0; i < g.polygon.size(); ++i) {
      const auto& a = g.polygon[i];
      const auto& b = g.polygon[(i + 1) % g.polygon.size()];
      area2 += a.x() * b.y() - b.x() * a.y();
    }
    if (std::abs(area2) < 1e-14) e.fail("the polygon has zero area");
  }

  const bool has_mat = e.has("material");
  g.carve = e.flag("carve", false);
  if (has_mat == g.carve) e.fail("give either material=\"name\" (fill) or carve=\"true\" (remove)");
  if (g.carve) {
    for (const auto& n : e.names("only", "")) g.carve_only.push_back(material_ref(e, cd, n));
  } else {
    g.material = material_ref(e, cd, e.str("material"));
    g.fill = e.choice("fill", "solid", {"solid", "shell"}) == "shell" ? FillMode::Shell
                                                                      : FillMode::Solid;
    // Say why a shell attribute is refused on a solid fill; "unknown attribute" would mislead.
    // raw(): has() would count them as taken and list them in later "expected one of" errors.
    for (const char* a : {"layers", "thickness", "open"})
      if (g.fill == FillMode::Solid && e.raw()->Attribute(a))
        e.fail(std::string("attribute '") + a + "' applies only to fill=\"shell\"");
    if (g.fill == FillMode::Shell && tag != "box" && e.raw()->Attribute("open"))
      e.fail("attribute 'open' applies only to a <box> shell");
    if (g.fill == FillMode::Shell) {
      if (e.has("layers") == e.has("thickness"))
        e.fail("fill=\"shell\" needs either 'layers' (count of dp) or 'thickness' (m)");
      g.thickness = e.has("layers") ? e.integer("layers", 1, 1, 100) * cd.constants.dp
                                    : e.num_in("thickness", std::nullopt, 0, kInf, true);
      if (tag == "box") g.open_faces = open_faces(e, D);
    }
    g.vel = to3(e.vec("vel", D, std::vector<double>(D, 0.0)));
    const MaterialDef& md = cd.materials[g.material];
    if (md.rigid_body) {
      // Each fill of a rock material is one rigid body, with its own name, mass and motion.
      if (g.fill == FillMode::Shell) e.fail("a rigid body is a filled shape: fill=\"shell\" is not allowed");
      g.body = cd.num_bodies++;
      g.body_name = e.str("name", md.name + "_" + std::to_string(g.body));
      if (g.body_name.empty() || g.body_name.find_first_of(", \t\"") != std::string::npos)
        e.fail("attribute 'name': use a non-empty body name without spaces, commas or quotes");
      for (const auto& other : cd.geometry)
        if (other.body >= 0 && other.body_name == g.body_name)
          e.fail("body name '" + g.body_name + "' is used twice (" + other.where + ")");
      g.body_mass = e.has("mass") ? e.num_in("mass", std::nullopt, 0, kInf, true) : 0.0;
      if (D == 2)
        g.omega[2] = e.num("omega", 0.0);
      else
        g.omega = to3(e.vec("omega", 3, {0.0, 0.0, 0.0}));
    } else if (md.kind == MaterialKind::Solid && g.vel.norm() > 0) {
      e.fail("a fixed solid material cannot have an initial velocity");
    }
  }
  e.only_children({});
  e.finish();
  return g;
}

void read_execution(const XmlElem& e, Execution& ex) {
  ex.tmax = e.num_in("tmax", std::nullopt, 0, kInf, true);
  ex.tout = e.num_in("tout", std::nullopt, 0, kInf, true);
  ex.integrator = e.choice("integrator", "symplectic", {"symplectic", "dkd"});
  ex.dtmin = e.num_in("dtmin", 1e-9, 0, kInf, true);
  ex.dtmax = e.num_in("dtmax", 1e-2, 0, kInf, true);
  ex.dtini = e.num_in("dtini", 0.0, 0, kInf);
  if (ex.dtmax < ex.dtmin) e.fail("'dtmax' is smaller than 'dtmin'");
  // The first step takes dtini; below dtmin the run would stop at once as unstable.
  if (ex.dtini > 0 && ex.dtini < ex.dtmin) e.fail("'dtini' is smaller than 'dtmin'");
  e.only_children({});
  e.finish();
}

void read_probes(const XmlElem& e, CaseDef& cd) {
  const int D = cd.constants.dim;
  cd.execution.probe_every = e.num_in("every", 0.0, 0, kInf);
  e.only_children({"point", "material", "front", "energy", "force"});
  e.finish();
  std::set<std::string> names;
  for (const XmlElem& c : e.children()) {
    ProbeDef p;
    p.where = c.where();
    p.name = c.str("name");
    if (p.name.empty() || p.name.find_first_of(",\" \t") != std::string::npos)
      c.fail("attribute 'name': use a non-empty name without spaces, commas or quotes");
    if (!names.insert(p.name).second) c.fail("probe '" + p.name + "' is defined twice");
    if (c.tag() == "point") {
      p.kind = ProbeKind::Point;
      p.pos = to3(c.vec("pos", D));
      p.vars = c.names("vars", "vel,rho,p");
      if (p.vars.empty()) c.fail("attribute 'vars': no variable given, expected vel, rho, p");
      for (std::size_t k = 0; k < p.vars.size(); ++k) {
        const auto& v = p.vars[k];
        if (v != "vel" && v != "rho" && v != "p")
          c.fail("attribute 'vars': unknown variable '" + v + "', expected vel, rho, p");
        if (std::find(p.vars.begin(), p.vars.begin() + k, v) != p.vars.begin() + k)
          c.fail("attribute 'vars': '" + v + "' is listed twice");
      }
    } else if (c.tag() == "material") {
      p.kind = ProbeKind::Material;
      p.pos = to3(c.vec("pos", D));
      p.radius = c.num_in("radius", cd.constants.h(), 0, kInf, true);
    } else if (c.tag() == "force") {
      p.kind = ProbeKind::Force;
      if (!c.has("material")) c.fail("attribute 'material' is required: the wall whose load is summed");
      p.material = material_ref(c, cd, c.str("material"));
      if (cd.materials[p.material].kind != MaterialKind::Solid)
        c.fail("a force probe sums the load on a solid material (a wall), not on '" +
               c.str("material") + "'");
    } else if (c.tag() == "energy") {
      p.kind = ProbeKind::Energy;
      p.material = c.has("material") ? material_ref(c, cd, c.str("material")) : -1;
      if (p.material >= 0 && cd.materials[p.material].kind != MaterialKind::Continuum)
        c.fail("an energy probe sums a continuum material (fluid, soil)");
    } else {
      p.kind = ProbeKind::Front;
      p.material = c.has("material") ? material_ref(c, cd, c.str("material")) : -1;
      if (p.material >= 0 && cd.materials[p.material].kind != MaterialKind::Continuum)
        c.fail("a front probe follows a continuum material (fluid, soil)");
      const std::string dir = c.choice("dir", "+x", {"+x", "-x", "+y", "-y", "+z", "-z"});
      p.sign = dir[0] == '-' ? -1 : 1;
      p.axis = dir[1] - 'x';
      if (p.axis >= D) c.fail("attribute 'dir': axis " + dir.substr(1) + " does not exist in 2D");
    }
    c.only_children({});
    c.finish();
    cd.probes.push_back(p);
  }
}

// <motion>: one <body name start after> per driven rigid body, each a sequence of <rect>,
// <rot> and <table> segments (docs/case-format.md, "Prescribed motion").
MotionSegment read_segment(const XmlElem& c, int D) {
  MotionSegment s;
  s.where = c.where();
  const std::string tag = c.tag();
  if (tag == "rect") {
    s.kind = MotionSegment::Kind::Rect;
    s.duration = c.num_in("duration", std::nullopt, 0, kInf, true);
    s.vel = to3(c.vec("vel", D));
  } else if (tag == "rot") {
    s.kind = MotionSegment::Kind::Rot;
    s.duration = c.num_in("duration", std::nullopt, 0, kInf, true);
    if (D == 2)
      s.omega[2] = c.num("omega");
    else
      s.omega = to3(c.vec("omega", 3));
    s.has_center = c.has("center");
    if (s.has_center) s.center = to3(c.vec("center", D));
  } else {
    s.kind = MotionSegment::Kind::Table;
    const std::vector<std::string> cols = c.names("columns", "");
    if (cols.empty() || cols[0] != "t")
      c.fail("attribute 'columns': the first column is t, then any of vx, vy" +
             std::string(D == 3 ? ", vz" : ", omega"));
    std::vector<int> slot;  // 0..2 a velocity component, 3 omega
    for (std::size_t k = 1; k < cols.size(); ++k) {
      const std::string& n = cols[k];
      int q = n == "vx" ? 0 : n == "vy" ? 1 : n == "vz" && D == 3 ? 2 : n == "omega" && D == 2 ? 3 : -1;
      if (q < 0)
        c.fail("attribute 'columns': unknown column '" + n + "', expected vx, vy" +
               std::string(D == 3 ? ", vz (a 3D table does not rotate the body)" : ", omega"));
      if (std::find(slot.begin(), slot.end(), q) != slot.end())
        c.fail("attribute 'columns': '" + n + "' is listed twice");
      slot.push_back(q);
    }
    const int stride = static_cast<int>(cols.size());
    const std::vector<double> data = c.list("data", stride, 2 * stride);
    for (std::size_t r = 0; r < data.size(); r += stride) {
      const double t = data[r];
      if (s.times.empty() ? t != 0 : !(t > s.times.back())) {
        std::ostringstream os;
        os << "attribute 'data': row " << r / stride + 1 << " has t = " << t
           << "; the first row is t = 0 and times increase";
        c.fail(os.str());
      }
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      double w = 0;
      for (std::size_t k = 0; k < slot.size(); ++k) (slot[k] == 3 ? w : v[slot[k]]) = data[r + 1 + k];
      s.times.push_back(t);
      s.table_vel.push_back(v);
      s.table_omega.push_back(w);
    }
    s.duration = s.times.back();
  }
  c.only_children({});
  c.finish();
  return s;
}

void read_motion(const XmlElem& e, CaseDef& cd) {
  const int D = cd.constants.dim;
  e.only_children({"body"});
  e.finish();
  for (const XmlElem& b : e.children()) {
    BodyMotion m;
    m.where = b.where();
    m.body = b.str("name");
    const GeometryCmd* fill = nullptr;
    for (const auto& g : cd.geometry)
      if (g.body >= 0 && g.body_name == m.body) fill = &g;
    if (!fill) {
      std::string names;
      for (const auto& g : cd.geometry)
        if (g.body >= 0) names += (names.empty() ? "" : ", ") + g.body_name;
      b.fail("attribute 'name': no rigid body '" + m.body + "' in <geometry>" +
             (names.empty() ? " (the case has none)" : ", expected one of " + names));
    }
    for (const auto& other : cd.motions)
      if (other.body == m.body) b.fail("body '" + m.body + "' has a motion already (" + other.where + ")");
    if (fill->vel.norm() > 0 || fill->omega.norm() > 0)
      b.fail("body '" + m.body + "' is driven by its motion: give it no vel or omega in " + fill->where);
    m.start = b.num_in("start", 0.0, 0, kInf);
    m.release = b.choice("after", "hold", {"hold", "release"}) == "release";
    b.only_children({"rect", "rot", "table"});
    b.finish();
    for (const XmlElem& c : b.children()) m.segments.push_back(read_segment(c, D));
    if (m.segments.empty()) b.fail("no motion segments: give <rect>, <rot> or <table>");
    cd.motions.push_back(std::move(m));
  }
}

void read_output(const XmlElem& e, Execution& ex) {
  ex.vtk = e.flag("vtk", false);
  ex.bodies_every = e.num_in("bodies_every", 0.0, 0, kInf);
  ex.progress_every = e.num_in("progress", 2.0, 0, kInf, true);
  e.only_children({});
  e.finish();
}

// Exactly one root element, <talus>. Checked before the XML rules (which would say the same
// in XML's words: "no element found", "junk after document element").
void require_one_talus_root(const tinyxml2::XMLDocument& doc, const std::string& file) {
  const tinyxml2::XMLElement* root_raw = doc.RootElement();
  if (!root_raw) throw InputError(file + ": no root element, expected <talus version=\"1\">");
  const XmlElem root(root_raw, &file);
  if (root.tag() != "talus") root.fail("the root element must be <talus version=\"1\">");
  // TinyXML2 accepts several top-level elements; all but the first would be ignored silently.
  if (const auto* extra = root_raw->NextSiblingElement())
    XmlElem(extra, &file).fail("a second root element after <talus> (line " +
                               std::to_string(root.line()) + "); a case has one <talus>");
}

CaseDef parse(const tinyxml2::XMLDocument& doc, CaseDef cd) {
  const XmlElem root(doc.RootElement(), &cd.file);
  const long version = root.integer("version", 0, 1, 1);
  if (version != 1) root.fail("missing attribute version=\"1\" (the case format version)");
  cd.name = root.str("name");
  if (cd.name.empty() || cd.name.find_first_of("/\\ ") != std::string::npos)
    root.fail("attribute 'name': use a non-empty name without slashes or spaces");
  cd.constants.dim = static_cast<int>(root.integer("dim", 2, 2, 3));
  root.finish();
  root.only_children({"constants", "materials", "geometry", "domain", "execution", "probes",
                      "output", "motion"});

  auto need = [&](const char* tag) {
    auto c = root.child(tag);
    if (!c) root.fail(std::string("missing required element <") + tag + ">");
    return *c;
  };
  read_constants(need("constants"), cd.constants);
  read_materials(need("materials"), cd);
  const XmlElem geo = need("geometry");
  cd.geometry_where = geo.where();
  geo.only_children({"box", "circle", "sphere", "polygon"});
  geo.finish();
  for (const XmlElem& g : geo.children()) cd.geometry.push_back(read_shape(g, cd));
  if (cd.geometry.empty()) geo.fail("no geometry commands: the case would have no particles");
  if (auto d = root.child("domain")) {
    const int D = cd.constants.dim;
    cd.domain_given = true;
    cd.domain_lo = to3(d->vec("min", D));
    cd.domain_hi = to3(d->vec("max", D));
    for (int k = 0; k < D; ++k)
      if (!(cd.domain_hi[k] > cd.domain_lo[k])) d->fail("'max' must exceed 'min' along every axis");
    if (d->has("periodic")) {
      const std::string axes = d->str("periodic");
      if (axes != "x") d->fail("'periodic' must be \"x\" (the only periodic axis so far), not \"" + axes + "\"");
      cd.periodic_x = true;
      // The period must hold the neighbour grid's stencil without a cell twice (core/cell_grid.hpp):
      // 2.5 search radii of 2.2 h (2 h and the 0.2 h skin), and a whole number of dp so that the
      // lattice meets itself across the seam at the spacing dp.
      const double L = cd.domain_hi[0] - cd.domain_lo[0], dp = cd.constants.dp;
      const double min_period = 2.5 * 2.2 * cd.constants.h();
      if (L < min_period)
        d->fail("periodic x needs a period max.x - min.x of at least 5.5 h = " + fmt(min_period) +
                " m (twice the neighbour search radius 2.2 h plus one cell), not " + fmt(L) + " m");
      const double cells = L / dp;
      if (std::abs(cells - std::round(cells)) > 1e-6 * cells)
        d->fail("periodic x needs a period max.x - min.x that is a whole number of dp = " + fmt(dp) +
                " m (the lattice must meet itself across the seam), not " + fmt(L) + " m");
    }
    d->only_children({});
    d->finish();
  }
  {
    const XmlElem ex = need("execution");
    read_execution(ex, cd.execution);
    // "dkd" needs every module of the case to take part (Module::supports_dkd).
    if (cd.execution.integrator == "dkd")
      for (const auto& md : cd.materials) {
        if (md.module.empty()) continue;
        const auto m = Registry::instance().make<2>(md.module);
        if (m && !m->supports_dkd())
          ex.fail("attribute 'integrator': \"dkd\" is not available with <" + md.tag + "> (module " +
                  md.module + "), which supports \"symplectic\" only");
      }
  }
  // Settings that the materials of one type must share (several <soil>, say).
  for (const auto& tag : Registry::instance().material_tags()) {
    const MaterialType* type = Registry::instance().material(tag);
    if (!type->check_set) continue;
    std::vector<XmlElem> elems;
    for (const auto& md : cd.materials)
      if (md.tag == tag) elems.push_back(md.xml());
    if (!elems.empty()) type->check_set(elems, cd.constants, cd.execution.integrator);
  }
  if (auto p = root.child("probes")) read_probes(*p, cd);
  if (auto o = root.child("output")) read_output(*o, cd.execution);
  if (auto m = root.child("motion")) read_motion(*m, cd);
  return cd;
}

// TinyXML2's ErrorStr() reads "Error=XML_ERROR_PARSING_TEXT ErrorID=8 (0x8) Line number=19";
// say in words what usually causes each error, keeping the name for a search.
std::string xml_error(const tinyxml2::XMLDocument& doc) {
  const char* what = "the file is not well-formed XML";
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the file is empty"; break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      what = "an element is not closed, or closed by the wrong end tag"; break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      what = "a broken tag (unclosed, or a stray '<')"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      what = "a broken attribute (unquoted value, or the same attribute twice)"; break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      what = "text outside the root element, or a stray '<' or '&'"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "a comment without its closing '-->'"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "a broken <?xml ...?> declaration"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "a broken CDATA section"; break;
    default: break;
  }
  std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
  const auto colon = detail.find(": ");  // "...: XMLElement name=constants"
  detail = colon == std::string::npos ? "" : detail.substr(colon + 2);
  // TinyXML2 quotes the raw text it stopped at, which may span lines or hold control bytes:
  // keep the message one line (the CLI's promise) and short. Found by the fuzz target.
  constexpr std::size_t kMaxDetail = 60;
  std::string clean;
  for (char ch : detail) {
    if (clean.size() >= kMaxDetail) {
      // Do not cut a UTF-8 sequence: drop its continuation bytes and its lead byte.
      while (!clean.empty() && (static_cast<unsigned char>(clean.back()) & 0xC0) == 0x80) clean.pop_back();
      if (!clean.empty() && static_cast<unsigned char>(clean.back()) >= 0xC0) clean.pop_back();
      clean += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(ch);
    clean += u < 0x20 || u == 0x7f ? ' ' : ch;
  }
  detail = clean.empty() ? "" : ", " + clean;
  return std::string(what) + " (" + doc.ErrorName() + detail + ")";
}

}  // namespace

int CaseDef::material_index(const std::string& n) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == n) return static_cast<int>(i);
  return -1;
}

CaseDef read_case_text(const std::string& text, const std::string& file_label) {
  CaseDef cd;
  cd.file = file_label;
  cd.xml_text = text;
  cd.doc = std::make_shared<tinyxml2::XMLDocument>();
  if (cd.doc->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(file_label + ":" + std::to_string(std::max(1, cd.doc->ErrorLineNum())) +
                     ": malformed XML: " + xml_error(*cd.doc));
  }
  require_one_talus_root(*cd.doc, file_label);
  // What TinyXML2 lets through and XML forbids.
  if (const auto e = xml_well_formedness_error(text))
    throw InputError(file_label + ":" + std::to_string(e->line) + ": malformed XML: " + e->what +
                     " (column " + std::to_string(e->column) + ")");
  auto doc = cd.doc;
  return parse(*doc, std::move(cd));
}

CaseDef read_case_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": a directory, not a case file (CASE.xml)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the case file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the case file");
  return read_case_text(ss.str(), path);
}

}  // namespace talus
