// The skin of a rock particle (rock_stress="skin" on <soil>). Pure law, no state.
//
// Why: Adami's ghost treatment (an extrapolated stress and a mirrored no-slip velocity) is
// right for walls and for bodies that stand, but a moving rock a few particles across is not
// bonded by it: in the upper-bound check on T-Case 2's slope (docs/validation.md) 38 bonded rocks
// left the factor of safety at that of the slope without them (0.903 against 0.919 at 4 x 4
// particles), where the same squares of soil that does not yield gave 1.065.
//
// The skin makes each rock particle what such strong soil's particles are to their neighbours,
// while it moves with its body: the soil sees the particle's own velocity (the body's point
// velocity), and a stress sigma_w of its own, which starts as Adami's extrapolation and evolves
// by the elastic part of seed Eq. 12 (Jaumann), driven by the particle's SPH velocity gradient
// L_w = -sum_j V_j (v_w - v_j) (x) grad_w W_wj over its soil neighbours and the particles of
// its own body (those complete the kernel support; moving rigidly, they add the body's spin).
// The skin never yields: where soil flows past a rock its strain grows, the interface becomes
// stronger than the soil, and the shear band sits one particle off the face (the disc drag
// at 4 across is 7 % above Randolph & Houlsby's rough cylinder; docs/notes/rock-skin-experiment.md).
#pragma once

#include "core/sym_tensor.hpp"
#include "soil/drucker_prager.hpp"

namespace talus::soil {

// d sigma_w / dt of a skin with stress sigma and velocity gradient L (3 x 3, the plane-strain
// rows zero), for the soil's elastic moduli.
inline Sym3 skin_stress_rate(const Sym3& sigma, const Eigen::Matrix3d& L, const ElasticModuli& el) {
  return jaumann_elastic_rate(sigma, strain_rate(L), spin_rate(L), el.K, el.G);
}

}  // namespace talus::soil
