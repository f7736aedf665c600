#include "droplet_sph/core/Diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace droplet_sph {

Diagnostics measure(const Solver& solver) {
  const ParticleSet& ps = solver.particles();
  const Scene& scene = solver.scene();
  Diagnostics d;
  d.time = solver.time();
  d.step = solver.stepCount();
  d.dt = solver.dt();
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const double ke = 0.5 * ps.m[i] * ps.v[i].squaredNorm();
    const bool liquid = ps.phase[i] == kLiquid;
    (liquid ? d.kineticEnergyLiquid : d.kineticEnergyGas) += ke;
    (liquid ? d.massLiquid : d.massGas) += ps.m[i];
    d.momentum += ps.m[i] * ps.v[i];
    d.maxDensityDev =
        std::max(d.maxDensityDev, std::abs(ps.rho[i] / scene.phases[ps.phase[i]].rho0 - 1.0));
    d.maxSpeed = std::max(d.maxSpeed, ps.v[i].norm());
  }
  d.wallPenetrations = solver.wallPenetrations();
  return d;
}

}  // namespace droplet_sph
