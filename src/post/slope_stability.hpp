// Limit-equilibrium slope stability for `talus fos`: Bishop's simplified method of slices
// (Bishop 1955) on circular slip surfaces, and a search for the critical circle. Plane strain,
// dry soil (no pore pressure), Mohr-Coulomb soil (c, phi, unit weight gamma), homogeneous or in
// several materials (SoilColumns), lying on a rigid base. Pure functions; the CLI (src/app)
// builds the profile from a case file.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace talus {

// The ground surface y_s(x), piecewise linear through (x[k], y[k]) with x strictly increasing,
// over the rigid base y = y_base: the soil fills y_base <= y <= y_s(x) for x[0] <= x <= x.back().
// The ends of the soil, x = x[0] and x = x.back() from the base up to the surface, are walls
// (or the end of the model) that no slip surface may cross. Where the soil thins out onto the
// base (the toe of a slope on a rigid base at toe level) the polyline comes down to y_base at
// its end, and circles may leave the soil there, through the toe.
struct SlopeProfile {
  std::vector<double> x, y;
  double y_base = 0;
  double ground(double xq) const;  // y_s(xq), clamped to the end heights outside the range
  double height() const;           // max y_s - y_base
  double x0() const { return x.front(); }
  double x1() const { return x.back(); }
};

// Builds the profile from the continuum particles of one soil material on the lattice of
// spacing dp (2D, particle centres at (i + 1/2) dp): for each lattice column the surface is
// max y + dp/2 (a point at the column centre) and the base min y - dp/2. y_base is the lowest
// base of all columns (`base_spread` receives the highest minus the lowest column base, which
// is 0 for a flat base). The polyline ends at the soil's edges, dp/2 beyond the outer column
// centres, at the height of the outer column, or on the base where that column is no thicker
// than one particle (the soil thins out onto the base there).
// Throws InputError when there are no particles or the columns do not form one body along x.
SlopeProfile profile_from_particles(const std::vector<Eigen::Vector2d>& pos, double dp,
                                    double* base_spread = nullptr);

// Mohr-Coulomb strength and unit weight of one soil material: c (Pa), phi (rad), gamma (N/m^3).
struct SoilStrength {
  double c = 0, phi = 0, gamma = 0;
};

// Several soil materials across the section: for each lattice column (centres at
// (k + 1/2) dp), its runs of one material from the top down. A run reaches from the bottom of
// the run above it (the ground for the first) down to its own `y_bottom`, where the next
// material starts (midway between the two particles; -inf for the lowest run).
struct SoilColumns {
  double dp = 0;
  long first = 0;  // lattice index of columns[0]
  std::vector<SoilStrength> materials;
  struct Run {
    double y_bottom;
    int mat;
  };
  std::vector<std::vector<Run>> columns;
  // The runs of the column under x (the outermost column beyond the soil's ends).
  const std::vector<Run>& column_at(double x) const;
  // The integral of gamma over [yb, ys] at x: a slice's weight per unit width.
  double weight_between(double x, double yb, double ys) const;
  // The material at (x, y), where a slice's base lies.
  const SoilStrength& at(double x, double y) const;
};

// The runs from the continuum particles of the soil on the lattice of spacing dp: pos[i] has
// material mat[i] (an index into `materials`).
SoilColumns columns_from_particles(const std::vector<Eigen::Vector2d>& pos, const std::vector<int>& mat,
                                   std::vector<SoilStrength> materials, double dp);

struct SlipCircle {
  double xc = 0, yc = 0, r = 0;
};

enum class SlipStatus {
  Ok,
  NoSlipMass,   // does not cut the ground surface twice (or cuts it more often, or meets the
                // upper half of the circle, or leaves through an end of the profile)
  BelowBase,    // the arc dips below the rigid base
  SmallMAlpha,  // a toe-side slice (alpha < 0) has m_alpha <= 0.2 at the converged F
                // (Whitman & Bailey 1967)
  NoDriving,    // the weight has no driving moment about the centre
  NoConvergence,
};
const char* slip_status_name(SlipStatus s);

struct BishopResult {
  SlipStatus status = SlipStatus::NoSlipMass;
  double fos = 0;
  // Where the circle cuts the ground: x1 < x2. `dir` is the direction the slide mass moves
  // along x (+1 or -1); the entry (head scarp) is the upslope end, the exit the downslope one.
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  int dir = 1;
  double weight = 0;     // total weight of the slide mass (N per metre of depth)
  double min_malpha = 0; // smallest m_alpha of the toe-side slices (alpha < 0) at the
                         // converged F; 1 when the arc has none
  int iterations = 0;
  Eigen::Vector2d entry() const { return dir > 0 ? Eigen::Vector2d(x1, y1) : Eigen::Vector2d(x2, y2); }
  Eigen::Vector2d exit() const { return dir > 0 ? Eigen::Vector2d(x2, y2) : Eigen::Vector2d(x1, y1); }
};

// Bishop's simplified method (Bishop 1955, Géotechnique 5(1); here with pore pressure u = 0)
// on `nslices` slices of equal width b over the slip mass:
//   F = sum[(c b + W tan(phi)) / m_alpha] / sum[W sin(alpha)],
//   m_alpha = cos(alpha) + sin(alpha) tan(phi) / F,
// iterated from the ordinary (Fellenius) value until |F_{k+1} - F_k| < 1e-6. c in Pa, phi in
// rad, gamma in N/m^3; W is gamma times the slice's height at its mid-point times b.
SlipStatus bishop_check(const SlopeProfile& p, const SlipCircle& s);  // geometry only
BishopResult bishop_fos(const SlopeProfile& p, const SlipCircle& s, double c, double phi,
                        double gamma, int nslices = 100);
// The same in several materials: each slice's weight is the integral of gamma over its height
// at its mid-point, and its base has the strength of the material there.
BishopResult bishop_fos(const SlopeProfile& p, const SlipCircle& s, const SoilColumns& soil,
                        int nslices = 100);

struct FosSearchOptions {
  int nslices = 100;
  int grid_x = 24, grid_y = 24;  // centres
  int grid_r = 16;               // radii per centre
  int starts = 4;                // refinements from this many of the best grid circles
  double tol = 1e-4;             // refinement stops when its step is below tol * slope height
};

struct FosSearchResult {
  bool found = false;
  SlipCircle circle;
  BishopResult best;
  long tried = 0;       // circles evaluated (grid and refinement)
  long admissible = 0;  // of which gave a factor of safety
  // The centre grid searched (for reports): [x0, x1] x [y0, y1].
  double grid_x0 = 0, grid_x1 = 0, grid_y0 = 0, grid_y1 = 0;
};

// The critical circle: the minimum of bishop_fos over circles that cut the ground surface at
// both ends and stay above the rigid base. A grid of centres above the slope, with radii from
// the surface down to the base, then a pattern search from the best grid circles.
FosSearchResult search_critical_circle(const SlopeProfile& p, double c, double phi, double gamma,
                                       const FosSearchOptions& opt = {});
FosSearchResult search_critical_circle(const SlopeProfile& p, const SoilColumns& soil,
                                       const FosSearchOptions& opt = {});

// Points of the slip arc from the entry to the exit (n + 1 points), and the closed polygon of
// the slide mass (the arc, then the ground surface back).
std::vector<Eigen::Vector2d> slip_arc_points(const SlipCircle& s, const BishopResult& r, int n);
std::vector<Eigen::Vector2d> slide_mass_polygon(const SlopeProfile& p, const SlipCircle& s,
                                                const BishopResult& r, int n);

}  // namespace talus
