// Diagnostics computed from the solver state (method.md section 4).
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

#include "droplet_sph/core/Solver.hpp"

namespace droplet_sph {

// A contact line of the wetted wall as a viewer draws it (the node's rviz markers).
struct LineView {
  Vec2 point = Vec2::Zero();             // the triple point, on the wall surface
  Vec2 towardGas = Vec2::UnitX();        // wall tangent from the liquid toward the gas
  Vec2 wallNormal = Vec2::UnitY();       // into the fluid
  Vec2 interface = Vec2::Constant(NAN);  // unit direction of the fitted interface, into the fluid (NaN: no fit)
  double localDeg = NAN;                 // its angle inside the liquid, method (b)
};

struct Diagnostics {
  double time = 0.0;
  long step = 0;
  double dt = 0.0;
  double kineticEnergyLiquid = 0.0;  // sum 1/2 m |v|^2 over liquid particles
  double kineticEnergyGas = 0.0;
  double massLiquid = 0.0, massGas = 0.0;
  double liquidArea = 0.0;           // sum m / rho0 over the liquid (its volume per unit depth)
  double liquidAreaNow = 0.0;        // sum m / rho over the liquid: its area as compressed now
  Vec2 momentum = Vec2::Zero();      // total over fluid particles
  double maxDensityDev = 0.0;        // max |rho/rho0 - 1| over fluid particles
  double maxSpeed = 0.0;
  double maxSpeedLiquid = 0.0;
  size_t wallPenetrations = 0;
  double wallPenetrationDepth = 0.0;  // the deepest of them past the wall surface, in dx
  size_t wallReflections = 0;        // Solver::wallReflections: mirrored back from a wall's first layer so far
  size_t detachedLiquid = 0;         // liquid particles with no liquid neighbour within 2 dx

  // The drop (the scene's first liquid circle; NaN where the scene has none).
  Vec2 liquidCentreOfMass = Vec2::Constant(NAN);
  double semiAxisX = NAN;         // extent of the liquid along the horizontal line through the drop centre
  double deformation = NAN;       // sum m ((x - cx)^2 - (y - cy)^2) / sum m over the liquid, about the
                                  // drop's initial centre: the mode-2 shape of a free drop, read the
                                  // same for a full, half or quarter drop (mirror images add to it
                                  // what the modelled part holds); zero for a circle
  double pressureJump = NAN;      // mean p of liquid with |r - c| < R - support minus mean p
                                  // of gas with |r - c| > R + support (method.md 5, laplace);
                                  // the sides swapped for a meniscus (liquidOutsideFit)
  double capillaryNumber = NAN;   // mu_liquid |u|max / alpha, |u|max over all fluid (spurious currents at rest)
  double capillaryNumberLiquid = NAN;  // the same with |u|max over the liquid only
  size_t interfaceParticles = 0;  // fluid particles carrying a surface stress

  // Wetting (method.md 4), on the wall with the most liquid in its first layer; NaN when
  // no drop touches a wall. Angles in degrees, measured inside the liquid.
  int wettedWall = -1;               // index into sceneWalls(scene)
  int contactLines = 0;              // on the wetted wall, inside the domain
  double contactAngleFitDeg = NAN;   // (a) circle fit to the interface above the wall band
  double contactAngleLocalDeg = NAN; // (b) the interface's angle at the wall near each line, mean of the lines
  double contactAngleLeftDeg = NAN, contactAngleRightDeg = NAN;  // (b) per line (low / high s)
  double thetaDDeg = NAN;            // theta_D the corrected model applies (NaN for other models;
                                     // hysteresis laws: the mean of the contact lines')
  double thetaAdvancingDeg = NAN;    // hysteresis laws: this step's advancing and receding angles
  double thetaRecedingDeg = NAN;     // (moved by eq. 16 under kistler_hysteresis), else NaN
  Vec2 lineForceOnWalls = Vec2::Zero();  // closure line_force: the walls' reaction (Wetting::wallReaction)
  double lineWallShear = NAN;        // closure line_force: the walls' viscous force toward the gas at
                                     // the lines, mean of the lines (Wetting::lineWallShear)
  double contactLineSpeed = NAN;     // d(first-layer base half-width)/dt, smoothed (Wetting::lineSpeed)
  double contactLineCapillaryNumber = NAN;  // mu_liquid U / alpha of that speed
  double spreadFactor = NAN;         // the base on the wall (lines moved to it, measureWetting) / initial drop diameter
  double spreadRadius = NAN;         // half the contact-line diameter
  double dropHeight = NAN;           // highest interface point above the wall
  Vec2 fitCentre = Vec2::Constant(NAN);
  double fitRadius = NAN;
  bool liquidOutsideFit = false;     // the liquid lies outside the fitted circle (a concave meniscus)
  double maxNormalDeviationDeg = NAN;  // computed vs exact (fitted circle) normals, above the band
  std::vector<LineView> lineViews;    // the wetted wall's lines inside the domain
  std::vector<double> wallShear;     // du/dn of the first fluid layer, binned from the drop
                                     // centre (0) to the domain side (1), outward positive
};

constexpr int kWallShearBins = 20;

Diagnostics measure(const Solver& solver);

}  // namespace droplet_sph
