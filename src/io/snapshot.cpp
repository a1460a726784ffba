#include "io/snapshot.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "io/h5.hpp"

namespace talus {

namespace {

template <int D>
std::vector<double> pad3(const std::vector<Vec<D>>& v) {
  std::vector<double> out(3 * v.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int a = 0; a < D; ++a) out[3 * i + a] = v[i][a];
  return out;
}

// Writes the core columns and `extra` columns of a particle set into /<group>/.
template <int D>
SnapshotGroup write_group(H5File& f, ParticleSet<D>& g, const std::vector<std::string>& extra) {
  SnapshotGroup sg;
  sg.name = g.name();
  sg.n = g.size();
  const std::size_t n = g.size();
  const std::string p = g.name() + "/";
  f.group(g.name());
  const auto pos = pad3<D>(g.pos());
  const auto vel = pad3<D>(g.vel());
  f.write(p + "pos", pos.data(), n, 3);
  f.write(p + "vel", vel.data(), n, 3);
  f.write(p + "rho", g.rho().data(), n);
  f.write(p + "mass", g.mass().data(), n);
  f.write(p + "id", g.id().data(), n);
  std::vector<std::uint32_t> mat(g.mat().begin(), g.mat().end());
  f.write(p + "mat", mat.data(), n);
  std::vector<std::uint32_t> cell(n);  // XDMF vertex connectivity 0..n-1 (case_file.cpp)
  std::iota(cell.begin(), cell.end(), 0u);
  f.write(p + "cell", cell.data(), n);
  sg.fields = {{"vel", 3, "Float", 8}, {"rho", 1, "Float", 8}, {"mass", 1, "Float", 8},
               {"id", 1, "UInt", 4}, {"mat", 1, "UInt", 4}};
  for (const auto& name : extra) {
    if (auto* s = g.template find<double>(name)) {
      f.write(p + name, s->data(), n);
      sg.fields.push_back({name, 1, "Float", 8});
    } else if (auto* v = g.template find<Vec<D>>(name)) {
      const auto flat = pad3<D>(*v);
      f.write(p + name, flat.data(), n, 3);
      sg.fields.push_back({name, 3, "Float", 8});
    } else if (auto* b = g.template find<std::int32_t>(name)) {
      f.write(p + name, b->data(), n);
      sg.fields.push_back({name, 1, "Int", 4});
    } else if (auto* m = g.template find<std::array<double, D * D>>(name)) {
      // A D x D tensor (row-major) as the full 3 x 3, zero-padded: XDMF's "Tensor".
      std::vector<double> flat(9 * n, 0.0);
      for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) flat[9 * i + 3 * a + b] = (*m)[i][a * D + b];
      f.write(p + name, flat.data(), n, 9);
      sg.fields.push_back({name, 9, "Float", 8});
    } else if (auto* t = g.template find<Sym3>(name)) {
      std::vector<double> flat(6 * n);
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 6; ++c) flat[6 * i + c] = (*t)[i].c[c];
      f.write(p + name, flat.data(), n, 6);
      sg.fields.push_back({name, 6, "Float", 8});
    } else {
      throw RunError("snapshot: module output column '" + name + "' not found in group " + g.name());
    }
  }
  f.attr(g.name(), "count", static_cast<long>(n));
  std::string order;  // the field order of parts.xmf, for describe_snapshot
  for (const auto& fl : sg.fields) order += (order.empty() ? "" : ",") + fl.name;
  f.attr(g.name(), "fields", order);
  return sg;
}

// "a,b,c" -> {a, b, c} (the lists of groups and fields stored as attributes).
std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The fixed (moving = false) or the moving solids, with their body index, normal and load.
template <int D>
void copy_solids(const Simulation<D>& sim, bool moving, ParticleSet<D>& out) {
  auto& body = out.template add<std::int32_t>("body", true);
  auto& force = out.template add<Vec<D>>("force", true);
  auto& normal = out.template add<Vec<D>>("normal", true);
  const auto& s = sim.solids;
  std::vector<std::uint32_t> pick;
  for (std::uint32_t j = 0; j < s.size(); ++j)
    if ((sim.solid_body[j] >= 0) == moving) pick.push_back(j);
  out.resize(pick.size());
  for (std::size_t k = 0; k < pick.size(); ++k) {
    const std::uint32_t j = pick[k];
    out.pos()[k] = s.pos()[j];
    out.vel()[k] = s.vel()[j];
    out.rho()[k] = s.rho()[j];
    out.mass()[k] = s.mass()[j];
    out.id()[k] = s.id()[j];
    out.mat()[k] = s.mat()[j];
    body[k] = sim.solid_body[j];
    force[k] = sim.solid_force_needed ? sim.solid_force[j] : Vec<D>::Zero();
    normal[k] = sim.solid_normal[j];
  }
}

std::string snapshot_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "parts/part_%04d.h5", index);
  return buf;
}

}  // namespace

template <int D>
SnapshotEntry write_snapshot(Simulation<D>& sim, const std::string& outdir, int index) {
  std::filesystem::create_directories(outdir + "/parts");
  SnapshotEntry e;
  e.index = index;
  e.time = sim.time;
  e.step = sim.step;
  e.file = snapshot_name(index);
  const std::string path = outdir + "/" + e.file;
  write_h5_atomic(path, [&](H5File& f) {
    f.attr("", "format", std::string("talus-snapshot"));
    f.attr("", "format_version", 1L);
    f.attr("", "time", sim.time);
    f.attr("", "step", sim.step);
    f.attr("", "dt", sim.dt);
    f.attr("", "dim", static_cast<long>(D));
    f.attr("", "removed", sim.removed);
    std::string names;
    for (auto& m : sim.modules) {
      ParticleSet<D>* g = m->group();
      if (!g) continue;
      m->update_derived(sim);
      e.groups.push_back(write_group<D>(f, *g, m->output_columns()));
      names += (names.empty() ? "" : ",") + g->name();
    }
    // Solids that move (rigid bodies) change between snapshots: they go into each one as the
    // group "rock", with their body index and the load from the continuum (parts/solid.h5
    // keeps only the fixed ones). Not needed to resume: the bodies' state places them.
    if (sim.solids_move()) {
      ParticleSet<D> rock("rock");
      copy_solids(sim, true, rock);
      e.groups.push_back(write_group<D>(f, rock, {"body", "force", "normal"}));
      names += (names.empty() ? "" : ",") + rock.name();
    }
    f.attr("", "groups", names);
    // Module state beyond particles (rigid bodies), for resume and for the tools.
    std::string states;
    for (auto& m : sim.modules) {
      const std::string sn = m->state_name();
      if (sn.empty()) continue;
      f.group(sn);
      std::string fields;
      for (const auto& [name, data] : m->state()) {
        const auto& [nc, v] = data;
        f.write(sn + "/" + name, v.data(), nc > 0 ? v.size() / nc : 0, nc);
        fields += (fields.empty() ? "" : ",") + name;
      }
      f.attr(sn, "fields", fields);
      states += (states.empty() ? "" : ",") + sn;
    }
    f.attr("", "states", states);
  });
  return e;
}

template <int D>
SnapshotGroup write_solids(const Simulation<D>& sim, const std::string& outdir) {
  std::filesystem::create_directories(outdir + "/parts");
  const std::string path = outdir + "/parts/solid.h5";
  SnapshotGroup sg;
  write_h5_atomic(path, [&](H5File& f) {
    f.attr("", "format", std::string("talus-solids"));
    f.attr("", "dim", static_cast<long>(D));
    ParticleSet<D> fixed("solid");
    copy_solids(sim, false, fixed);
    sg = write_group<D>(f, fixed, {"normal"});
  });
  // Solids carry no meaningful density or mass of their own: show only what identifies them.
  sg.fields = {{"id", 1, "UInt", 4}, {"mat", 1, "UInt", 4}, {"normal", 3, "Float", 8}};
  return sg;
}

void write_parts_xmf(const std::string& outdir, const std::vector<SnapshotEntry>& entries,
                     const SnapshotGroup& solids, int dim, double dp) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
    << xdmf_case_information(dim, dp, 2)
    << "  <Grid Name=\"parts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries) {
    x << "   <Grid Name=\"part_" << e.index << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "    <Time Value=\"" << e.time << "\"/>\n";
    for (const auto& g : e.groups) x << xdmf_point_grid(g.name, e.file, g.name, g.n, g.fields, 4);
    if (solids.n > 0)
      x << xdmf_point_grid("solid", "parts/solid.h5", "solid", solids.n, solids.fields, 4);
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_atomic(outdir + "/parts.xmf", x.str());
}

SnapshotData read_snapshot(const std::string& path) {
  H5File f(path, H5File::Mode::Read);
  if (!f.has_attr("", "format") || f.attr_string("", "format") != "talus-snapshot")
    throw InputError(path + ": not a Talus snapshot");
  SnapshotData s;
  s.time = f.attr_double("", "time");
  s.step = f.attr_long("", "step");
  s.dim = static_cast<int>(f.attr_long("", "dim"));
  s.removed = f.attr_long("", "removed");
  for (const std::string& gname : split_names(f.attr_string("", "groups"))) {
    GroupData g;
    g.n = static_cast<std::size_t>(f.attr_long(gname, "count"));
    // Every field the writer listed (the core ones and the module's own), plus the positions.
    std::vector<std::string> fields = split_names(f.attr_string(gname, "fields"));
    fields.push_back("pos");
    for (const std::string& fld : fields) {
      const std::string ds = gname + "/" + fld;
      if (fld == "id" || fld == "mat") {
        const auto u = f.read_u32(ds);
        if (u.size() != g.n) throw InputError(path + ": " + ds + " has the wrong length");
        g.fields[fld] = FieldData{1, std::vector<double>(u.begin(), u.end())};
        continue;
      }
      FieldData fd;
      std::size_t cols = 1;
      fd.v = f.read_doubles(ds, cols);
      fd.ncomp = static_cast<int>(cols);
      if (fd.v.size() != g.n * cols) throw InputError(path + ": " + ds + " has the wrong length");
      g.fields[fld] = std::move(fd);
    }
    s.groups[gname] = std::move(g);
  }
  if (f.has_attr("", "states"))
    for (const std::string& sn : split_names(f.attr_string("", "states"))) {
      auto& st = s.states[sn];
      for (const std::string& fld : split_names(f.attr_string(sn, "fields"))) {
        FieldData fd;
        std::size_t cols = 1;
        fd.v = f.read_doubles(sn + "/" + fld, cols);
        fd.ncomp = static_cast<int>(cols);
        st[fld] = std::move(fd);
      }
    }
  return s;
}

SnapshotEntry describe_snapshot(const std::string& outdir, const std::string& file_rel, int index) {
  const std::string path = outdir + "/" + file_rel;
  H5File f(path, H5File::Mode::Read);
  SnapshotEntry e;
  e.index = index;
  e.file = file_rel;
  e.time = f.attr_double("", "time");
  e.step = f.attr_long("", "step");
  for (const std::string& gname : split_names(f.attr_string("", "groups"))) {
    SnapshotGroup g;
    g.name = gname;
    g.n = static_cast<std::size_t>(f.attr_long(gname, "count"));
    for (const std::string& ds : split_names(f.attr_string(gname, "fields"))) {
      const auto sh = f.shape(gname + "/" + ds);
      const int nc = sh.size() > 1 ? static_cast<int>(sh[1]) : 1;
      if (ds == "id" || ds == "mat")
        g.fields.push_back({ds, 1, "UInt", 4});
      else if (ds == "body")
        g.fields.push_back({ds, 1, "Int", 4});
      else
        g.fields.push_back({ds, nc, "Float", 8});
    }
    e.groups.push_back(g);
  }
  return e;
}

template <int D>
void restore_snapshot(Simulation<D>& sim, const SnapshotData& snap, const std::string& path) {
  if (snap.dim != D) throw InputError(path + ": snapshot dimension differs from the case");
  for (auto& m : sim.modules) {
    ParticleSet<D>* g = m->group();
    if (!g) continue;
    auto it = snap.groups.find(g->name());
    if (it == snap.groups.end())
      throw InputError(path + ": no group '" + g->name() + "' for module " + m->name());
    const GroupData& gd = it->second;
    const std::size_t n = gd.n;
    g->resize(n);
    const auto& pos = gd.fields.at("pos").v;
    const auto& vel = gd.fields.at("vel").v;
    const auto& rho = gd.fields.at("rho").v;
    const auto& mass = gd.fields.at("mass").v;
    const auto& id = gd.fields.at("id").v;
    const auto& mat = gd.fields.at("mat").v;
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < D; ++a) {
        g->pos()[i][a] = pos[3 * i + a];
        g->vel()[i][a] = vel[3 * i + a];
      }
      g->rho()[i] = rho[i];
      g->mass()[i] = mass[i];
      g->id()[i] = static_cast<std::uint32_t>(id[i]);
      if (mat[i] >= sim.materials.size()) throw InputError(path + ": material index out of range");
      g->mat()[i] = static_cast<std::uint16_t>(mat[i]);
    }
    typename Module<D>::Fields fields;
    for (const auto& [name, fd] : gd.fields) fields[name] = {fd.ncomp, fd.v};
    m->restore(fields);
  }
  sim.time = snap.time;
  sim.step = snap.step;
  sim.removed = snap.removed;
  for (auto& m : sim.modules) {
    const std::string sn = m->state_name();
    if (sn.empty()) continue;
    auto it = snap.states.find(sn);
    if (it == snap.states.end())
      throw InputError(path + ": no state '" + sn + "' for module " + m->name());
    typename Module<D>::Fields fields;
    for (const auto& [name, fd] : it->second) fields[name] = {fd.ncomp, fd.v};
    m->restore_state(sim, fields);
  }
  sim.reset_solid_grid();
  // "dkd": the modules restored the rates of the snapshot's state with it, except in the
  // snapshot written before the first step, which precedes any evaluation (its rates are
  // zero): from there the step computes them first, as the uninterrupted run did.
  sim.dkd_rates_fresh = sim.step > 0;
}

std::vector<std::string> list_snapshots(const std::string& outdir) {
  std::vector<std::string> out;
  const std::filesystem::path dir = std::filesystem::path(outdir) / "parts";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  for (const auto& de : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = de.path().filename().string();
    if (name.rfind("part_", 0) == 0 && name.size() > 8 && name.substr(name.size() - 3) == ".h5")
      out.push_back(de.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

template SnapshotEntry write_snapshot<2>(Simulation<2>&, const std::string&, int);
template SnapshotEntry write_snapshot<3>(Simulation<3>&, const std::string&, int);
template SnapshotGroup write_solids<2>(const Simulation<2>&, const std::string&);
template void restore_snapshot<2>(Simulation<2>&, const SnapshotData&, const std::string&);
template void restore_snapshot<3>(Simulation<3>&, const SnapshotData&, const std::string&);
template SnapshotGroup write_solids<3>(const Simulation<3>&, const std::string&);

}  // namespace talus
