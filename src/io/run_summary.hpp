// run.json: the machine-readable summary of `talus run` beside the human run.log (the fields
// are documented in docs/case-format.md, "run.json"). One segment per `talus run` invocation
// that ended, finished or failed; a resumed run adds its segment to those already there, and the
// totals (wall time, particle-steps, phase seconds) are the sums over the segments.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace talus {

// Wall seconds of each phase of the step (core/simulation.hpp, PhaseTimes).
struct PhaseSeconds {
  double neighbours = 0, prepare = 0, rates = 0, integrate = 0, output = 0;
};

// One invocation of `talus run` (a fresh run or a resume).
struct RunSegment {
  std::string resumed_from;  // "" for a run from t = 0, else the snapshot it went on from
  std::string status;        // "finished" or "failed"
  std::string error;         // the failure's message; "" when finished
  int threads = 0;
  double t_start = 0, t_end = 0;  // simulated time, s
  long step_start = 0, step_end = 0;
  double wall_s = 0;
  double particle_steps = 0;  // the sum over the steps of the particles stepped
  double dt_min = 0, dt_mean = 0, dt_max = 0;
  PhaseSeconds phases_s;
  std::map<std::string, double> module_s;  // module name -> seconds in all its hooks
  long peak_memory_bytes = 0;
};

// A physics module in use: the numbers it logs with its settings (config) and at the end of the
// run (summary), by name.
struct ModuleFigures {
  std::string name;
  std::map<std::string, double> config, summary;
};

struct CaseInfo {
  std::string name, file;  // the case's name and the XML file it was generated from
  int dimension = 2;
  double dp = 0, hdp = 0, h = 0;
  std::string kernel;
  double tmax = 0, tout = 0;  // s, as run (--tmax included)
};

struct BuildInfo {
  std::string version;     // the project's version
  std::string git;         // `git describe` when the build was configured; "" outside git
  std::string build_type;  // CMAKE_BUILD_TYPE
  std::string compiler;    // compiler id and version
  int openmp = 0;          // the OpenMP specification date (_OPENMP, yyyymm)
  std::vector<std::string> modules_built;  // TALUS_MODULES of the build
};

// The build that this program is.
BuildInfo this_build(std::vector<std::string> modules_built);

struct RunReport {
  CaseInfo case_info;
  BuildInfo build;
  std::vector<ModuleFigures> modules;
  std::size_t particles = 0, continuum = 0, solid = 0;  // as generated (t = 0)
  std::size_t particles_end = 0;
  long removed = 0;  // particles that left the domain, up to the end of the last segment
  long particle_storage_bytes = 0;
  int snapshots = 0;
  std::vector<RunSegment> segments;
};

// Writes the report to `path` atomically (a temporary renamed into place); throws RunError if it
// cannot be written.
void write_run_json(const std::string& path, const RunReport& r);
// Reads a run.json; throws InputError (one line) if it is missing, is not JSON or lacks a field.
RunReport read_run_json(const std::string& path);

}  // namespace talus
