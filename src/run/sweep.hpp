// talus sweep: run a set of cases (a parametric study) with N local workers, or as a Slurm job
// array. Each case CASE.xml goes to OUT/<stem>/ (gencase, then run). A case that finished is
// skipped (its OUT/<stem>/sweep.done marker), one that stopped part way is resumed from its
// last snapshot (talus run --resume), so a sweep can be started again after a kill, a crash
// or a node failure and only does what is left. Each case's output of the two commands goes
// to OUT/<stem>/sweep.log; OUT/sweep.csv lists every case with its status and wall time.
#pragma once
#include <string>
#include <vector>

namespace talus {

struct SweepOptions {
  std::vector<std::string> cases;  // case files, in the order the sweep numbers them
  std::string outdir;
  std::string exe;                 // the talus executable the workers run
  int workers = 1;
  int threads = 0;                 // OpenMP threads per run; 0: cores / workers (at least 1)
  double tmax = 0;                 // > 0: passed to talus run --tmax
  long only = -1;                  // >= 0: run this case alone, in the foreground (an array task)
  bool slurm = false;              // write OUT/sweep.sbatch (a job array) instead of running
  bool submit = false;             // ... and submit it with sbatch
  std::string sbatch_options;      // extra #SBATCH lines' options, e.g. "--partition=debug"
  bool quiet = false;
};

// Case files from the command line: files as given, directories as their *.xml (sorted), and
// the lines of list files (--list). Throws InputError for a missing file or two cases with the
// same stem (they would share an output directory).
std::vector<std::string> collect_sweep_cases(const std::vector<std::string>& paths,
                                             const std::vector<std::string>& list_files);

// Runs (or, with slurm, writes and maybe submits) the sweep. Returns the number of cases that
// failed. Throws InputError for bad options, RunError when a worker cannot be started.
int run_sweep(const SweepOptions& opt);

}  // namespace talus
