#include "droplet_sph/core/SurfaceTension.hpp"

#include <algorithm>
#include <cmath>

namespace droplet_sph {

void freeSurfaceNormals(const PairList& pairs, double h, size_t nRows, const std::vector<double>& fill,
                        double fillCut, ParticleSet& ps) {
  const double tiny = 1e-6 / h;
#pragma omp parallel for schedule(dynamic, 128)
  for (size_t i = 0; i < nRows; ++i) {
    Vec2 g = Vec2::Zero();
    if (ps.colour[i] == kLiquid && fill[i] < fillCut) {
      for (uint32_t n = pairs.start[i]; n < pairs.start[i + 1]; ++n) {
        const int32_t j = pairs.j[n];
        if (ps.colour[j] == kGas) continue;  // a wall of the gas's colour (eq. 13) is outside
        g -= pairs.Fr[n] / (ps.sigma[j] * ps.sigma[j]) * (ps.r[i] - ps.r[j]);
      }
      g *= ps.sigma[i];
    }
    ps.gradC[i] = g.norm() >= tiny ? g : Vec2(Vec2::Zero());
  }
}

double freeSurfaceBand(const Kernel& kernel, double dx, double sigma0, double fillCut) {
  // A particle `depth` rows below the surface of a half lattice (the liquid at y < 0): its
  // fill and |gradC| from the rows below the surface, as freeSurfaceNormals computes them.
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  double band = 0.0;
  for (int depth = 0; depth <= reach; ++depth) {
    const double yi = -(depth + 0.5) * dx;
    double fill = kernel.W(0.0), g = 0.0;
    for (int row = 0; row <= depth + reach; ++row)
      for (int col = -reach; col <= reach; ++col) {
        if (row == depth && col == 0) continue;
        const double y = yi + (row + 0.5) * dx, r = std::hypot(col * dx, y);  // y = y_i - y_j
        if (r >= kernel.support()) continue;
        fill += kernel.W(r);
        g -= kernel.dWdr(r) / r * y / sigma0;  // sigma_i / sigma_j^2 = 1 / sigma0 on the lattice
      }
    if (fill / sigma0 < fillCut) band += std::abs(g) * dx;
  }
  return band;
}

size_t curvatureForces(const PairList& pairs, double alpha, double dx, size_t nRows, const ParticleSet& ps,
                       std::vector<Vec2>& force) {
  force.assign(nRows, Vec2::Zero());
  // The outward normal's direction (from the liquid into the gas) of a particle with a colour
  // gradient: a liquid's gradC points toward the gas already, a gas particle's toward the liquid.
  auto outward = [&](size_t i) { return ps.phase[i] == kGas ? Vec2(-ps.gradC[i]) : ps.gradC[i]; };
  size_t count = 0;
#pragma omp parallel for schedule(dynamic, 128) reduction(+ : count)
  for (size_t i = 0; i < nRows; ++i) {
    const Vec2 gi = ps.gradC[i];
    if (gi.x() == 0.0 && gi.y() == 0.0) continue;
    ++count;
    const Vec2 ni = outward(i).normalized(), ti(-ni.y(), ni.x());
    double num = 0.0, den = 0.0;
    for (uint32_t n = pairs.start[i]; n < pairs.start[i + 1]; ++n) {
      const int32_t j = pairs.j[n];
      const Vec2 gj = ps.gradC[j];
      if (ps.phase[j] == kSolid || (gj.x() == 0.0 && gj.y() == 0.0)) continue;
      const double w = -pairs.Fr[n] / ps.sigma[j];  // V_j |dW/dr| / r >= 0
      const double along = (ps.r[j] - ps.r[i]).dot(ti);
      num += w * (outward(j).normalized() - ni).dot(ti) * along;
      den += w * along * along;
    }
    const double kappa = den > 0.0 ? std::clamp(num / den, -1.0 / dx, 1.0 / dx) : 0.0;
    force[i] = -alpha * kappa * outward(i) / ps.sigma[i];
  }
  return count;
}

size_t computeSurfaceStress(const PairList& pairs, const PairCoefficients& alpha, double h, double isotropic,
                            size_t nRows, ParticleSet& ps) {
  // Below this |gradC| (in units of 1/h) the normal is undefined: skip that pair of colours.
  const double tiny = 1e-6 / h;
  size_t count = 0;
  // Static, contiguous rows, as the pair refresh splits the fluid rows that wrote their pair
  // data (see there); with the wall rows too, one range over both (a little off the
  // refresh's split of them: a matter of speed only).
#pragma omp parallel for schedule(static) reduction(+ : count)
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
        pi = pi + surfaceStress(alpha[k][l], norm, g / norm, isotropic);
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
