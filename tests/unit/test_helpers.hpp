// Small helpers shared by the tests: a minimal valid case and a scratch directory.
#pragma once
#include <filesystem>
#include <random>
#include <string>
#include <vector>
#include <fstream>
#include <sstream>
#include <map>

#include "case/case_def.hpp"
#include "case/particle_generator.hpp"
#include "io/case_file.hpp"
#include "run/run_driver.hpp"

namespace talus::test {

// A minimal valid 2D case; `extra_materials`, `geometry` and `tail` are spliced in.
inline std::string minimal_case(const std::string& geometry =
                                    "<box material=\"water\" min=\"0 0\" max=\"0.1 0.1\"/>",
                                const std::string& constants = "dp=\"0.01\"",
                                const std::string& tail = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<talus version=\"1\" name=\"t\" dim=\"2\">\n"
         "  <constants " + constants + "/>\n"
         "  <materials>\n"
         "    <fluid name=\"water\"/>\n"
         "    <wall name=\"wall\"/>\n"
         "  </materials>\n"
         "  <geometry>\n    " + geometry + "\n  </geometry>\n"
         "  <execution tmax=\"0.01\" tout=\"0.005\"/>\n" + tail +
         "</talus>\n";
}

// A fresh directory under the system temp dir, removed when the object goes.
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           ("talus_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

// gencase + run of a case given as text, into `dir`; what `talus gencase` and `talus run` do.
inline RunSummary gencase_and_run(const std::string& xml, const std::string& dir, double tmax = 0,
                                  int threads = 0) {
  const CaseDef cd = read_case_text(xml, "test.xml");
  write_case(dir, cd, generate_particles(cd));
  RunOptions opt;
  opt.outdir = dir;
  opt.quiet = true;
  opt.tmax = tmax;
  opt.threads = threads;
  return run_case(opt);
}

// bodies.csv of a run as rows of numbers, the name column (the third) skipped: time, body,
// then the rest in the header's order.
inline std::vector<std::vector<double>> bodies_csv(const std::string& outdir) {
  std::ifstream in(outdir + "/bodies.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<double> r;
    int k = 0;
    for (std::string v; std::getline(ls, v, ','); ++k)
      if (k != 2) r.push_back(std::stod(v));
    rows.push_back(r);
  }
  return rows;
}

// probes.csv as columns by header name.
inline std::map<std::string, std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  if (!std::getline(in, line)) return cols;
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string v; std::getline(ls, v, ',') && k < names.size(); ++k)
      cols[names[k]].push_back(std::stod(v));
  }
  return cols;
}

}  // namespace talus::test
