#include "io/case_file.hpp"

#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "io/h5.hpp"

namespace talus {

std::string xdmf_point_grid(const std::string& name, const std::string& h5_rel,
                            const std::string& group, std::size_t n,
                            const std::vector<XdmfField>& fields, int indent) {
  const std::string pad(indent, ' ');
  std::ostringstream o;
  o << pad << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
    // One vertex cell per particle with explicit connectivity: ParaView's Xdmf3 readers make
    // no cells for a Polyvertex without it, and point sets without cells do not render.
    << pad << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
    << "\" NodesPerElement=\"1\">\n"
    << pad << "    <DataItem Dimensions=\"" << n << "\" NumberType=\"UInt\" Precision=\"4\" "
    << "Format=\"HDF\">" << h5_rel << ":/" << group << "/cell</DataItem>\n"
    << pad << "  </Topology>\n"
    << pad << "  <Geometry GeometryType=\"XYZ\">\n"
    << pad << "    <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" "
    << "Format=\"HDF\">" << h5_rel << ":/" << group << "/pos</DataItem>\n"
    << pad << "  </Geometry>\n";
  for (const auto& f : fields) {
    const char* type = f.ncomp == 1 ? "Scalar" : f.ncomp == 3 ? "Vector" : "Tensor6";
    o << pad << "  <Attribute Name=\"" << f.name << "\" AttributeType=\"" << type
      << "\" Center=\"Node\">\n"
      << pad << "    <DataItem Dimensions=\"" << n;
    if (f.ncomp > 1) o << " " << f.ncomp;
    o << "\" NumberType=\"" << f.number << "\" Precision=\"" << f.precision
      << "\" Format=\"HDF\">" << h5_rel << ":/" << group << "/" << f.name << "</DataItem>\n"
      << pad << "  </Attribute>\n";
  }
  o << pad << "</Grid>\n";
  return o.str();
}

namespace {
std::vector<double> flat3(const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int a = 0; a < 3; ++a) out[3 * i + a] = v[i][a];
  return out;
}
std::vector<Eigen::Vector3d> unflat3(const std::vector<double>& f) {
  std::vector<Eigen::Vector3d> out(f.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return out;
}
}  // namespace

void write_case(const std::string& outdir, const CaseDef& cd, const GeneratedParticles& gp) {
  const std::string path = outdir + "/case.h5";
  const std::size_t n = gp.size();
  write_h5_atomic(path, [&](H5File& f) {
    f.attr("", "format", std::string("talus-case"));
    f.attr("", "format_version", 1L);
    f.attr("", "name", cd.name);
    f.attr("", "source_file", cd.file);
    f.attr("", "dim", static_cast<long>(cd.constants.dim));
    f.attr("", "dp", cd.constants.dp);
    f.attr("", "num_particles", static_cast<long>(n));
    f.write_string("case_xml", cd.xml_text);
    f.write("domain_min", gp.domain_lo.data(), 3);
    f.write("domain_max", gp.domain_hi.data(), 3);
    f.group("particles");
    std::vector<std::uint32_t> mat32(gp.mat.begin(), gp.mat.end());
    std::vector<std::uint8_t> solid(n);
    for (std::size_t i = 0; i < n; ++i)
      solid[i] = cd.materials[gp.mat[i]].kind == MaterialKind::Solid ? 1 : 0;
    const auto pos = flat3(gp.pos), vel = flat3(gp.vel), normal = flat3(gp.normal);
    f.write("particles/pos", pos.data(), n, 3);
    f.write("particles/vel", vel.data(), n, 3);
    f.write("particles/normal", normal.data(), n, 3);
    f.write("particles/rho", gp.rho.data(), n);
    f.write("particles/mass", gp.mass.data(), n);
    f.write("particles/id", gp.id.data(), n);
    f.write("particles/mat", mat32.data(), n);
    f.write("particles/solid", solid.data(), n);
    std::vector<std::uint32_t> cell(n);  // XDMF vertex connectivity, see xdmf_point_grid
    std::iota(cell.begin(), cell.end(), 0u);
    f.write("particles/cell", cell.data(), n);
    std::string names;
    for (const auto& m : cd.materials) names += (names.empty() ? "" : ",") + m.name;
    f.attr("particles", "materials", names);
  });

  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
    << xdmf_point_grid("case", "case.h5", "particles", n,
                       {{"vel", 3, "Float", 8}, {"normal", 3, "Float", 8}, {"rho", 1, "Float", 8},
                        {"mass", 1, "Float", 8}, {"id", 1, "UInt", 4}, {"mat", 1, "UInt", 4},
                        {"solid", 1, "UInt", 1}},
                       2)
    << " </Domain>\n</Xdmf>\n";
  write_text_atomic(outdir + "/case.xmf", x.str());
}

LoadedCase read_case(const std::string& outdir) {
  const std::string path = outdir + "/case.h5";
  H5File f(path, H5File::Mode::Read);
  if (!f.has_attr("", "format") || f.attr_string("", "format") != "talus-case")
    throw InputError(path + ": not a Talus case file (run `talus gencase` first)");
  if (f.attr_long("", "format_version") != 1)
    throw InputError(path + ": unsupported case file version");
  LoadedCase lc;
  const std::string src = f.attr_string("", "source_file");
  lc.def = read_case_text(f.read_string("case_xml"), src);
  GeneratedParticles& g = lc.parts;
  std::size_t cols = 0;
  g.pos = unflat3(f.read_doubles("particles/pos", cols));
  g.vel = unflat3(f.read_doubles("particles/vel", cols));
  g.normal = unflat3(f.read_doubles("particles/normal", cols));
  g.rho = f.read_doubles("particles/rho", cols);
  g.mass = f.read_doubles("particles/mass", cols);
  g.id = f.read_u32("particles/id");
  const auto mat32 = f.read_u32("particles/mat");
  const std::size_t n = g.pos.size();
  if (g.vel.size() != n || g.normal.size() != n || g.rho.size() != n || g.mass.size() != n || g.id.size() != n ||
      mat32.size() != n || n != static_cast<std::size_t>(f.attr_long("", "num_particles")))
    throw InputError(path + ": particle arrays have inconsistent lengths (corrupt file?)");
  g.mat.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (mat32[i] >= lc.def.materials.size())
      throw InputError(path + ": particle material index out of range (corrupt file?)");
    g.mat[i] = static_cast<std::uint16_t>(mat32[i]);
  }
  const auto lo = f.read_doubles("domain_min", cols), hi = f.read_doubles("domain_max", cols);
  if (lo.size() != 3 || hi.size() != 3) throw InputError(path + ": bad domain datasets");
  g.domain_lo = {lo[0], lo[1], lo[2]};
  g.domain_hi = {hi[0], hi[1], hi[2]};
  return lc;
}

}  // namespace talus
