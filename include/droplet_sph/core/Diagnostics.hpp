// Diagnostics computed from the solver state (method.md section 4).
#pragma once
#include <cstddef>

#include "droplet_sph/core/Solver.hpp"

namespace droplet_sph {

struct Diagnostics {
  double time = 0.0;
  long step = 0;
  double dt = 0.0;
  double kineticEnergyLiquid = 0.0;  // sum 1/2 m |v|^2 over liquid particles
  double kineticEnergyGas = 0.0;
  double massLiquid = 0.0, massGas = 0.0;
  Vec2 momentum = Vec2::Zero();      // total over fluid particles
  double maxDensityDev = 0.0;        // max |rho/rho0 - 1| over fluid particles
  double maxSpeed = 0.0;
  size_t wallPenetrations = 0;
};

Diagnostics measure(const Solver& solver);

}  // namespace droplet_sph
