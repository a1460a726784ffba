#include "post/vtk_export.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "io/h5.hpp"
#include "io/snapshot.hpp"

namespace talus {

namespace {

struct Array {
  std::string name;
  std::string type;  // Float64, UInt32, UInt8, Int64
  int ncomp = 1;
  std::vector<char> bytes;
};

template <class T>
Array make_array(const std::string& name, const std::string& type, int ncomp, const std::vector<T>& v) {
  Array a{name, type, ncomp, {}};
  a.bytes.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}

// Concatenates field `name` over the groups (missing -> zeros; a missing body index -> -1,
// "no body", so that colouring by body does not paint the soil as body 0), as doubles.
std::vector<double> gather(const std::vector<const GroupData*>& groups, const std::string& name, int ncomp) {
  std::vector<double> out;
  const double missing = name == "body" ? -1.0 : 0.0;
  for (const GroupData* g : groups) {
    auto it = g->fields.find(name);
    if (it != g->fields.end() && it->second.ncomp == ncomp)
      out.insert(out.end(), it->second.v.begin(), it->second.v.end());
    else
      out.insert(out.end(), g->n * ncomp, missing);
  }
  return out;
}

void write_vtu(const std::string& path, const std::vector<const GroupData*>& groups,
               const std::vector<std::uint8_t>& group_ids) {
  std::size_t n = 0;
  for (const GroupData* g : groups) n += g->n;
  std::vector<std::uint8_t> gid;
  for (std::size_t k = 0; k < groups.size(); ++k) gid.insert(gid.end(), groups[k]->n, group_ids[k]);

  // Every field any group has (a group without it gets zeros): vel, rho, p, mass, and the
  // modules' own (soil: stress as 6 components xx yy zz xy yz zx, eps_p, disp).
  std::map<std::string, int> ncomp;
  for (const GroupData* g : groups)
    for (const auto& [name, f] : g->fields)
      if (name != "pos" && name != "id" && name != "mat") ncomp.emplace(name, f.ncomp);
  std::vector<Array> point_data;
  for (const auto& [name, nc] : ncomp)
    point_data.push_back(make_array(name, "Float64", nc, gather(groups, name, nc)));
  {
    const auto idd = gather(groups, "id", 1), matd = gather(groups, "mat", 1);
    std::vector<std::uint32_t> id(idd.begin(), idd.end()), mat(matd.begin(), matd.end());
    point_data.push_back(make_array("id", "UInt32", 1, id));
    point_data.push_back(make_array("mat", "UInt32", 1, mat));
  }
  point_data.push_back(make_array("group", "UInt8", 1, gid));
  const Array points = make_array("Points", "Float64", 3, gather(groups, "pos", 3));
  std::vector<std::int64_t> conn(n), offs(n);
  for (std::size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<std::int64_t>(i);
    offs[i] = static_cast<std::int64_t>(i + 1);
  }
  const Array connectivity = make_array("connectivity", "Int64", 1, conn);
  const Array offsets = make_array("offsets", "Int64", 1, offs);
  const Array types = make_array("types", "UInt8", 1, std::vector<std::uint8_t>(n, 1));  // VTK_VERTEX

  std::ostringstream x;
  std::uint64_t offset = 0;
  auto decl = [&](const Array& a, bool named) {
    x << "    <DataArray type=\"" << a.type << "\"";
    if (named) x << " Name=\"" << a.name << "\"";
    x << " NumberOfComponents=\"" << a.ncomp << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(std::uint64_t) + a.bytes.size();
  };
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n <UnstructuredGrid>\n  <Piece NumberOfPoints=\""
    << n << "\" NumberOfCells=\"" << n << "\">\n   <PointData Scalars=\"rho\" Vectors=\"vel\">\n";
  for (const auto& a : point_data) decl(a, true);
  x << "   </PointData>\n   <Points>\n";
  decl(points, false);
  x << "   </Points>\n   <Cells>\n";
  decl(connectivity, true);
  decl(offsets, true);
  decl(types, true);
  x << "   </Cells>\n  </Piece>\n </UnstructuredGrid>\n <AppendedData encoding=\"raw\">\n_";

  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << x.str();
    auto put = [&](const Array& a) {
      const std::uint64_t nb = a.bytes.size();
      out.write(reinterpret_cast<const char*>(&nb), sizeof nb);
      out.write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
    };
    for (const auto& a : point_data) put(a);
    put(points);
    put(connectivity);
    put(offsets);
    put(types);
    out << "\n </AppendedData>\n</VTKFile>\n";
    out.flush();
    if (!out) throw RunError(path + ": write failed (disk full?)");
  }
  commit_file(tmp, path);
}

// Solids of the run (fixed walls), read once from parts/solid.h5.
GroupData read_solids(const std::string& outdir) {
  GroupData g;
  const std::string path = outdir + "/parts/solid.h5";
  H5File f(path, H5File::Mode::Read);
  g.n = static_cast<std::size_t>(f.attr_long("solid", "count"));
  std::size_t cols = 0;
  g.fields["pos"] = FieldData{3, f.read_doubles("solid/pos", cols)};
  const auto id = f.read_u32("solid/id"), mat = f.read_u32("solid/mat");
  g.fields["id"] = FieldData{1, std::vector<double>(id.begin(), id.end())};
  g.fields["mat"] = FieldData{1, std::vector<double>(mat.begin(), mat.end())};
  if (g.fields["pos"].v.size() != 3 * g.n || id.size() != g.n)
    throw InputError(path + ": solid arrays have the wrong length");
  return g;
}

}  // namespace

VtkSeries::VtkSeries(std::string outdir, std::string vtkdir, bool solids)
    : outdir_(std::move(outdir)),
      vtkdir_(vtkdir.empty() ? outdir_ + "/vtk" : std::move(vtkdir)),
      solids_(solids) {
  std::filesystem::create_directories(vtkdir_);
}

void VtkSeries::add(const std::string& snapshot_file) {
  const SnapshotData s = read_snapshot(snapshot_file);
  // `group` says what a point is, the same in every case: 0 a fixed solid (wall), 1 the
  // continuum (fluid or soil), 2 a rock particle (the snapshot group "rock").
  std::vector<const GroupData*> groups;
  std::vector<std::uint8_t> ids;
  for (const auto& [name, g] : s.groups) {
    groups.push_back(&g);
    ids.push_back(name == "rock" ? 2 : 1);
  }
  // Fixed solids do not change between snapshots: parts/solid.h5 is read once per series.
  if (solids_) {
    if (!solids_read_) {
      solid_data_ = read_solids(outdir_);
      solids_read_ = true;
    }
    if (solid_data_.n) {
      groups.push_back(&solid_data_);
      ids.push_back(0);
    }
  }
  const std::string stem = std::filesystem::path(snapshot_file).stem().string();
  write_vtu(vtkdir_ + "/" + stem + ".vtu", groups, ids);
  entries_.push_back({s.time, stem + ".vtu"});
  std::ostringstream pvd;
  pvd.precision(17);
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n <Collection>\n";
  for (const auto& e : entries_)
    pvd << "  <DataSet timestep=\"" << e.time << "\" file=\"" << e.file << "\"/>\n";
  pvd << " </Collection>\n</VTKFile>\n";
  write_text_atomic(vtkdir_ + "/parts.pvd", pvd.str());
}

int export_vtk(const VtkOptions& opt) {
  const auto files = list_snapshots(opt.outdir);
  if (files.empty()) throw InputError(opt.outdir + ": no snapshots in parts/ (run `talus run` first)");
  VtkSeries series(opt.outdir, opt.vtkdir, opt.solids);
  for (const auto& file : files) series.add(file);
  return series.count();
}

}  // namespace talus
