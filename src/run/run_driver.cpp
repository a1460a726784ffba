#include "run/run_driver.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "core/simulation.hpp"
#include "core/solid.hpp"
#include "io/case_file.hpp"
#include "io/h5.hpp"
#include "io/run_summary.hpp"
#include "io/snapshot.hpp"
#include "post/vtk_export.hpp"
#include "run/probes.hpp"

#ifndef TALUS_VERSION
#define TALUS_VERSION "dev"
#endif

namespace talus {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", t / 3600, (t / 60) % 60, t % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

long peak_rss_bytes() {
  struct rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss * 1024L;
}

// Fills the simulation from the generated particles: solids to sim.solids, continuum particles
// to the group of the module that owns their material (one module instance per module name).
template <int D>
void load_particles(Simulation<D>& sim, const LoadedCase& lc) {
  const GeneratedParticles& gp = lc.parts;
  const auto& mats = lc.def.materials;
  for (std::size_t m = 0; m < mats.size(); ++m)
    if (mats[m].tag == "wall") sim.noslip_of_mat[m] = parse_wall(mats[m].xml()).noslip ? 1 : 0;

  std::map<std::string, std::vector<std::size_t>> by_module;
  std::vector<std::size_t> solids;
  for (std::size_t i = 0; i < gp.size(); ++i) {
    const MaterialDef& md = mats[gp.mat[i]];
    if (md.kind == MaterialKind::Solid)
      solids.push_back(i);
    else
      by_module[md.module].push_back(i);
  }
  auto fill = [&](ParticleSet<D>& set, const std::vector<std::size_t>& idx) {
    set.resize(idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = idx[k];
      set.pos()[k] = gp.pos[i].head<D>();
      set.vel()[k] = gp.vel[i].head<D>();
      set.rho()[k] = gp.rho[i];
      set.mass()[k] = gp.mass[i];
      set.id()[k] = gp.id[i];
      set.mat()[k] = gp.mat[i];
    }
  };
  fill(sim.solids, solids);
  for (std::size_t k = 0; k < solids.size(); ++k) {
    sim.solid_normal[k] = gp.normal[solids[k]].head<D>();
    sim.solid_body[k] = gp.body[solids[k]];
    sim.solid_acc[k] = Vec<D>::Zero();
    sim.solid_surface[k] = gp.surface[solids[k]];
  }
  sim.bodies = gp.bodies;
  sim.motions = lc.def.motions;
  const Registry& reg = Registry::instance();
  for (const auto& [name, idx] : by_module) {
    auto mod = reg.make<D>(name);
    if (!mod) throw InputError("module '" + name + "' is not part of this build");
    if (!mod->group()) throw RunError("module '" + name + "' owns no particle group");
    fill(*mod->group(), idx);
    sim.modules.push_back(std::move(mod));
  }
  // Modules of solid materials (rigid/bodies).
  std::set<std::string> solid_modules;
  for (std::size_t i : solids)
    if (!mats[gp.mat[i]].module.empty()) solid_modules.insert(mats[gp.mat[i]].module);
  for (const auto& name : solid_modules) {
    auto mod = reg.make<D>(name);
    if (!mod) throw InputError("module '" + name + "' is not part of this build");
    sim.modules.push_back(std::move(mod));
  }
  // The step runs the modules in the order of their declared stage (ModuleStage: the bodies
  // sum the reactions the continuum writes), by name within a stage.
  std::stable_sort(sim.modules.begin(), sim.modules.end(), [&](const auto& a, const auto& b) {
    return reg.stage(a->name()) < reg.stage(b->name());
  });
}

// Bytes held by the particle columns of the solids and of every module's group.
template <int D>
std::size_t storage_bytes(const Simulation<D>& sim) {
  std::size_t bytes = sim.solids.bytes_per_particle() * sim.solids.size();
  for (const auto& m : sim.modules)
    if (const auto* g = m->group()) bytes += g->bytes_per_particle() * g->size();
  return bytes;
}

template <int D>
void log_config(std::ostream& log, const Simulation<D>& sim, const LoadedCase& lc, int threads) {
  const CaseDef& cd = lc.def;
  const Constants& c = sim.constants;
  log << "talus " << TALUS_VERSION << " run of case '" << cd.name << "' (" << cd.file << ")\n"
      << "dimension = " << D << (D == 2 ? " (plane, x-y, y up)" : " (z up)") << "\n"
      << "threads = " << threads << "\n"
      << "particles = " << sim.num_particles() << " (continuum " << sim.num_continuum()
      << ", solid " << sim.solids.size() << ")\n"
      << "domain = [" << sim.lo.transpose() << "] to [" << sim.hi.transpose() << "] m"
      << (sim.periodic.on ? ", periodic along x (period " + std::to_string(sim.periodic.L) + " m)" : std::string())
      << "\n"
      << "dp = " << c.dp << " m, hdp = " << c.hdp << ", h = " << c.h() << " m, kernel = "
      << kernel_name(c.kernel) << " (support 2h)\n"
      << "gravity = [" << sim.gravity.transpose() << "] m/s^2\n"
      << "cfl = " << c.cfl << " (dt = cfl * min(sqrt(h/|a|), h/(c + h max|mu|)))\n"
      << "integrator = " << sim.exec.integrator << ", dtmin = " << sim.exec.dtmin
      << " s, dtmax = " << sim.exec.dtmax << " s"
      << (sim.exec.dtini > 0 ? ", dtini = " + std::to_string(sim.exec.dtini) + " s" : "") << "\n"
      << "tmax = " << sim.exec.tmax << " s, tout = " << sim.exec.tout << " s, probes every "
      << (sim.exec.probe_every > 0 ? std::to_string(sim.exec.probe_every) + " s" : "step") << "\n"
      << "neighbour search: cell-linked list over 2h + 0.2h (cells half as wide), particles\n"
      << "  reordered by cell whenever one may have moved 0.2h since the last sort\n";
  for (std::size_t m = 0; m < sim.materials.size(); ++m)
    if (sim.materials[m].tag == "wall")
      log << "wall material '" << sim.materials[m].name << "': "
          << (sim.noslip_of_mat[m] ? "no-slip" : "free-slip") << "\n";
  for (const auto& m : sim.modules) m->log_config(log);
  const std::size_t bytes = storage_bytes(sim);
  log << "particle storage = " << bytes << " bytes ("
      << (sim.num_particles() ? bytes / sim.num_particles() : 0) << " bytes/particle)\n";
  log.flush();
}

// Restores the last complete snapshot of `out` into `sim` and lists the snapshots up to it in
// `entries`; returns its file name. Leftover temporaries of an interrupted write are removed.
// Snapshots are renamed into place only once complete, so the last one is whole unless the
// disk itself corrupted it: then it says so rather than silently going further back.
template <int D>
std::string resume_state(Simulation<D>& sim, const std::string& out, std::vector<SnapshotEntry>& entries) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& de : fs::directory_iterator(fs::path(out) / "parts", ec))
    if (de.path().extension() == ".tmp") fs::remove(de.path(), ec);
  const auto files = list_snapshots(out);
  if (files.empty()) throw InputError(out + ": nothing to resume (no snapshot in parts/)");
  const std::string last = files.back();
  const SnapshotData snap = read_snapshot(last);
  restore_snapshot(sim, snap, last);
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string rel = "parts/" + fs::path(files[k]).filename().string();
    char expect[48];  // "parts/part_" + up to 20 digits + ".h5"
    std::snprintf(expect, sizeof expect, "parts/part_%04zu.h5", k);
    if (rel != expect) throw InputError(out + ": snapshots are not numbered 0.." + std::to_string(files.size() - 1) + " (found " + rel + ")");
    entries.push_back(describe_snapshot(out, rel, static_cast<int>(k)));
  }
  return "parts/" + fs::path(last).filename().string();
}

// JSON has no infinity or NaN: such figures are left out of run.json.
std::map<std::string, double> finite_only(std::map<std::string, double> f) {
  for (auto it = f.begin(); it != f.end();) it = std::isfinite(it->second) ? std::next(it) : f.erase(it);
  return f;
}

// The part of run.json that the run's start fixes: the case, the build, the particles as
// generated, the modules' settings, and on resume the segments of the earlier invocations.
template <int D>
RunReport start_report(const Simulation<D>& sim, const LoadedCase& lc, const Execution& ex,
                       const std::string& json_path, bool resume) {
  RunReport r;
  const CaseDef& cd = lc.def;
  const Constants& c = sim.constants;
  r.case_info = {cd.name, cd.file, D, c.dp, c.hdp, c.h(), kernel_name(c.kernel), ex.tmax, ex.tout};
  r.build = this_build(Registry::instance().module_names());
  r.particles = sim.num_particles();
  r.continuum = sim.num_continuum();
  r.solid = sim.solids.size();
  r.particle_storage_bytes = static_cast<long>(storage_bytes(sim));
  for (const auto& m : sim.modules) r.modules.push_back({m->name(), finite_only(m->config_figures()), {}});
  if (resume && std::filesystem::exists(json_path)) {
    try {
      r.segments = read_run_json(json_path).segments;
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + "; remove it to resume without the earlier segments");
    }
    // A segment still "running" was killed: its figures stand as of its last snapshot, the
    // one this run resumes from, and what it computed after that is done again here.
    if (!r.segments.empty() && r.segments.back().status == "running") r.segments.back().status = "interrupted";
  }
  return r;
}

// Keeps the header and the rows of probes.csv up to time t (the snapshot resumed from), so that
// the resumed run appends where it restarts.
void keep_probe_rows_until(const std::string& path, const std::string& header, double t) {
  std::ifstream in(path);
  std::string line, text;
  if (!std::getline(in, line) || line != header)
    throw InputError(path + ": missing or its header differs from the case's probes; cannot resume");
  text = line + "\n";
  while (std::getline(in, line)) {
    double tr;
    const auto comma = line.find(',');
    if (comma == std::string::npos || !parse_double(line.substr(0, comma), tr)) break;  // torn row
    if (tr > t + 1e-12 * std::max(1.0, t)) break;
    text += line + "\n";
  }
  write_text_atomic(path, text);
}

template <int D>
RunSummary run_dim(const RunOptions& opt, LoadedCase& lc) {
  const CaseDef& cd = lc.def;
  Execution ex = cd.execution;
  if (opt.tmax > 0) ex.tmax = opt.tmax;
  Simulation<D> sim(cd.constants, cd.materials, ex, lc.parts.domain_lo.head<D>(),
                    lc.parts.domain_hi.head<D>(), cd.periodic_x);
  load_particles(sim, lc);
  if (sim.modules.empty())
    throw InputError(cd.file + ": the case has no continuum particles (fluid or soil) to simulate");
  // Set up from the case's initial particles even when resuming: derived constants (the
  // fluid's c0 from its initial height) and the material probes' particles come from t = 0.
  sim.setup(true);
  ProbeSet<D> probes(cd.probes, sim);

  const int threads = omp_get_max_threads();
  const std::string& out = opt.outdir;
  const std::string json_path = out + "/run.json";
  RunReport report = start_report(sim, lc, ex, json_path, opt.resume);
  std::vector<SnapshotEntry> entries;
  std::string resumed_from;
  if (opt.resume) resumed_from = resume_state(sim, out, entries);
  const double t_start = sim.time;
  const long step_start = sim.step;

  // A fresh run leaves no summary of an earlier run in its folder until it writes its own.
  std::error_code no_json;
  if (!opt.resume) std::filesystem::remove(json_path, no_json);
  std::ofstream log(out + "/run.log", opt.resume ? std::ios::app : std::ios::trunc);
  if (!log) throw RunError(out + "/run.log: cannot write");
  if (opt.resume)
    log << "\nresumed from " << resumed_from << ": t = " << sim.time << " s, step " << sim.step
        << ", threads = " << threads << "\n";
  else
    log_config(log, sim, lc, threads);

  std::ofstream pcsv;
  if (!probes.empty()) {
    if (opt.resume) {
      keep_probe_rows_until(out + "/probes.csv", probes.header(), sim.time);
      pcsv.open(out + "/probes.csv", std::ios::app);
    } else {
      pcsv.open(out + "/probes.csv", std::ios::trunc);
    }
    if (!pcsv) throw RunError(out + "/probes.csv: cannot write");
    if (!opt.resume) pcsv << probes.header() << "\n" << probes.sample(sim) << "\n";
  }

  // Module time series (bodies.csv), sampled every bodies_every: the probes' interval when
  // that is given, else a tenth of tout (a row per body per step would be most of the output).
  struct Series {
    Module<D>* mod;
    std::size_t k;
    std::string path, header;
    std::ofstream os;
  };
  std::vector<Series> series;
  for (auto& m : sim.modules) {
    const auto names = m->series_names();
    for (std::size_t k = 0; k < names.size(); ++k) {
      Series sr{m.get(), k, out + "/" + names[k] + ".csv", m->series_header(k), {}};
      if (opt.resume) {
        keep_probe_rows_until(sr.path, sr.header, sim.time);
        sr.os.open(sr.path, std::ios::app);
      } else {
        sr.os.open(sr.path, std::ios::trunc);
      }
      if (!sr.os) throw RunError(sr.path + ": cannot write");
      if (!opt.resume) sr.os << sr.header << "\n" << m->series_rows(k, sim);
      series.push_back(std::move(sr));
    }
  }
  const double series_every =
      ex.bodies_every > 0 ? ex.bodies_every : ex.probe_every > 0 ? ex.probe_every : ex.tout / 10;
  double next_series = (std::floor(sim.time / series_every + 1e-9) + 1) * series_every;

  const SnapshotGroup solids = write_solids(sim, out);
  std::unique_ptr<VtkSeries> vtk;
  if (ex.vtk) vtk = std::make_unique<VtkSeries>(out, "");
  auto snapshot = [&]() {
    const double t0 = omp_get_wtime();
    // The series first: a kill right after the snapshot is renamed into place must not find
    // rows up to its time still in a buffer (resume keeps the rows up to the snapshot, so a
    // lost row would be missing for good; found by resume_check.py).
    if (pcsv.is_open()) {
      pcsv.flush();
      if (!pcsv) throw RunError(out + "/probes.csv: write failed (disk full?)");
    }
    for (auto& sr : series) {
      sr.os.flush();
      if (!sr.os) throw RunError(sr.path + ": write failed (disk full?)");
    }
    entries.push_back(write_snapshot(sim, out, static_cast<int>(entries.size())));
    write_parts_xmf(out, entries, solids, D, sim.constants.dp);
    if (vtk) vtk->add(out + "/" + entries.back().file);
    log << "snapshot " << entries.back().index << ": t = " << sim.time << " s, step " << sim.step
        << ", particles " << sim.num_particles() << ", removed " << sim.removed << "\n";
    log.flush();
    // A resumed run starts with fresh neighbour grids: sort here too, so that both sort at the
    // same steps and a resumed run repeats an uninterrupted one bit for bit.
    for (auto& m : sim.modules) m->reset_neighbours();
    sim.reset_solid_grid();
    sim.phases.output += omp_get_wtime() - t0;
  };
  if (opt.resume) {
    write_parts_xmf(out, entries, solids, D, sim.constants.dp);
    if (vtk)
      for (const auto& e : entries) vtk->add(out + "/" + e.file);
  } else {
    snapshot();
  }

  const Clock::time_point start = Clock::now();
  double particle_steps = 0;
  // run.json with this invocation's segment added: "running" after each snapshot (so that a
  // run killed part way, as a long campaign's runs are, leaves its cost up to its last
  // snapshot), "finished" or "failed" at the end.
  auto write_report = [&](const std::string& status, const std::string& error, double wall_s) {
    RunSegment seg;
    seg.resumed_from = resumed_from;
    seg.status = status;
    seg.error = error;
    seg.threads = threads;
    seg.t_start = t_start;
    seg.t_end = sim.time;
    seg.step_start = step_start;
    seg.step_end = sim.step;
    seg.wall_s = wall_s;
    seg.particle_steps = particle_steps;
    seg.dt_min = sim.stats.dt_min;
    seg.dt_mean = sim.stats.steps ? sim.stats.dt_sum / sim.stats.steps : 0;
    seg.dt_max = sim.stats.dt_max;
    const PhaseTimes& ph = sim.phases;
    seg.phases_s = {ph.neighbours, ph.prepare, ph.rates, ph.integrate, ph.output};
    for (std::size_t k = 0; k < sim.modules.size() && k < ph.module.size(); ++k)
      seg.module_s[sim.modules[k]->name()] += ph.module[k];
    seg.peak_memory_bytes = peak_rss_bytes();
    RunReport r = report;
    for (std::size_t k = 0; k < sim.modules.size() && k < r.modules.size(); ++k)
      r.modules[k].summary = finite_only(sim.modules[k]->summary_figures());
    r.particles_end = sim.num_particles();
    r.removed = sim.removed;
    r.snapshots = static_cast<int>(entries.size());
    r.segments.push_back(seg);
    write_run_json(json_path, r);
  };
  double last_progress = 0;
  // Output and probe times are multiples of tout and every (not sums of them), so that a
  // resumed run lands on exactly the same times.
  auto next_multiple = [](double t, double step) {
    return (std::floor(t / step + 1e-9) + 1) * step;
  };
  double next_out = next_multiple(sim.time, ex.tout);
  double next_probe = ex.probe_every > 0 ? next_multiple(sim.time, ex.probe_every) : 0;
  const double t_end = ex.tmax;
  const double eps = 1e-12 * std::max(1.0, t_end);
  try {
    while (sim.time < t_end - eps) {
      sim.t_stop = std::min(next_out, t_end);
      sim.advance();
      particle_steps += static_cast<double>(sim.num_particles());
      if (pcsv.is_open() && (ex.probe_every <= 0 || sim.time >= next_probe - eps)) {
        const double t0 = omp_get_wtime();
        pcsv << probes.sample(sim) << "\n";
        sim.phases.output += omp_get_wtime() - t0;
        if (ex.probe_every > 0) next_probe = next_multiple(sim.time, ex.probe_every);
      }
      if (!series.empty() && sim.time >= next_series - eps) {
        const double t0 = omp_get_wtime();
        for (auto& sr : series) sr.os << sr.mod->series_rows(sr.k, sim);
        sim.phases.output += omp_get_wtime() - t0;
        next_series = next_multiple(sim.time, series_every);
      }
      if (sim.time >= next_out - eps || sim.time >= t_end - eps) {
        snapshot();
        next_out = next_multiple(sim.time, ex.tout);
        if (sim.time < t_end - eps) {
          const double t0 = omp_get_wtime();
          write_report("running", "", seconds_since(start));
          sim.phases.output += omp_get_wtime() - t0;
        }
      }
      const double wall = seconds_since(start);
      if (!opt.quiet && wall - last_progress >= ex.progress_every) {
        last_progress = wall;
        const double frac = sim.time / t_end;
        const double eta = frac > 0 ? wall * (1 - frac) / frac : NAN;
        std::fprintf(stderr,
                     "t = %.5g s (%5.1f%%)  step %ld  dt %.3g s  %.3g M particle-steps/s  "
                     "particles %zu (removed %ld)  ETA %s\n",
                     sim.time, 100 * frac, sim.step, sim.dt, particle_steps / wall * 1e-6,
                     sim.num_particles(), sim.removed, hms(eta).c_str());
      }
    }
  } catch (const RunError& e) {
    if (pcsv.is_open()) pcsv.flush();
    for (auto& sr : series) sr.os.flush();
    log << "FAILED: " << e.what() << "\n"
        << "snapshots written before the failure are intact: " << entries.size() << "\n";
    log.flush();
    // The summary is kept where it can be; the run's own error is the one reported.
    try {
      write_report("failed", e.what(), seconds_since(start));
    } catch (const std::exception&) {
    }
    throw;
  }

  RunSummary s;
  s.steps = sim.step;
  s.sim_time = sim.time;
  s.wall_s = seconds_since(start);
  s.particle_steps_per_s = s.wall_s > 0 ? particle_steps / s.wall_s : 0;
  s.particles = sim.num_particles();
  s.removed = sim.removed;
  const PhaseTimes& ph = sim.phases;
  const double tot = std::max(ph.total(), 1e-30);
  log << std::setprecision(6) << "finished: t = " << sim.time << " s, steps = " << sim.step
      << ", snapshots = " << entries.size() << "\n"
      << "wall time = " << s.wall_s << " s, particle-steps/s = " << s.particle_steps_per_s
      << ", ns per particle-step = "
      << (particle_steps > 0 ? 1e9 * s.wall_s / particle_steps : 0) << "\n"
      << "dt min/mean/max = " << sim.stats.dt_min << " / "
      << (sim.stats.steps ? sim.stats.dt_sum / sim.stats.steps : 0) << " / " << sim.stats.dt_max
      << " s\n"
      << "particles removed (left the domain) = " << sim.removed << "\n"
      << "phases: neighbours " << 100 * ph.neighbours / tot << "%, prepare "
      << 100 * ph.prepare / tot << "%, rates " << 100 * ph.rates / tot << "%, integrate "
      << 100 * ph.integrate / tot << "%, output " << 100 * ph.output / tot << "%\n";
  log << "modules (share of the run, all their hooks):";
  for (std::size_t k = 0; k < sim.modules.size() && k < ph.module.size(); ++k)
    log << (k ? ", " : " ") << sim.modules[k]->name() << " " << 100 * ph.module[k] / tot << "%";
  log << "\n"
      << "peak memory = " << peak_rss_bytes() << " bytes ("
      << (s.particles ? peak_rss_bytes() / static_cast<long>(s.particles) : 0)
      << " bytes/particle incl. the program)\n";
  for (const auto& m : sim.modules) m->log_summary(log);
  log.flush();
  write_report("finished", "", s.wall_s);
  return s;
}

}  // namespace

RunSummary run_case(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  LoadedCase lc = read_case(opt.outdir);
  return lc.def.constants.dim == 2 ? run_dim<2>(opt, lc) : run_dim<3>(opt, lc);
}

}  // namespace talus
