// Surface tension as a stress tensor (CSF, Hu & Adams 2006; paper eqs. 9-10).
#pragma once
#include <array>
#include <cstddef>

#include "droplet_sph/core/CellGrid.hpp"
#include "droplet_sph/core/ParticleSet.hpp"

namespace droplet_sph {

// Surface tension coefficient of each colour pair (k, l), symmetric; zero where a pair has
// no tension: alpha[liquid][gas] = alpha_lg, and in the three-phase model alpha_sl, alpha_sg.
using PairCoefficients = std::array<std::array<double, kNumPhases>, kNumPhases>;

// For every particle i in rows [0, nRows) of colour k and every other colour l with
// alpha^kl > 0, the colour gradient toward l (C^kl = 1 on particles of colour l, 0 elsewhere):
//   gradC^kl_i = sigma_i sum_j (C_i/sigma_i^2 + C_j/sigma_j^2) F_ij e_ij   (C_i = 0)
// and the surface stress summed over the pairs (eq. 11), each by eq. 10 (= eq. 9, d = 2):
//   Pi_i = sum_l alpha^kl (|gradC^kl|^2 I/d - gradC^kl gradC^kl) / |gradC^kl|.
// ps.gradC gets the gradient toward the other fluid phase (the liquid-gas one). Particles
// with no neighbour of another colour (or a vanishing gradient) get Pi = 0 and hasPi = 0 and
// cost nothing further. Returns the number of rows with Pi != 0.
size_t computeSurfaceStress(const PairList& pairs, const PairCoefficients& alpha, double h,
                            size_t nRows, ParticleSet& ps);

// Pi from a colour gradient and a unit normal (eq. 9): alpha |gradC| (I/d - n n).
inline Sym2 surfaceStress(double alpha, double gradCNorm, const Vec2& n) {
  const double s = alpha * gradCNorm;
  return {s * (0.5 - n.x() * n.x()), -s * n.x() * n.y(), s * (0.5 - n.y() * n.y())};
}

}  // namespace droplet_sph
