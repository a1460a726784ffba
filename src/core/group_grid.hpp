// The neighbour grid of a moving particle group, with a skin (Verlet-list style): the grid's
// search radius is 2h + skin and the group is re-sorted by cell only when a particle may have
// moved the skin since the last sort (sorting every stage cost 11 % of the dam break,
// docs/performance.md). Every query centres its stencil on the querying particle's current
// position, and the stencil holds all particles whose position at the last sort lies within
// 2h + skin of it, so the grid stays exact while no particle has moved more than the skin.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/cell_grid.hpp"

namespace talus {

template <int D>
class GroupGrid {
 public:
  static constexpr double kSkinOverH = 0.2;

  void setup(const Vec<D>& lo, const Vec<D>& hi, double h, const Periodic& periodic = Periodic{}) {
    skin_ = kSkinOverH * h;
    grid_.setup(lo, hi, 2.0 * h + skin_, kCellSplit, periodic);
    sorted_ = false;
  }
  // Re-sorts `set` when needed (also after particles were removed or added).
  void update(ParticleSet<D>& set) {
    if (!sorted_ || sorted_n_ != set.size() || drift_ >= skin_) {
      grid_.sort(set);
      sorted_ = true;
      sorted_n_ = set.size();
      drift_ = 0;
    }
  }
  // Records a move of at most dt times the largest speed in `vel` (the symplectic predictor
  // moves positions by dt/2 v^n, the corrector by dt/2 v^{n+1} from there).
  void moved(double dt, const std::vector<Vec<D>>& vel) {
    double m2 = 0;
#pragma omp parallel for schedule(static) reduction(max : m2)
    for (std::size_t i = 0; i < vel.size(); ++i) m2 = std::max(m2, vel[i].squaredNorm());
    drift_ += dt * std::sqrt(m2);
  }
  // The next update() sorts whatever the drift.
  void invalidate() { sorted_ = false; }
  const CellGrid<D>& grid() const { return grid_; }

 private:
  CellGrid<D> grid_;
  double skin_ = 0;
  double drift_ = 0;          // bound on any particle's displacement since the last sort
  std::size_t sorted_n_ = 0;  // group size at the last sort
  bool sorted_ = false;
};

}  // namespace talus
