// Surface tension as a stress tensor (CSF, Hu & Adams 2006; paper eqs. 9-10).
#pragma once
#include <cstddef>

#include "droplet_sph/core/CellGrid.hpp"
#include "droplet_sph/core/ParticleSet.hpp"

namespace droplet_sph {

// For every fluid particle i of phase k, the colour gradient toward the other fluid
// phase l (C = 1 on phase l, 0 elsewhere, walls included):
//   gradC_i = sigma_i sum_j (C_i/sigma_i^2 + C_j/sigma_j^2) F_ij e_ij      (eq. 10 input)
// and the surface stress (eq. 10, = eq. 9 with n = gradC/|gradC|, d = 2):
//   Pi_i = alpha (|gradC_i|^2 I/d - gradC_i gradC_i) / |gradC_i|.
// Particles with no neighbour of the other phase (or a vanishing gradient) get Pi = 0
// and hasPi = 0 and cost nothing further. Returns the number of particles with Pi != 0.
size_t computeSurfaceStress(const PairList& pairs, double alpha, double h, ParticleSet& ps);

// Pi from a colour gradient and a unit normal (eq. 9): alpha |gradC| (I/d - n n).
inline Sym2 surfaceStress(double alpha, double gradCNorm, const Vec2& n) {
  const double s = alpha * gradCNorm;
  return {s * (0.5 - n.x() * n.x()), -s * n.x() * n.y(), s * (0.5 - n.y() * n.y())};
}

}  // namespace droplet_sph
