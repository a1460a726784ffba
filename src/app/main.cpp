// talus: the command-line front end. Each subcommand is a thin layer over the library:
// parse arguments, call, map errors to exit codes (0 success, 2 bad input, 1 run failure).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "app/args.hpp"
#include "app/wait_policy.hpp"
#include "case/case_def.hpp"
#include "case/particle_generator.hpp"
#include "core/errors.hpp"
#include "core/registry.hpp"
#include "io/case_file.hpp"
#include "io/snapshot.hpp"
#include "post/measure.hpp"
#include "post/slope_stability.hpp"
#include "post/vtk_export.hpp"
#include "run/run_driver.hpp"
#include "run/sweep.hpp"

#ifndef TALUS_VERSION
#define TALUS_VERSION "dev"
#endif

namespace fs = std::filesystem;
using namespace talus;

namespace {

const char* kMainHelp =
    "talus " TALUS_VERSION " - SPH for landslides in earth-rock aggregate\n"
    "\n"
    "usage: talus <command> [options]\n"
    "\n"
    "commands:\n"
    "  gencase CASE.xml OUTDIR   generate the particles of a case (case.h5, case.xmf)\n"
    "  run OUTDIR                run a generated case (parts/, parts.xmf, probes.csv, run.log,\n"
    "                            run.json)\n"
    "  measure OUTDIR            probe time series from the snapshots (CSV)\n"
    "  vtk OUTDIR                one VTU file per snapshot, and a .pvd time series\n"
    "  fos CASE.xml              factor of safety of a 2D soil slope (Bishop, circular slips)\n"
    "  sweep CASES... --out DIR  run a set of cases: local workers, resume, or a Slurm job array\n"
    "  modules                   list the physics modules and material types of this build\n"
    "\n"
    "`talus <command> --help` describes each command. Exit codes: 0 success, 2 bad input\n"
    "(case file, options), 1 run failure (NaN, unstable dt, I/O error).\n"
    "The case format is documented in docs/case-format.md.\n";

const char* kGencaseHelp =
    "usage: talus gencase CASE.xml OUTDIR [--force]\n"
    "\n"
    "Reads and validates the case file, fills its geometry with particles on a lattice of\n"
    "spacing dp, and writes OUTDIR/case.h5 (particles, domain, and a copy of the case file)\n"
    "and OUTDIR/case.xmf (open it in ParaView to see the initial particles). Prints the\n"
    "particle counts per material and the domain. Nothing is written if the case is invalid.\n"
    "\n"
    "  --force   replace a case whose OUTDIR already holds snapshots of a run\n";

const char* kRunHelp =
    "usage: talus run OUTDIR [--threads N] [--tmax T] [--resume] [--quiet]\n"
    "\n"
    "Runs the case generated in OUTDIR to its tmax. Writes a snapshot every tout into\n"
    "OUTDIR/parts/part_NNNN.h5 (written atomically) and the time series OUTDIR/parts.xmf for\n"
    "ParaView, samples the case's probes into OUTDIR/probes.csv, and logs the configuration,\n"
    "the snapshots and the final figures to OUTDIR/run.log, and as JSON to OUTDIR/run.json\n"
    "(after each snapshot, and at the end). Progress goes to stderr. Earlier snapshots in\n"
    "OUTDIR are replaced.\n"
    "\n"
    "  --threads N   OpenMP threads (default: OMP_NUM_THREADS or all cores)\n"
    "  --tmax T      stop at T seconds instead of the case's tmax\n"
    "  --resume      continue from the last snapshot in OUTDIR (after a crash, a kill, or to\n"
    "                run further with a larger --tmax); probes.csv and run.log are continued,\n"
    "                and run.json gets the resumed run as a segment.\n"
    "                With the same thread count the result is bitwise the uninterrupted run's\n"
    "  --quiet       no progress lines\n";

const char* kMeasureHelp =
    "usage: talus measure OUTDIR (--points \"x y; x y\" | --points-file FILE)\n"
    "                    [--vars vel,rho,p] [--group NAME] [--kclimit K] [--out FILE.csv]\n"
    "\n"
    "Interpolates vel, rho and p at fixed points from every snapshot with the SPH kernel and\n"
    "Shepard correction, and writes one CSV row per snapshot: time, then P0.vx, P0.vy, P0.rho,\n"
    "P0.p, P1.vx, ... (SI units). A point whose kernel sum is below --kclimit (default 0.5)\n"
    "has no particles around it and gets NaN. Points files hold one point per line (x y, or\n"
    "x y z in 3D; # starts a comment). The CSV goes to stdout unless --out is given.\n";

const char* kVtkHelp =
    "usage: talus vtk OUTDIR [--dir VTKDIR] [--no-solids]\n"
    "\n"
    "Writes one VTK unstructured grid per snapshot, VTKDIR/part_NNNN.vtu (default VTKDIR is\n"
    "OUTDIR/vtk), with the snapshot's fields (vel, rho, p, mass, id, mat, ...) and group (0 a\n"
    "wall particle, 1 the fluid or soil, 2 a rock particle), and VTKDIR/parts.pvd, which\n"
    "ParaView opens as a time series.\n";

const char* kFosHelp =
    "usage: talus fos CASE.xml [--srf F] [--nslices N] [--json FILE.json]\n"
    "\n"
    "Limit-equilibrium factor of safety of the soil slope of a 2D case: Bishop's simplified\n"
    "method of slices on circular slip surfaces, plane strain, dry soil (no pore pressure).\n"
    "The ground surface is taken from the soil's particles (what gencase would generate: the\n"
    "top of each lattice column), the rigid base is the lowest level of the soil, c and phi\n"
    "come from each <soil> and the unit weight is rho |g|. With several soil materials each\n"
    "slice weighs the layers above its base, which has the strength of the material there.\n"
    "Circles must cut the ground surface at\n"
    "both ends and stay above the base; a grid of centres and radii, then a pattern search,\n"
    "finds the critical one. Prints the FoS, the critical circle (centre, radius, entry and\n"
    "exit points) and the number of circles tried. See docs/slope-stability.md.\n"
    "\n"
    "  --srf F          strength reduction: divide c and tan(phi) by F (default 1)\n"
    "  --nslices N      slices per circle (default 100)\n"
    "  --json FILE      write the result, the inputs, the ground profile, the slip arc and the\n"
    "                   slide mass as JSON (tools/plot_fos.py draws it)\n";

bool wants_help(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return false;
}

void need_positional(const Args& a, std::size_t n, const char* usage) {
  if (a.positional().size() != n)
    throw InputError(std::string("expected ") + std::to_string(n) + " argument" +
                     (n > 1 ? "s" : "") + "; usage: " + usage);
}

int cmd_gencase(int argc, char** argv) {
  const Args a(argc, argv, 2, {"force"}, {});
  need_positional(a, 2, "talus gencase CASE.xml OUTDIR");
  const std::string xml = a.positional()[0], out = a.positional()[1];
  const CaseDef cd = read_case_file(xml);
  const GeneratedParticles gp = generate_particles(cd);
  if (!list_snapshots(out).empty() && !a.flag("force"))
    throw InputError(out + ": holds snapshots of an earlier run; use --force to replace the case");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw RunError(out + ": cannot create the output directory (" + ec.message() + ")");
  write_case(out, cd, gp);
  for (const auto& w : gp.warnings) std::printf("warning: %s\n", w.c_str());

  std::map<int, std::size_t> count;
  for (auto m : gp.mat) ++count[m];
  const int D = cd.constants.dim;
  std::printf("case '%s' (%dD), dp = %g m: %zu particles\n", cd.name.c_str(), D,
              cd.constants.dp, gp.size());
  std::size_t ncont = 0, nsolid = 0;
  for (const auto& [m, c] : count) {
    const MaterialDef& md = cd.materials[m];
    const bool solid = md.kind == MaterialKind::Solid;
    (solid ? nsolid : ncont) += c;
    std::printf("  %-16s %-8s %-10s %zu\n", md.name.c_str(), md.tag.c_str(),
                solid ? "solid" : "continuum", c);
  }
  for (std::size_t m = 0; m < cd.materials.size(); ++m)
    if (!count.count(static_cast<int>(m)))
      std::printf("  %-16s %-8s (no particles: unused)\n", cd.materials[m].name.c_str(),
                  cd.materials[m].tag.c_str());
  std::printf("  continuum %zu, solid %zu\n", ncont, nsolid);
  std::printf("domain: [%g, %g%s%s] to [%g, %g%s%s] m%s\n", gp.domain_lo[0], gp.domain_lo[1],
              D == 3 ? ", " : "", D == 3 ? std::to_string(gp.domain_lo[2]).c_str() : "",
              gp.domain_hi[0], gp.domain_hi[1], D == 3 ? ", " : "",
              D == 3 ? std::to_string(gp.domain_hi[2]).c_str() : "",
              cd.domain_given ? "" : " (particles' bounding box + 2h)");
  if (!gp.bodies.empty()) {
    // As DualSPHysics' GenCase reports its floatings: mass, centre and inertia of each body,
    // from the shape (used by the run) and from the particles (for comparison).
    std::printf("rigid bodies: %zu (mass%s, centre, inertia%s: shape exact | particle sums)\n",
                gp.bodies.size(), D == 2 ? " per m" : "", D == 2 ? " about z" : " trace");
    for (const auto& b : gp.bodies) {
      const double I = D == 2 ? b.inertia(2, 2) : b.inertia.trace();
      const double Ip = D == 2 ? b.particle_inertia(2, 2) : b.particle_inertia.trace();
      auto point = [D](const Eigen::Vector3d& c) {
        char buf[96];
        if (D == 2)
          std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", c[0], c[1]);
        else
          std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", c[0], c[1], c[2]);
        return std::string(buf);
      };
      std::printf("  %-16s %-12s %5zu particles  M %.6g kg  c %s | %s  I %.6g | %.6g\n", b.name.c_str(),
                  cd.materials[b.material].name.c_str(), b.particles, b.mass, point(b.com).c_str(),
                  point(b.particle_com).c_str(), I, Ip);
    }
  }
  std::printf("wrote %s/case.h5 and %s/case.xmf\n", out.c_str(), out.c_str());
  return 0;
}

int cmd_run(int argc, char** argv) {
  const Args a(argc, argv, 2, {"quiet", "resume"}, {"threads", "tmax"});
  need_positional(a, 1, "talus run OUTDIR");
  RunOptions opt;
  opt.outdir = a.positional()[0];
  opt.threads = static_cast<int>(a.integer("threads", 0, 1, 4096));
  opt.tmax = a.num("tmax", 0);
  if (a.has("tmax") && !(opt.tmax > 0)) throw InputError("option --tmax: must be positive");
  opt.quiet = a.flag("quiet");
  opt.resume = a.flag("resume");
  // A fresh run replaces the snapshots of an earlier one: stale files would mix two runs.
  if (!opt.resume)
    for (const auto& f : list_snapshots(opt.outdir)) fs::remove(f);
  const RunSummary s = run_case(opt);
  std::fprintf(stderr,
               "done: %ld steps, %.6g s simulated in %.3g s wall, %.3g M particle-steps/s, "
               "%zu particles (%ld removed)\n",
               s.steps, s.sim_time, s.wall_s, s.particle_steps_per_s * 1e-6, s.particles, s.removed);
  return 0;
}

int cmd_measure(int argc, char** argv) {
  const Args a(argc, argv, 2, {}, {"points", "points-file", "vars", "group", "kclimit", "out"});
  need_positional(a, 1, "talus measure OUTDIR --points \"x y; ...\"");
  MeasureOptions opt;
  opt.outdir = a.positional()[0];
  const LoadedCase lc = read_case(opt.outdir);
  const int D = lc.def.constants.dim;
  if (a.has("points") == a.has("points-file"))
    throw InputError("give either --points \"x y; x y\" or --points-file FILE");
  opt.points = a.has("points") ? parse_points(a.str("points"), D)
                               : read_points_file(a.str("points-file"), D);
  if (a.has("vars")) {
    opt.vars.clear();
    std::string s = a.str("vars"), tok;
    for (char& ch : s)
      if (ch == ',') ch = ' ';
    std::istringstream in(s);
    while (in >> tok) opt.vars.push_back(tok);
    if (opt.vars.empty()) throw InputError("option --vars: no variables given");
  }
  opt.group = a.str("group");
  opt.kclimit = a.num("kclimit", 0.5);
  if (a.has("out")) {
    const std::string path = a.str("out");
    std::ofstream out(path + ".tmp");
    if (!out) throw RunError(path + ": cannot write");
    const int n = measure(opt, out);
    out.close();
    if (!out) throw RunError(path + ": write failed");
    fs::rename(path + ".tmp", path);
    std::fprintf(stderr, "measured %zu points in %d snapshots -> %s\n", opt.points.size(), n,
                 path.c_str());
  } else {
    measure(opt, std::cout);
  }
  return 0;
}

int cmd_vtk(int argc, char** argv) {
  const Args a(argc, argv, 2, {"no-solids"}, {"dir"});
  need_positional(a, 1, "talus vtk OUTDIR");
  VtkOptions opt;
  opt.outdir = a.positional()[0];
  opt.vtkdir = a.str("dir");
  opt.solids = !a.flag("no-solids");
  const int n = export_vtk(opt);
  std::fprintf(stderr, "wrote %d VTU files and parts.pvd to %s\n", n,
               (opt.vtkdir.empty() ? opt.outdir + "/vtk" : opt.vtkdir).c_str());
  return 0;
}

// Numbers for the JSON output: finite, round-trip precision.
std::string jnum(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string jstr(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", ch);
      o += b;
      continue;
    }
    o += ch;
  }
  return o + "\"";
}

std::string jpoints(const std::vector<Eigen::Vector2d>& pts) {
  std::string o = "[";
  for (std::size_t i = 0; i < pts.size(); ++i)
    o += (i ? ", [" : "[") + jnum(pts[i].x()) + ", " + jnum(pts[i].y()) + "]";
  return o + "]";
}

std::string jarray(const std::vector<double>& v) {
  std::string o = "[";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + jnum(v[i]);
  return o + "]";
}

int cmd_fos(int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  const Args a(argc, argv, 2, {}, {"srf", "nslices", "json"});
  need_positional(a, 1, "talus fos CASE.xml");
  const std::string xml = a.positional()[0];
  const double srf = a.num("srf", 1.0);
  if (!(srf > 0)) throw InputError("option --srf: must be positive");
  FosSearchOptions opt;
  opt.nslices = static_cast<int>(a.integer("nslices", 100, 4, 100000));
  const std::string json = a.str("json");
  if (a.has("json") && json.empty()) throw InputError("option --json: needs a file name");

  const CaseDef cd = read_case_file(xml);
  if (cd.constants.dim != 2)
    throw InputError(xml + ": talus fos analyses 2D (plane-strain) cases, this case has dim=3");
  // The soil materials and their strength, through the registry (the soil module's query).
  const Registry& reg = Registry::instance();
  std::vector<int> soils;  // case material index of each soil material
  std::vector<MaterialStrength> strength;
  for (std::size_t m = 0; m < cd.materials.size(); ++m) {
    const MaterialType* type = reg.material(cd.materials[m].tag);
    if (!type || !type->strength) continue;
    soils.push_back(static_cast<int>(m));
    strength.push_back(type->strength(cd.materials[m].xml(), cd.constants));
  }
  if (soils.empty())
    throw InputError(xml + ": the case has no soil material (talus fos needs its c, phi and rho)" +
                     (reg.material("soil") ? "" : "; this build has no soil module (TALUS_MODULES)"));
  const MaterialDef& md = cd.materials[soils[0]];
  // The case's own strength reduction belongs to the SPH run (from srf_from on); talus fos
  // takes the full strength and reduces it only by --srf.
  const double case_srf = strength[0].srf;
  const double c = strength[0].c, phi = strength[0].phi, rho = strength[0].rho;
  const Eigen::Vector3d g = cd.constants.gravity;
  if (!(g.x() == 0 && g.y() < 0))
    throw InputError(xml + ": talus fos needs gravity along -y, the case has gravity (" +
                     jnum(g.x()) + ", " + jnum(g.y()) + ")");
  const double gamma = rho * g.norm();

  const GeneratedParticles gp = generate_particles(cd);
  std::vector<Eigen::Vector2d> pts;
  std::vector<int> pmat;  // index into soils
  for (std::size_t i = 0; i < gp.size(); ++i) {
    const auto it = std::find(soils.begin(), soils.end(), static_cast<int>(gp.mat[i]));
    if (it == soils.end()) continue;
    pts.emplace_back(gp.pos[i].x(), gp.pos[i].y());
    pmat.push_back(static_cast<int>(it - soils.begin()));
  }
  const double dp = cd.constants.dp;
  double spread = 0;
  SlopeProfile prof;
  try {
    prof = profile_from_particles(pts, dp, &spread);
  } catch (const InputError& e) {
    throw InputError(md.xml().where() + ": " + e.what());
  }
  auto reduced = [&](const MaterialStrength& m) {
    return SoilStrength{m.c / srf, std::atan(std::tan(m.phi) / srf), m.rho * g.norm()};
  };
  const double c_used = c / srf, phi_used = std::atan(std::tan(phi) / srf);
  // One material: the homogeneous method; several: each slice's weight and base strength from
  // the layers (SoilColumns).
  FosSearchResult r;
  if (soils.size() == 1) {
    r = search_critical_circle(prof, c_used, phi_used, gamma, opt);
  } else {
    std::vector<SoilStrength> mats;
    for (const auto& m : strength) mats.push_back(reduced(m));
    r = search_critical_circle(prof, columns_from_particles(pts, pmat, mats, dp), opt);
  }
  if (!r.found)
    throw InputError(xml + ": no slip circle cuts the ground surface twice and stays above the "
                     "base with a driving moment (is the ground flat?)");
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rad2deg = 180.0 / M_PI;
  const Eigen::Vector2d en = r.best.entry(), ex = r.best.exit();

  for (std::size_t k = 0; k < soils.size(); ++k)
    std::printf("case '%s', soil '%s': c = %g Pa, phi = %g deg, gamma = %g N/m^3 (rho %g kg/m^3, |g| %g m/s^2)\n",
                cd.name.c_str(), cd.materials[soils[k]].name.c_str(), strength[k].c, strength[k].phi * rad2deg,
                strength[k].rho * g.norm(), strength[k].rho, g.norm());
  if (soils.size() > 1)
    std::printf("layers: each slice weighs the soil above its base, which has the strength of the "
                "material there\n");
  if (case_srf != 1)
    std::printf("note: the case's <soil srf=\"%g\"> (for the SPH run) is not applied; --srf sets "
                "the reduction here\n", case_srf);
  if (srf != 1)
    for (std::size_t k = 0; k < soils.size(); ++k)
      std::printf("strength reduction srf = %g: soil '%s' c = %g Pa, phi = %g deg\n", srf,
                  cd.materials[soils[k]].name.c_str(), reduced(strength[k]).c, reduced(strength[k]).phi * rad2deg);
  std::printf("ground: soil from x = %g to %g m, slope height %g m, rigid base at y = %g m\n",
              prof.x0(), prof.x1(), prof.height(), prof.y_base);
  if (spread > 0.5 * dp)
    std::printf("warning: the soil's base is not flat (column bases over %g m): circles are only "
                "kept above its lowest level y = %g m\n", spread, prof.y_base);
  std::printf("FoS = %.4f (Bishop simplified, %d slices)\n", r.best.fos, opt.nslices);
  std::printf("critical circle: centre (%.3f, %.3f) m, radius %.3f m\n", r.circle.xc, r.circle.yc,
              r.circle.r);
  std::printf("entry x = %.3f m (y = %.3f), exit x = %.3f m (y = %.3f)\n", en.x(), en.y(), ex.x(),
              ex.y());
  std::printf("circles tried: %ld (%ld admissible), %.2f s\n", r.tried, r.admissible, secs);

  if (!json.empty()) {
    const auto arc = slip_arc_points(r.circle, r.best, 180);
    const auto mass = slide_mass_polygon(prof, r.circle, r.best, 180);
    std::string o = "{\n";
    o += "  \"format\": \"talus-fos\",\n  \"format_version\": 1,\n";
    o += "  \"case\": " + jstr(xml) + ",\n  \"name\": " + jstr(cd.name) + ",\n";
    o += "  \"method\": \"bishop-simplified\",\n";
    o += "  \"base\": \"rigid, circles below it rejected\",\n";
    o += "  \"inputs\": {\"soil\": " + jstr(md.name) + ", \"c\": " + jnum(c) +
         ", \"phi_deg\": " + jnum(phi * rad2deg) + ", \"rho\": " + jnum(rho) +
         ", \"g\": " + jnum(g.norm()) + ", \"gamma\": " + jnum(gamma) +
         ", \"srf\": " + jnum(srf) + ", \"case_srf\": " + jnum(case_srf) +
         ", \"c_used\": " + jnum(c_used) +
         ", \"phi_used_deg\": " + jnum(phi_used * rad2deg) +
         ", \"nslices\": " + std::to_string(opt.nslices) + ", \"dp\": " + jnum(dp) + ",\n";
    // Every soil material (the fields above are the first one's).
    o += "    \"materials\": [";
    for (std::size_t k = 0; k < soils.size(); ++k)
      o += std::string(k ? ", " : "") + "{\"name\": " + jstr(cd.materials[soils[k]].name) +
           ", \"c\": " + jnum(strength[k].c) + ", \"phi_deg\": " + jnum(strength[k].phi * rad2deg) +
           ", \"rho\": " + jnum(strength[k].rho) + ", \"gamma\": " + jnum(strength[k].rho * g.norm()) + "}";
    o += "]},\n";
    o += "  \"fos\": " + jnum(r.best.fos) + ",\n";
    o += "  \"circle\": {\"xc\": " + jnum(r.circle.xc) + ", \"yc\": " + jnum(r.circle.yc) +
         ", \"r\": " + jnum(r.circle.r) + "},\n";
    o += "  \"entry\": [" + jnum(en.x()) + ", " + jnum(en.y()) + "],\n";
    o += "  \"exit\": [" + jnum(ex.x()) + ", " + jnum(ex.y()) + "],\n";
    o += "  \"direction\": " + std::to_string(r.best.dir) + ",\n";
    o += "  \"weight\": " + jnum(r.best.weight) + ",\n";
    o += "  \"min_m_alpha\": " + jnum(r.best.min_malpha) + ",\n";
    o += "  \"iterations\": " + std::to_string(r.best.iterations) + ",\n";
    o += "  \"circles_tried\": " + std::to_string(r.tried) + ",\n";
    o += "  \"circles_admissible\": " + std::to_string(r.admissible) + ",\n";
    o += "  \"grid\": {\"x\": [" + jnum(r.grid_x0) + ", " + jnum(r.grid_x1) + "], \"y\": [" +
         jnum(r.grid_y0) + ", " + jnum(r.grid_y1) + "], \"nx\": " + std::to_string(opt.grid_x) +
         ", \"ny\": " + std::to_string(opt.grid_y) + ", \"nr\": " + std::to_string(opt.grid_r) +
         "},\n";
    o += "  \"runtime_s\": " + jnum(secs) + ",\n";
    o += "  \"profile\": {\"y_base\": " + jnum(prof.y_base) + ", \"base_spread\": " + jnum(spread) +
         ",\n    \"x\": " + jarray(prof.x) + ",\n    \"y\": " + jarray(prof.y) + "},\n";
    o += "  \"arc\": " + jpoints(arc) + ",\n";
    o += "  \"slide_mass\": " + jpoints(mass) + "\n}\n";
    {
      std::ofstream out(json + ".tmp");
      if (!out) throw RunError(json + ": cannot write");
      out << o;
      out.close();
      if (!out) throw RunError(json + ": write failed");
    }
    std::error_code ec;
    fs::rename(json + ".tmp", json, ec);
    if (ec) throw RunError(json + ": cannot write (" + ec.message() + ")");
    std::printf("wrote %s\n", json.c_str());
  }
  return 0;
}

const char* kSweepHelp =
    "usage: talus sweep CASES... --out DIR [--workers N] [--threads T] [--tmax T]\n"
    "                   [--list FILE] [--only K] [--slurm [--submit] [--sbatch-options OPTS]]\n"
    "\n"
    "Runs a set of cases, a parametric study: CASES are case files or directories (their *.xml,\n"
    "sorted); --list FILE adds the case files listed in FILE, one per line. Case NAME.xml runs in\n"
    "DIR/NAME/ (talus gencase, then talus run), its commands' output in DIR/NAME/sweep.log.\n"
    "DIR/sweep.csv lists every case with its status, exit code and wall time.\n"
    "\n"
    "Started again, the sweep skips the cases that finished (DIR/NAME/sweep.done) and resumes\n"
    "the ones that stopped part way from their last snapshot (talus run --resume).\n"
    "\n"
    "options:\n"
    "  --workers N         cases run at the same time (default 1)\n"
    "  --threads T         OpenMP threads per case (default: the cores / N)\n"
    "  --tmax T            end time for every case (talus run --tmax)\n"
    "  --only K            run case K alone (0-based, in the sweep's order): a job-array task\n"
    "  --slurm             write DIR/sweep.sbatch, a Slurm job array of one task per case (each\n"
    "                      runs this sweep with --only), and DIR/sweep_cases.txt; do not run\n"
    "  --submit            with --slurm: submit it with sbatch; the job id goes to\n"
    "                      DIR/slurm_job_id\n"
    "  --sbatch-options S  with --slurm: one more #SBATCH line, e.g. \"--partition=long\"\n"
    "  --quiet             no progress lines\n"
    "\n"
    "Exit status: 0 when every case finished, 1 when one failed (see its sweep.log), 2 for bad\n"
    "options or case files.\n";

int cmd_sweep(int argc, char** argv) {
  const Args a(argc, argv, 2, {"slurm", "submit", "quiet"},
               {"out", "workers", "threads", "tmax", "list", "only", "sbatch-options"});
  SweepOptions o;
  if (!a.has("out")) throw InputError("option --out DIR is required (talus sweep CASES... --out DIR)");
  o.outdir = a.str("out");
  std::vector<std::string> lists;
  if (a.has("list")) lists.push_back(a.str("list"));
  o.cases = collect_sweep_cases(a.positional(), lists);
  o.workers = static_cast<int>(a.integer("workers", 1, 1, 1024));
  o.threads = static_cast<int>(a.integer("threads", 0, 1, 4096));
  o.tmax = a.num("tmax", 0);
  if (a.has("tmax") && !(o.tmax > 0)) throw InputError("option --tmax: must be positive");
  o.only = a.integer("only", -1, 0, 1L << 30);
  o.slurm = a.flag("slurm");
  o.submit = a.flag("submit");
  if (o.submit && !o.slurm) throw InputError("option --submit needs --slurm");
  o.sbatch_options = a.str("sbatch-options");
  o.quiet = a.flag("quiet");
  o.exe = fs::read_symlink("/proc/self/exe").string();
  return run_sweep(o) == 0 ? 0 : 1;
}

int cmd_modules() {
  const Registry& r = Registry::instance();
  std::printf("modules:");
  for (const auto& m : r.module_names()) std::printf(" %s", m.c_str());
  std::printf("\nmaterial types:");
  for (const auto& t : r.material_tags()) {
    const MaterialType* mt = r.material(t);
    std::printf(" <%s>%s", t.c_str(), mt->module.empty() ? " (core)" : (" (" + mt->module + ")").c_str());
  }
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  talus::passive_wait_by_default(argv);
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    std::fputs(kMainHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  if (cmd == "--version") {
    std::printf("talus %s\n", TALUS_VERSION);
    return 0;
  }
  try {
    if (cmd == "gencase") {
      if (wants_help(argc, argv)) return std::fputs(kGencaseHelp, stdout), 0;
      return cmd_gencase(argc, argv);
    }
    if (cmd == "run") {
      if (wants_help(argc, argv)) return std::fputs(kRunHelp, stdout), 0;
      return cmd_run(argc, argv);
    }
    if (cmd == "measure") {
      if (wants_help(argc, argv)) return std::fputs(kMeasureHelp, stdout), 0;
      return cmd_measure(argc, argv);
    }
    if (cmd == "vtk") {
      if (wants_help(argc, argv)) return std::fputs(kVtkHelp, stdout), 0;
      return cmd_vtk(argc, argv);
    }
    if (cmd == "fos") {
      if (wants_help(argc, argv)) return std::fputs(kFosHelp, stdout), 0;
      return cmd_fos(argc, argv);
    }
    if (cmd == "sweep") {
      if (wants_help(argc, argv)) return std::fputs(kSweepHelp, stdout), 0;
      return cmd_sweep(argc, argv);
    }
    if (cmd == "modules") return cmd_modules();
    std::fprintf(stderr, "talus: unknown command '%s' (try talus --help)\n", cmd.c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "talus %s: error: %s\n", cmd.c_str(), e.what());
    return 2;
  } catch (const RunError& e) {
    std::fprintf(stderr, "talus %s: run failed: %s\n", cmd.c_str(), e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "talus %s: run failed: out of memory\n", cmd.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "talus %s: run failed: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}
