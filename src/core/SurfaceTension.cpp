#include "droplet_sph/core/SurfaceTension.hpp"

namespace droplet_sph {

size_t computeSurfaceStress(const PairList& pairs, const PairCoefficients& alpha, double h,
                            size_t nRows, ParticleSet& ps) {
  // Below this |gradC| (in units of 1/h) the normal is undefined: skip that pair of colours.
  const double tiny = 1e-6 / h;
  size_t count = 0;
#pragma omp parallel for schedule(dynamic, 128) reduction(+ : count)  // rows differ in cost
  for (size_t i = 0; i < nRows; ++i) {
    const int32_t k = ps.colour[i];
    Vec2 grad[kNumPhases] = {Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
    bool other = false;
    for (uint32_t n = pairs.start[i]; n < pairs.start[i + 1]; ++n) {
      const int32_t j = pairs.j[n];
      const int32_t l = ps.colour[j];
      if (l == k || alpha[k][l] == 0.0) continue;  // C_j = 0 for this pair (and C_i = 0 always)
      other = true;
      grad[l] += pairs.Fr[n] / (ps.sigma[j] * ps.sigma[j]) * (ps.r[i] - ps.r[j]);
    }
    const int32_t otherFluid = k == kLiquid ? kGas : kLiquid;
    ps.gradC[i] = ps.sigma[i] * grad[otherFluid];
    Sym2 pi;
    bool any = false;
    if (other) {
      for (int l = 0; l < kNumPhases; ++l) {
        if (l == k || alpha[k][l] == 0.0) continue;
        const Vec2 g = ps.sigma[i] * grad[l];
        const double norm = g.norm();
        if (norm < tiny) continue;
        pi = pi + surfaceStress(alpha[k][l], norm, g / norm);
        any = true;
      }
    }
    ps.Pi[i] = pi;
    ps.hasPi[i] = any;
    count += any;
  }
  return count;
}

}  // namespace droplet_sph
