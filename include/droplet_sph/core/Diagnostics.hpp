// Diagnostics computed from the solver state (method.md section 4).
#pragma once
#include <cmath>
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
  double maxSpeedLiquid = 0.0;
  size_t wallPenetrations = 0;

  // The drop (the scene's first liquid circle; NaN where the scene has none).
  Vec2 liquidCentreOfMass = Vec2::Constant(NAN);
  double semiAxisX = NAN;         // extent of the liquid along the horizontal line through the drop centre
  double pressureJump = NAN;      // mean p of liquid with |r - c| < R - support minus mean p
                                  // of gas with |r - c| > R + support (method.md 5, laplace)
  double capillaryNumber = NAN;   // mu_liquid |u|max / alpha, |u|max over all fluid (spurious currents at rest)
  double capillaryNumberLiquid = NAN;  // the same with |u|max over the liquid only
  size_t interfaceParticles = 0;  // fluid particles carrying a surface stress
};

Diagnostics measure(const Solver& solver);

}  // namespace droplet_sph
