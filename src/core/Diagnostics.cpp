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
    if (liquid) d.maxSpeedLiquid = std::max(d.maxSpeedLiquid, ps.v[i].norm());
  }
  d.wallPenetrations = solver.wallPenetrations();
  d.interfaceParticles = solver.interfaceParticles();
  if (scene.surfaceTension.on) {
    d.capillaryNumber = scene.phases[kLiquid].mu * d.maxSpeed / scene.surfaceTension.alpha;
    d.capillaryNumberLiquid = scene.phases[kLiquid].mu * d.maxSpeedLiquid / scene.surfaceTension.alpha;
  }

  const Body* drop = scene.drop();
  if (!drop) return d;
  const Vec2 c = drop->center;
  const double R = drop->radius, band = solver.kernel().support(), dx = scene.dx;
  double mass = 0, pIn = 0, pOut = 0, nIn = 0, nOut = 0, extent = 0;
  Vec2 com = Vec2::Zero();
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const Vec2 rel = ps.r[i] - c;
    const double dist = rel.norm();
    if (ps.phase[i] == kLiquid) {
      mass += ps.m[i];
      com += ps.m[i] * ps.r[i];
      if (dist < R - band) pIn += ps.p[i], nIn += 1;
      if (std::abs(rel.y()) < dx) extent = std::max(extent, std::abs(rel.x()) + 0.5 * dx);
    } else if (dist > R + band) {
      pOut += ps.p[i], nOut += 1;
    }
  }
  if (mass > 0) d.liquidCentreOfMass = com / mass;
  if (extent > 0) d.semiAxisX = extent;
  if (nIn > 0 && nOut > 0) d.pressureJump = pIn / nIn - pOut / nOut;
  return d;
}

}  // namespace droplet_sph
