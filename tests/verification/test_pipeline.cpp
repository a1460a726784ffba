// The pipeline around the solver: snapshots at exact output times, the XDMF index, in-run probes
// against `talus measure` on the same states (the same interpolation, so they must agree to
// round-off), the VTU export, and a run that fails cleanly with its snapshots intact.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../unit/test_helpers.hpp"
#include "core/errors.hpp"
#include "io/run_summary.hpp"
#include "io/snapshot.hpp"
#include "post/measure.hpp"
#include "post/vtk_export.hpp"

using namespace talus;
namespace fs = std::filesystem;

namespace {
const char* kSmallDamBreak = R"(<?xml version="1.0"?>
<talus version="1" name="small" dim="2">
  <constants dp="0.04" hdp="1.5"/>
  <materials>
    <fluid name="water" coefsound="20"/>
    <wall name="tank"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="2 1.5" fill="shell" layers="3" open="top"/>
    <box material="water" min="0 0" max="0.48 1"/>
  </geometry>
  <domain min="-0.2 -0.2" max="2.2 2"/>
  <execution tmax="0.1" tout="0.02"/>
  <probes every="0">
    <point name="P" pos="0.3 0.3" vars="vel,rho,p"/>
    <material name="M" pos="0.44 0.02" radius="0.05"/>
    <front name="F" material="water" dir="+x"/>
  </probes>
</talus>
)";
}  // namespace

TEST(Pipeline, SnapshotsProbesMeasureAndVtkAgree) {
  test::ScratchDir dir;
  const RunSummary s = test::gencase_and_run(kSmallDamBreak, dir.str());
  EXPECT_NEAR(s.sim_time, 0.1, 1e-12);

  // Six snapshots at exactly 0, 0.02, ..., 0.1 s.
  const auto files = list_snapshots(dir.str());
  ASSERT_EQ(files.size(), 6u);
  for (std::size_t k = 0; k < files.size(); ++k) {
    const SnapshotData sd = read_snapshot(files[k]);
    EXPECT_NEAR(sd.time, 0.02 * k, 1e-12);
    EXPECT_EQ(sd.groups.at("fluid").n, 12u * 25u);
  }
  for (const auto& e : fs::directory_iterator(dir.path / "parts"))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  std::ifstream xmf(dir.path / "parts.xmf");
  std::stringstream xs;
  xs << xmf.rdbuf();
  EXPECT_NE(xs.str().find("parts/part_0005.h5:/fluid/pos"), std::string::npos);
  EXPECT_NE(xs.str().find("parts/solid.h5:/solid/pos"), std::string::npos);

  // talus measure at the probe point equals the in-run probe (sampled every step) at the
  // snapshot times.
  const auto probe = test::read_csv(dir.str() + "/probes.csv");
  MeasureOptions mo;
  mo.outdir = dir.str();
  mo.points = {Eigen::Vector3d(0.3, 0.3, 0)};
  std::stringstream csv;
  ASSERT_EQ(measure(mo, csv), 6);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time,P0.vx,P0.vy,P0.rho,P0.p");
  int matched = 0;
  while (std::getline(csv, line)) {
    std::stringstream ls(line);
    std::vector<double> v;
    for (std::string tok; std::getline(ls, tok, ',');) v.push_back(std::stod(tok));
    ASSERT_EQ(v.size(), 5u);
    const auto& t = probe.at("time");
    for (std::size_t i = 0; i < t.size(); ++i)
      if (std::abs(t[i] - v[0]) < 1e-12) {
        EXPECT_NEAR(probe.at("P.vx")[i], v[1], 1e-6);
        EXPECT_NEAR(probe.at("P.vy")[i], v[2], 1e-6);
        EXPECT_NEAR(probe.at("P.rho")[i], v[3], 1e-6 * v[3]);
        EXPECT_NEAR(probe.at("P.p")[i], v[4], 1e-6 * std::abs(v[4]) + 1e-6);
        ++matched;
        break;
      }
  }
  EXPECT_EQ(matched, 6);

  // Material probe: zero displacement at t = 0, then the foot of the column moves right.
  EXPECT_EQ(probe.at("M.R").front(), 0.0);
  EXPECT_GT(probe.at("M.ux").back(), 0.0);
  // Front probe: starts at the centre of the last column of particles.
  EXPECT_NEAR(probe.at("F").front(), 0.46, 1e-12);
  EXPECT_GT(probe.at("F").back(), 0.5);

  VtkOptions vo;
  vo.outdir = dir.str();
  EXPECT_EQ(export_vtk(vo), 6);
  EXPECT_TRUE(fs::exists(dir.path / "vtk" / "parts.pvd"));
  EXPECT_TRUE(fs::exists(dir.path / "vtk" / "part_0005.vtu"));
}

// A run whose time step falls below dtmin stops with a RunError that names the time and the
// step, and the snapshot written before stays readable.
// run.json: the run's figures as run.log has them, and a resumed run adds its segment.
TEST(Pipeline, RunJsonSummarisesTheRunAndItsResume) {
  test::ScratchDir dir;
  const RunSummary s = test::gencase_and_run(kSmallDamBreak, dir.str(), 0.06);
  const RunReport first = read_run_json(dir.str() + "/run.json");
  EXPECT_EQ(first.case_info.name, "small");
  EXPECT_EQ(first.case_info.dp, 0.04);
  ASSERT_EQ(first.segments.size(), 1u);
  EXPECT_EQ(first.segments[0].status, "finished");
  EXPECT_EQ(first.segments[0].resumed_from, "");
  EXPECT_EQ(first.segments[0].step_end, s.steps);
  EXPECT_EQ(first.segments[0].wall_s, s.wall_s);
  EXPECT_EQ(first.snapshots, 4);
  ASSERT_EQ(first.modules.size(), 1u);
  EXPECT_EQ(first.modules[0].name, "fluid/wcsph");
  EXPECT_GT(first.modules[0].config.at("B_Pa"), 0);
  EXPECT_FALSE(fs::exists(dir.path / "run.json.tmp"));

  RunOptions opt;
  opt.outdir = dir.str();
  opt.quiet = true;
  opt.resume = true;
  opt.tmax = 0.1;
  const RunSummary r = run_case(opt);
  const RunReport both = read_run_json(dir.str() + "/run.json");
  ASSERT_EQ(both.segments.size(), 2u);
  EXPECT_EQ(both.segments[0].step_end, s.steps);
  EXPECT_EQ(both.segments[1].resumed_from, "parts/part_0003.h5");
  EXPECT_EQ(both.segments[1].step_start, s.steps);
  EXPECT_EQ(both.segments[1].step_end, r.steps);
  EXPECT_NEAR(both.segments[1].t_end, 0.1, 1e-12);
  EXPECT_EQ(both.snapshots, 6);
  EXPECT_EQ(both.case_info.tmax, 0.1);
}

TEST(Pipeline, UnstableRunStopsCleanly) {
  std::string xml = kSmallDamBreak;
  xml.replace(xml.find("<execution tmax=\"0.1\" tout=\"0.02\"/>"), 35,
              "<execution tmax=\"0.1\" tout=\"0.02\" dtmin=\"0.01\"/>");
  test::ScratchDir dir;
  try {
    test::gencase_and_run(xml, dir.str());
    FAIL() << "a run with dtmin above the stable dt did not stop";
  } catch (const RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t=0 s, step 0"), std::string::npos) << m;
    EXPECT_NE(m.find("dtmin"), std::string::npos) << m;
  }
  const auto files = list_snapshots(dir.str());
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(read_snapshot(files[0]).groups.at("fluid").n, 300u);
  std::ifstream log(dir.path / "run.log");
  std::stringstream ls;
  ls << log.rdbuf();
  EXPECT_NE(ls.str().find("FAILED:"), std::string::npos);
  const RunReport rep = read_run_json(dir.str() + "/run.json");
  ASSERT_EQ(rep.segments.size(), 1u);
  EXPECT_EQ(rep.segments[0].status, "failed");
  EXPECT_NE(rep.segments[0].error.find("dtmin"), std::string::npos) << rep.segments[0].error;
}

// Determinism: the same case with the same thread count gives bitwise identical snapshots (the
// pair loop's chunks are assigned statically and thread sums are added in a fixed order).
TEST(Pipeline, SameThreadsGiveBitwiseIdenticalResults) {
  test::ScratchDir a, b;
  test::gencase_and_run(kSmallDamBreak, a.str(), 0.06, 2);
  test::gencase_and_run(kSmallDamBreak, b.str(), 0.06, 2);
  const auto fa = list_snapshots(a.str()), fb = list_snapshots(b.str());
  ASSERT_EQ(fa.size(), fb.size());
  const SnapshotData sa = read_snapshot(fa.back()), sb = read_snapshot(fb.back());
  EXPECT_EQ(sa.step, sb.step);
  for (const char* f : {"pos", "vel", "rho", "p", "id"})
    EXPECT_TRUE(sa.groups.at("fluid").fields.at(f).v == sb.groups.at("fluid").fields.at(f).v) << f;
}
