#include "io/run_summary.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "io/h5.hpp"

#ifndef TALUS_VERSION
#define TALUS_VERSION "dev"
#endif
#ifndef TALUS_GIT_DESCRIBE
#define TALUS_GIT_DESCRIBE ""
#endif
#ifndef TALUS_BUILD_TYPE
#define TALUS_BUILD_TYPE ""
#endif
#ifndef TALUS_COMPILER
#define TALUS_COMPILER ""
#endif

namespace talus {

using nlohmann::json;

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PhaseSeconds, neighbours, prepare, rates, integrate, output)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RunSegment, resumed_from, status, error, threads, t_start, t_end,
                                   step_start, step_end, wall_s, particle_steps, dt_min, dt_mean,
                                   dt_max, phases_s, module_s, peak_memory_bytes)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ModuleFigures, name, config, summary)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CaseInfo, name, file, dimension, dp, hdp, h, kernel, tmax, tout)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BuildInfo, version, git, build_type, compiler, openmp,
                                   modules_built)

namespace {

constexpr int kFormat = 1;

// The run's figures over all its segments: the last one's state, the sums of the costs.
json totals(const RunReport& r) {
  json t;
  double wall = 0, ps = 0;
  long peak = 0;
  PhaseSeconds ph;
  std::map<std::string, double> mod;
  for (const RunSegment& s : r.segments) {
    wall += s.wall_s;
    ps += s.particle_steps;
    peak = std::max(peak, s.peak_memory_bytes);
    ph.neighbours += s.phases_s.neighbours;
    ph.prepare += s.phases_s.prepare;
    ph.rates += s.phases_s.rates;
    ph.integrate += s.phases_s.integrate;
    ph.output += s.phases_s.output;
    for (const auto& [name, sec] : s.module_s) mod[name] += sec;
  }
  const RunSegment last = r.segments.empty() ? RunSegment{} : r.segments.back();
  t["status"] = last.status;
  t["error"] = last.error;
  t["threads"] = last.threads;
  t["steps"] = last.step_end;
  t["sim_time_s"] = last.t_end;
  t["wall_s"] = wall;
  t["particle_steps"] = ps;
  t["particle_steps_per_s"] = wall > 0 ? ps / wall : 0.0;
  t["ns_per_particle_step"] = ps > 0 ? 1e9 * wall / ps : 0.0;
  t["phases_s"] = ph;
  t["module_s"] = mod;
  t["peak_memory_bytes"] = peak;
  return t;
}

}  // namespace

BuildInfo this_build(std::vector<std::string> modules_built) {
  BuildInfo b;
  b.version = TALUS_VERSION;
  b.git = TALUS_GIT_DESCRIBE;
  b.build_type = TALUS_BUILD_TYPE;
  b.compiler = TALUS_COMPILER;
#ifdef _OPENMP
  b.openmp = _OPENMP;
#endif
  b.modules_built = std::move(modules_built);
  return b;
}

void write_run_json(const std::string& path, const RunReport& r) {
  json j = totals(r);
  j["format"] = kFormat;
  j["case"] = r.case_info;
  j["build"] = r.build;
  j["modules"] = r.modules;
  j["particles"] = {{"total", r.particles},        {"continuum", r.continuum},
                    {"solid", r.solid},            {"at_end", r.particles_end},
                    {"removed", r.removed}};
  j["particle_storage_bytes"] = r.particle_storage_bytes;
  j["snapshots"] = r.snapshots;
  j["segments"] = r.segments;
  write_text_atomic(path, j.dump(2) + "\n");
}

RunReport read_run_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read");
  try {
    const json j = json::parse(in);
    if (j.at("format").get<int>() != kFormat)
      throw InputError(path + ": run.json format " + j.at("format").dump() + ", expected " +
                       std::to_string(kFormat));
    RunReport r;
    j.at("case").get_to(r.case_info);
    j.at("build").get_to(r.build);
    j.at("modules").get_to(r.modules);
    const json& p = j.at("particles");
    p.at("total").get_to(r.particles);
    p.at("continuum").get_to(r.continuum);
    p.at("solid").get_to(r.solid);
    p.at("at_end").get_to(r.particles_end);
    p.at("removed").get_to(r.removed);
    j.at("particle_storage_bytes").get_to(r.particle_storage_bytes);
    j.at("snapshots").get_to(r.snapshots);
    j.at("segments").get_to(r.segments);
    return r;
  } catch (const json::exception& e) {
    throw InputError(path + ": not a run summary (" + e.what() + ")");
  }
}

}  // namespace talus
