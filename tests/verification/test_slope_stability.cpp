// `talus fos` against published and independent limit-equilibrium figures, on Talus cases
// (the ground profile from the generated soil particles, as the CLI builds it):
//   - Griffiths & Lane (1999) Example 1 (tests/verification/griffiths_lane_ex1.xml): 2:1 slope,
//     H = 10 m, c = 10 kPa, phi = 20 deg, gamma = 20 kN/m^3, rigid base at toe level. FE and
//     the Bishop & Morgenstern charts give about 1.4 (1.38); an independent Bishop search 1.38.
//     Asserted: 1.38 +- 0.03.
//   - A 45 deg slope, c = 11 kPa, phi = 20 deg, rho = 2100 kg/m^3, rigid base at toe level:
//     independent Bishop searches give 0.94 (H = 10 m) and 1.31 (H = 5 m). Asserted +- 0.03.
// Then the CLI: the summary and a JSON file that parses, and one-line errors with exit code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <fstream>
#include <sstream>

#include "../unit/test_helpers.hpp"
#include "post/slope_stability.hpp"
#include "soil/soil_params.hpp"

using namespace talus;

namespace {

const std::string kGlCase = std::string(TALUS_SOURCE_DIR) + "/tests/verification/griffiths_lane_ex1.xml";

struct CaseFos {
  FosSearchResult r;
  SlopeProfile profile;
};

// What `talus fos` does with a case: its soil's strength, the ground from its soil particles.
CaseFos fos_of_case(const CaseDef& cd, const FosSearchOptions& opt = {}) {
  int soil = -1;
  for (std::size_t m = 0; m < cd.materials.size(); ++m)
    if (cd.materials[m].tag == "soil") soil = static_cast<int>(m);
  EXPECT_GE(soil, 0);
  const SoilParams sp = parse_soil(cd.materials[soil].xml(), cd.constants);
  const GeneratedParticles gp = generate_particles(cd);
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < gp.size(); ++i)
    if (gp.mat[i] == soil) pts.emplace_back(gp.pos[i].x(), gp.pos[i].y());
  CaseFos out;
  out.profile = profile_from_particles(pts, cd.constants.dp);
  out.r = search_critical_circle(out.profile, sp.c, sp.phi, sp.rho * cd.constants.gravity.norm(), opt);
  return out;
}

// A 45 deg slope of height H: crest 20 m long behind it, soil only above the base y = 0.
std::string slope45(double H) {
  char xml[1024];
  std::snprintf(xml, sizeof xml, R"(<?xml version="1.0"?>
<talus version="1" name="slope45" dim="2">
  <constants dp="0.1" gravity="0 -9.81"/>
  <materials>
    <soil name="soil" rho="2100" E="1e8" nu="0.3" c="11000" phi="20"/>
    <wall name="base"/>
  </materials>
  <geometry>
    <box material="base" min="0 -0.3" max="%g 0"/>
    <polygon material="soil" points="0 0  %g 0  20 %g  0 %g"/>
  </geometry>
  <execution tmax="1" tout="0.1"/>
</talus>
)", 20 + H + 20, 20 + H, H, H);
  return xml;
}

void report(const char* what, const FosSearchResult& r) {
  std::printf("[ fos      ] %s: FoS %.4f, centre (%.3f, %.3f), r %.3f, entry x %.3f, exit x %.3f, "
              "%ld circles\n", what, r.best.fos, r.circle.xc, r.circle.yc, r.circle.r,
              r.best.entry().x(), r.best.exit().x(), r.tried);
}

// A strict JSON reader (RFC 8259 values), enough to say that a file parses and to pick the
// top-level numbers out of it.
struct Json {
  explicit Json(const std::string& text) : s(text) {}
  const std::string& s;
  std::size_t i = 0;
  std::map<std::string, double> top_numbers;
  int depth = 0;
  void ws() { while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i; }
  bool lit(const char* w) {
    const std::size_t n = std::strlen(w);
    if (s.compare(i, n, w) != 0) return false;
    i += n;
    return true;
  }
  bool str(std::string* out) {
    if (i >= s.size() || s[i] != '"') return false;
    for (++i; i < s.size(); ++i) {
      if (s[i] == '"') { ++i; return true; }
      if (static_cast<unsigned char>(s[i]) < 0x20) return false;
      if (s[i] == '\\') ++i;
      if (out) *out += s[i];
    }
    return false;
  }
  bool num(double* out) {
    const std::size_t b = i;
    if (i < s.size() && s[i] == '-') ++i;
    if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' ||
                            s[i] == 'e' || s[i] == 'E' || s[i] == '+' || s[i] == '-'))
      ++i;
    char* end = nullptr;
    const std::string t = s.substr(b, i - b);
    const double v = std::strtod(t.c_str(), &end);
    if (*end) return false;
    if (out) *out = v;
    return true;
  }
  bool value(const std::string& key) {
    ws();
    if (i >= s.size()) return false;
    if (s[i] == '{' || s[i] == '[') {
      const char close = s[i] == '{' ? '}' : ']';
      const bool obj = s[i] == '{';
      ++i;
      ++depth;
      ws();
      if (i < s.size() && s[i] == close) { ++i; --depth; return true; }
      for (;;) {
        std::string k;
        if (obj) {
          ws();
          if (!str(&k)) return false;
          ws();
          if (i >= s.size() || s[i++] != ':') return false;
        }
        if (!value(k)) return false;
        ws();
        if (i < s.size() && s[i] == ',') { ++i; continue; }
        if (i < s.size() && s[i] == close) { ++i; --depth; return true; }
        return false;
      }
    }
    if (s[i] == '"') return str(nullptr);
    if (lit("true") || lit("false") || lit("null")) return true;
    double v;
    if (!num(&v)) return false;
    if (depth == 1) top_numbers[key] = v;
    return true;
  }
  bool parse() {
    if (!value("")) return false;
    ws();
    return i == s.size();
  }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the talus executable with `args`; returns its exit code, stdout and stderr.
int run_talus(const std::string& args, const test::ScratchDir& dir, std::string& out,
              std::string& err) {
  const std::string o = dir.str() + "/stdout", e = dir.str() + "/stderr";
  const int st = std::system((std::string(TALUS_EXE) + " " + args + " >" + o + " 2>" + e).c_str());
  out = slurp(o);
  err = slurp(e);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char ch : s) n += ch == '\n';
  return n;
}

}  // namespace

TEST(SlopeStabilityVerification, GriffithsLaneExample1) {
  const CaseFos f = fos_of_case(read_case_file(kGlCase));
  ASSERT_TRUE(f.r.found);
  report("Griffiths & Lane Ex. 1", f.r);
  EXPECT_NEAR(f.r.best.fos, 1.38, 0.03);
  // The critical circle is a toe circle on the rigid base: it touches the base and leaves the
  // face near the toe (40, 0); its head scarp is on the crest, behind the top of the face.
  EXPECT_NEAR(f.r.circle.yc - f.r.circle.r, 0.0, 0.01);
  EXPECT_NEAR(f.r.best.exit().x(), 40, 1.0);
  EXPECT_LT(f.r.best.entry().x(), 20);
  EXPECT_NEAR(f.r.best.entry().y(), 10, 0.05);

  // The profile from the particles (dp = 0.1 m) against the geometry drawn exactly, and the
  // default search against a finer one from more starts: within 0.005 and 0.002.
  SlopeProfile exact;
  exact.x = {0, 20, 40};
  exact.y = {10, 10, 0};
  const FosSearchResult e = search_critical_circle(exact, 10e3, 20 * M_PI / 180, 20e3);
  ASSERT_TRUE(e.found);
  report("Griffiths & Lane Ex. 1, exact profile", e);
  EXPECT_NEAR(f.r.best.fos, e.best.fos, 0.005);
  FosSearchOptions fine;
  fine.grid_x = fine.grid_y = 48;
  fine.grid_r = 32;
  fine.starts = 10;
  fine.tol = 1e-5;
  const FosSearchResult ef = search_critical_circle(exact, 10e3, 20 * M_PI / 180, 20e3, fine);
  report("Griffiths & Lane Ex. 1, exact profile, finer search", ef);
  EXPECT_NEAR(e.best.fos, ef.best.fos, 0.002);
}

TEST(SlopeStabilityVerification, Slope45H10) {
  const CaseFos f = fos_of_case(read_case_text(slope45(10), "slope45_h10.xml"));
  ASSERT_TRUE(f.r.found);
  report("45 deg, H = 10 m", f.r);
  EXPECT_NEAR(f.r.best.fos, 0.94, 0.03);
  EXPECT_NEAR(f.r.best.exit().x(), 30, 0.5);  // a toe circle
}

TEST(SlopeStabilityVerification, Slope45H5) {
  const CaseFos f = fos_of_case(read_case_text(slope45(5), "slope45_h5.xml"));
  ASSERT_TRUE(f.r.found);
  report("45 deg, H = 5 m", f.r);
  EXPECT_NEAR(f.r.best.fos, 1.31, 0.03);
  EXPECT_NEAR(f.r.best.exit().x(), 25, 0.5);
}

TEST(FosCli, GriffithsLanePrintsFosAndWritesJson) {
  test::ScratchDir dir;
  const std::string json = dir.str() + "/gl.json";
  std::string out, err;
  ASSERT_EQ(run_talus("fos " + kGlCase + " --json " + json, dir, out, err), 0) << err;
  EXPECT_NE(out.find("FoS = 1.3"), std::string::npos) << out;
  EXPECT_NE(out.find("critical circle: centre ("), std::string::npos) << out;
  EXPECT_NE(out.find("circles tried: "), std::string::npos) << out;
  const std::string text = slurp(json);
  Json j(text);
  ASSERT_TRUE(j.parse()) << "not valid JSON at character " << j.i;
  ASSERT_TRUE(j.top_numbers.count("fos"));
  EXPECT_NEAR(j.top_numbers["fos"], 1.38, 0.03);
  EXPECT_GT(j.top_numbers["circles_tried"], 1000);
  for (const char* key : {"\"circle\"", "\"entry\"", "\"exit\"", "\"profile\"", "\"arc\"",
                          "\"slide_mass\"", "\"inputs\"", "\"gamma\": 20000"})
    EXPECT_NE(text.find(key), std::string::npos) << key;

  // --srf divides the factor of safety by F.
  ASSERT_EQ(run_talus("fos " + kGlCase + " --srf 1.3775 --json " + json, dir, out, err), 0) << err;
  const std::string text2 = slurp(json);
  Json j2(text2);
  ASSERT_TRUE(j2.parse());
  EXPECT_NEAR(j2.top_numbers["fos"], j.top_numbers["fos"] / 1.3775, 1e-4);

  ASSERT_EQ(run_talus("fos --help", dir, out, err), 0);
  EXPECT_NE(out.find("usage: talus fos CASE.xml"), std::string::npos);
  ASSERT_EQ(run_talus("--help", dir, out, err), 0);
  EXPECT_NE(out.find("  fos CASE.xml "), std::string::npos) << out;
}

TEST(FosCli, BadInputExitsTwoWithOneLine) {
  test::ScratchDir dir;
  const std::string fluid = dir.str() + "/fluid.xml";
  std::ofstream(fluid) << test::minimal_case();
  struct Bad {
    std::string args, expect;
  };
  const std::vector<Bad> bad = {
      {"fos " + fluid, "has no soil material"},
      {"fos " + kGlCase + " --srf 0", "option --srf: must be positive"},
      {"fos " + kGlCase + " --nslices many", "option --nslices: expected an integer"},
      {"fos " + kGlCase + " --sfr 2", "unknown option --sfr"},
      {"fos " + dir.str() + "/missing.xml", "missing.xml"},
      {"fos", "expected 1 argument"},
  };
  for (const Bad& b : bad) {
    std::string out, err;
    EXPECT_EQ(run_talus(b.args, dir, out, err), 2) << b.args;
    EXPECT_EQ(count_lines(err), 1) << b.args << ": " << err;
    EXPECT_NE(err.find("talus fos: error: "), std::string::npos) << err;
    EXPECT_NE(err.find(b.expect), std::string::npos) << b.args << ": " << err;
    EXPECT_TRUE(out.empty()) << out;
  }
}
