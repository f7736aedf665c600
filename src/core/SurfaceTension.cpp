#include "droplet_sph/core/SurfaceTension.hpp"

namespace droplet_sph {

size_t computeSurfaceStress(const PairList& pairs, double alpha, double h, ParticleSet& ps) {
  // Below this |gradC| (in units of 1/h) the normal is undefined: skip the particle.
  const double tiny = 1e-6 / h;
  size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const int32_t phase = ps.phase[i];
    Vec2 g = Vec2::Zero();
    bool other = false;
    for (uint32_t k = pairs.start[i]; k < pairs.start[i + 1]; ++k) {
      const int32_t j = pairs.j[k];
      const int32_t pj = ps.phase[j];
      if (pj == phase || pj == kSolid) continue;  // C_j = 0 (and C_i = 0 always)
      other = true;
      g += pairs.Fr[k] / (ps.sigma[j] * ps.sigma[j]) * Vec2(pairs.dx[k], pairs.dy[k]);
    }
    g *= ps.sigma[i];
    const double norm = g.norm();
    ps.gradC[i] = g;
    if (!other || norm < tiny) {
      ps.Pi[i] = Sym2{};
      ps.hasPi[i] = 0;
      continue;
    }
    ps.Pi[i] = surfaceStress(alpha, norm, g / norm);
    ps.hasPi[i] = 1;
    ++count;
  }
  return count;
}

}  // namespace droplet_sph
