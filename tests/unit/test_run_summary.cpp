// run.json: written atomically, read back field for field, totals summed over the segments, and
// a clear one-line error for a missing, malformed or incomplete file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "io/run_summary.hpp"
#include "test_helpers.hpp"

using namespace talus;
namespace fs = std::filesystem;

namespace {

RunSegment segment(double t0, double t1, long s0, long s1, double wall, double ps) {
  RunSegment s;
  s.status = "finished";
  s.threads = 2;
  s.t_start = t0;
  s.t_end = t1;
  s.step_start = s0;
  s.step_end = s1;
  s.wall_s = wall;
  s.particle_steps = ps;
  s.dt_min = 1e-5;
  s.dt_mean = 2e-5;
  s.dt_max = 3e-5;
  s.phases_s = {0.1 * wall, 0.1 * wall, 0.6 * wall, 0.1 * wall, 0.1 * wall};
  s.module_s = {{"soil/drucker-prager", 0.7 * wall}};
  s.peak_memory_bytes = 1000 + s1;
  return s;
}

RunReport report() {
  RunReport r;
  r.case_info = {"column", "column.xml", 2, 0.004, 1.5, 0.006, "wendland", 1.0, 0.05};
  r.build = this_build({"fluid", "soil"});
  r.modules = {{"soil/drucker-prager", {{"alpha_phi", 0.2}, {"k_c_Pa", 0.0}}, {}}};
  r.particles = 1200;
  r.continuum = 1000;
  r.solid = 200;
  r.particles_end = 1198;
  r.removed = 2;
  r.particle_storage_bytes = 480000;
  r.snapshots = 21;
  r.segments = {segment(0, 0.4, 0, 400, 10, 4.0e5)};
  r.segments.push_back(segment(0.4, 1.0, 400, 1000, 30, 6.0e5));
  r.segments.back().resumed_from = "parts/part_0008.h5";
  return r;
}

}  // namespace

TEST(RunSummary, RoundTripAndTotals) {
  test::ScratchDir dir;
  const std::string path = dir.str() + "/run.json";
  const RunReport r = report();
  write_run_json(path, r);
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  const RunReport back = read_run_json(path);
  EXPECT_EQ(back.case_info.name, "column");
  EXPECT_EQ(back.case_info.dp, 0.004);
  EXPECT_EQ(back.build.modules_built, r.build.modules_built);
  EXPECT_EQ(back.build.version, r.build.version);
  ASSERT_EQ(back.modules.size(), 1u);
  EXPECT_EQ(back.modules[0].config.at("alpha_phi"), 0.2);
  EXPECT_EQ(back.particles, 1200u);
  EXPECT_EQ(back.removed, 2);
  EXPECT_EQ(back.snapshots, 21);
  ASSERT_EQ(back.segments.size(), 2u);
  EXPECT_EQ(back.segments[1].resumed_from, "parts/part_0008.h5");
  EXPECT_EQ(back.segments[1].step_end, 1000);
  EXPECT_EQ(back.segments[1].module_s.at("soil/drucker-prager"), 21.0);

  // The totals a reader sees without adding the segments up.
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("format"), 1);
  EXPECT_EQ(j.at("case").at("name"), "column");
  EXPECT_EQ(j.at("status"), "finished");
  EXPECT_EQ(j.at("steps"), 1000);
  EXPECT_EQ(j.at("sim_time_s"), 1.0);
  EXPECT_DOUBLE_EQ(j.at("wall_s").get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(j.at("particle_steps_per_s").get<double>(), 1.0e6 / 40.0);
  EXPECT_DOUBLE_EQ(j.at("phases_s").at("rates").get<double>(), 24.0);
  EXPECT_DOUBLE_EQ(j.at("module_s").at("soil/drucker-prager").get<double>(), 28.0);
  EXPECT_EQ(j.at("peak_memory_bytes"), 2000);
  EXPECT_EQ(j.at("particles").at("at_end"), 1198);
}

TEST(RunSummary, BadFilesFailWithOneLine) {
  test::ScratchDir dir;
  const std::string path = dir.str() + "/run.json";
  auto one_line_error = [&](const std::string& text) {
    if (!text.empty()) std::ofstream(path) << text;
    try {
      read_run_json(path);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      return;
    }
    ADD_FAILURE() << "no InputError for: " << text;
  };
  one_line_error("");  // missing
  one_line_error("{\"format\": 1, \"case\": ");
  one_line_error("{\"format\": 1}");
  one_line_error("{\"format\": 2}");
  one_line_error("[1, 2]");
}
