#include "run/sweep.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "io/h5.hpp"
#include "io/snapshot.hpp"

extern char** environ;

namespace talus {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

// What is left to do for a case.
enum class Todo { Skip, Fresh, Resume };

Todo todo_for(const std::string& dir) {
  if (fs::exists(fs::path(dir) / "sweep.done")) return Todo::Skip;
  if (fs::exists(fs::path(dir) / "case.h5") && !list_snapshots(dir).empty()) return Todo::Resume;
  return Todo::Fresh;
}

// Starts `argv` with stdout and stderr appended to `log`; returns the pid.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw RunError("sweep: cannot start " + argv[0] + ": " + std::strerror(rc));
  return pid;
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// One case in flight: gencase (fresh cases), then run.
struct Job {
  std::size_t index = 0;
  std::string name, dir, log;
  int stage = 0;  // 0 gencase, 1 run
  pid_t pid = 0;
  Clock::time_point start;
};

struct Result {
  std::string status = "pending";
  int code = 0;
  double wall = 0;
};

std::vector<std::string> run_args(const SweepOptions& o, const std::string& dir, int threads, bool resume) {
  std::vector<std::string> a{o.exe, "run", dir, "--quiet", "--threads", std::to_string(threads)};
  if (resume) a.push_back("--resume");
  if (o.tmax > 0) {
    std::ostringstream t;
    t.precision(17);
    t << o.tmax;
    a.insert(a.end(), {"--tmax", t.str()});
  }
  return a;
}

void write_summary(const SweepOptions& o, const std::vector<Result>& res) {
  std::ostringstream s;
  s << "case,file,status,exit_code,wall_s\n";
  for (std::size_t k = 0; k < o.cases.size(); ++k)
    s << stem_of(o.cases[k]) << "," << o.cases[k] << "," << res[k].status << "," << res[k].code << ","
      << res[k].wall << "\n";
  write_text_atomic(o.outdir + "/sweep.csv", s.str());
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// OUT/sweep_cases.txt and OUT/sweep.sbatch: one array task per case, each running this sweep
// with --only on its index, so a task skips a finished case and resumes a broken one too.
int write_slurm(const SweepOptions& o, int threads) {
  const std::string out = fs::absolute(o.outdir).string();
  std::ostringstream list;
  for (const auto& c : o.cases) list << fs::absolute(c).string() << "\n";
  write_text_atomic(out + "/sweep_cases.txt", list.str());
  std::ostringstream sh;
  sh << "#!/bin/bash\n"
     << "# Written by talus sweep: one array task per line of sweep_cases.txt.\n"
     << "#SBATCH --job-name=talus-sweep\n"
     << "#SBATCH --array=0-" << o.cases.size() - 1 << "\n"
     << "#SBATCH --ntasks=1\n"
     << "#SBATCH --cpus-per-task=" << threads << "\n"
     << "#SBATCH --output=" << out << "/slurm-%A_%a.out\n";
  if (!o.sbatch_options.empty()) sh << "#SBATCH " << o.sbatch_options << "\n";
  sh << "exec " << shell_quote(fs::absolute(o.exe).string()) << " sweep --list " << shell_quote(out + "/sweep_cases.txt")
     << " --out " << shell_quote(out) << " --only \"$SLURM_ARRAY_TASK_ID\" --threads " << threads;
  if (o.tmax > 0) sh << " --tmax " << o.tmax;
  sh << " --quiet\n";
  const std::string script = out + "/sweep.sbatch";
  write_text_atomic(script, sh.str());
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  std::printf("sweep: wrote %s (%zu array tasks) and %s/sweep_cases.txt\n", script.c_str(), o.cases.size(),
              out.c_str());
  if (!o.submit) {
    std::printf("sweep: submit it with: sbatch %s\n", script.c_str());
    return 0;
  }
  FILE* p = popen(("sbatch --parsable " + shell_quote(script) + " 2>&1").c_str(), "r");
  if (!p) throw RunError("sweep: cannot run sbatch");
  std::string reply;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) reply += buf;
  const int rc = pclose(p);
  while (!reply.empty() && (reply.back() == '\n' || reply.back() == '\r')) reply.pop_back();
  if (rc != 0) throw RunError("sweep: sbatch failed: " + reply);
  const std::string job = reply.substr(0, reply.find(';'));
  write_text_atomic(out + "/slurm_job_id", job + "\n");
  std::printf("sweep: submitted job array %s (%zu tasks); results in %s/<case>/, squeue -j %s\n", job.c_str(),
              o.cases.size(), out.c_str(), job.c_str());
  return 0;
}

}  // namespace

std::vector<std::string> collect_sweep_cases(const std::vector<std::string>& paths,
                                             const std::vector<std::string>& list_files) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> xs;
      for (const auto& de : fs::directory_iterator(p, ec))
        if (de.path().extension() == ".xml") xs.push_back(de.path().string());
      std::sort(xs.begin(), xs.end());
      if (xs.empty()) throw InputError(p + ": no case files (*.xml) in this directory");
      out.insert(out.end(), xs.begin(), xs.end());
    } else if (fs::is_regular_file(p, ec)) {
      out.push_back(p);
    } else {
      throw InputError(p + ": no such case file or directory");
    }
  }
  for (const auto& l : list_files) {
    std::ifstream in(l);
    if (!in) throw InputError(l + ": cannot read the case list");
    int line = 0;
    for (std::string s; std::getline(in, s);) {
      ++line;
      if (s.empty() || s[0] == '#') continue;
      if (!fs::is_regular_file(s)) throw InputError(l + ":" + std::to_string(line) + ": no such case file: " + s);
      out.push_back(s);
    }
  }
  if (out.empty()) throw InputError("sweep: no cases given");
  std::map<std::string, std::string> seen;
  for (const auto& c : out) {
    auto [it, fresh] = seen.emplace(stem_of(c), c);
    if (!fresh) throw InputError(c + ": same name as " + it->second + " (both would run in the same output directory)");
  }
  return out;
}

int run_sweep(const SweepOptions& o) {
  if (o.workers < 1) throw InputError("sweep: --workers must be at least 1");
  fs::create_directories(o.outdir);
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / o.workers);
  if (o.slurm) return write_slurm(o, threads);
  if (o.only >= static_cast<long>(o.cases.size()))
    throw InputError("sweep: --only " + std::to_string(o.only) + ": the sweep has " +
                     std::to_string(o.cases.size()) + " cases (0 .. " + std::to_string(o.cases.size() - 1) + ")");

  std::vector<Result> res(o.cases.size());
  std::vector<std::size_t> queue;
  for (std::size_t k = 0; k < o.cases.size(); ++k) {
    if (o.only >= 0 && static_cast<long>(k) != o.only) continue;
    const std::string dir = o.outdir + "/" + stem_of(o.cases[k]);
    if (todo_for(dir) == Todo::Skip) {
      res[k].status = "done (skipped)";
      continue;
    }
    queue.push_back(k);
  }
  if (!o.quiet)
    std::printf("sweep: %zu cases, %zu to run with %d worker(s) x %d thread(s) (%zu already done)\n", o.cases.size(),
                queue.size(), o.workers, threads, o.only >= 0 ? 0 : o.cases.size() - queue.size());
  std::map<pid_t, Job> running;
  std::size_t next = 0;
  int failed = 0;
  auto start_job = [&](std::size_t k) {
    Job j;
    j.index = k;
    j.name = stem_of(o.cases[k]);
    j.dir = o.outdir + "/" + j.name;
    fs::create_directories(j.dir);
    fs::remove(fs::path(j.dir) / "sweep.failed");
    j.log = j.dir + "/sweep.log";
    j.start = Clock::now();
    if (todo_for(j.dir) == Todo::Resume) {
      j.stage = 1;
      j.pid = spawn(run_args(o, j.dir, threads, true), j.log);
    } else {
      j.stage = 0;
      j.pid = spawn({o.exe, "gencase", o.cases[k], j.dir, "--force"}, j.log);
    }
    res[k].status = "running";
    running[j.pid] = j;
  };
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && static_cast<int>(running.size()) < o.workers) start_job(queue[next++]);
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw RunError("sweep: waiting for the workers failed");
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Job j = it->second;
    running.erase(it);
    const int code = exit_code(status);
    Result& r = res[j.index];
    if (code == 0 && j.stage == 0) {
      j.stage = 1;
      j.pid = spawn(run_args(o, j.dir, threads, false), j.log);
      running[j.pid] = j;
      continue;
    }
    r.wall = std::chrono::duration<double>(Clock::now() - j.start).count();
    r.code = code;
    if (code == 0) {
      r.status = "done";
      write_text_atomic(j.dir + "/sweep.done", "ok\n");
    } else {
      r.status = j.stage == 0 ? "gencase failed" : "run failed";
      write_text_atomic(j.dir + "/sweep.failed", std::to_string(code) + "\n");
      ++failed;
    }
    if (!o.quiet)
      std::printf("sweep: %-16s %-14s exit %d, %.1f s (log %s)\n", j.name.c_str(), r.status.c_str(), code, r.wall,
                  j.log.c_str());
    std::fflush(stdout);
    if (o.only < 0) write_summary(o, res);
  }
  if (o.only < 0) write_summary(o, res);
  if (!o.quiet) {
    std::size_t done = 0;
    for (const auto& r : res) done += r.status.rfind("done", 0) == 0;
    std::printf("sweep: %zu of %zu cases done, %d failed; %s/sweep.csv\n", done, o.cases.size(), failed,
                o.outdir.c_str());
  }
  return failed;
}

}  // namespace talus
