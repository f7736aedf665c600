// A wall is impermeable: a fluid particle that a drift carries to the wall's first particle
// layer, half a dx behind the surface of a domain side or a solid body, is mirrored back in
// front of it and loses its velocity into the wall (Solver::move); it is counted
// (Solver::wallReflections).
#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.hpp"
#include "droplet_sph/core/Diagnostics.hpp"

using namespace droplet_sph;

namespace {

// A still gas box with a no-slip floor and a solid disc; no surface tension, no gravity.
const char* kBox = R"(
name: impermeable
domain: {xmin: 0, xmax: 0.4, ymin: 0, ymax: 0.4}
resolution: {dx: 0.4/20, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: periodic, right: periodic, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1.0, mu: 0.01, c0: 10, background: 1}
  gas: {rho0: 1.0, mu: 0.01, gamma: 1.4, c0: 10, background: 1}
fill: gas
bodies: [{shape: circle, phase: solid, center: [0.25, 0.25], radius: 0.06}]
time: {dt: adaptive, end: 1}
)";

// Fires the fluid particle nearest `at` in direction `dir` at `speed` (30 c0: the wall's
// pressure, of order rho c0^2, changes it by less than 1% over the few steps to the wall) and
// returns its index (sorting is off for the first 100 steps).
size_t fire(Solver& s, const Vec2& at, const Vec2& dir, double speed) {
  const ParticleSet& ps = s.particles();
  size_t k = 0;
  for (size_t i = 0; i < ps.nFluid; ++i)
    if ((ps.r[i] - at).norm() < (ps.r[k] - at).norm()) k = i;
  const Vec2 target = ps.r[k];
  s.setVelocity([&](const Vec2& r, int) { return r == target ? Vec2(speed * dir) : Vec2(Vec2::Zero()); });
  return k;
}

// Steps until the integrator has put a particle back in front of a wall (or 50 steps),
// asserting after each step that no fluid particle lies half a dx or more behind one (without
// the mirror the fired particle goes on into the wall); returns the steps taken.
int runToWall(Solver& s) {
  int n = 0;
  while (n < 50 && s.wallReflections() == 0) {
    s.step();
    ++n;
    EXPECT_LT(measure(s).wallPenetrationDepth, 0.5) << "step " << n;
  }
  return n;
}

}  // namespace

TEST(ImpermeableWalls, AParticleFiredAtTheFloorIsMirroredBack) {
  // A first-layer particle (0.5 dx above the floor) fired down at 30 c0: the acoustic step
  // (0.25 h / (c0 + |v|)) carries it about dx / 4 a step, to the first wall layer within 6
  // steps, where without the mirror it would go on into the wall. Mirrored once, it has lost its
  // normal velocity: what is left is the second half-kick of the wall's pressure, far below its
  // speed (an elastic bounce would leave at about the speed itself).
  Solver s(loadSceneText(kBox));
  const double speed = 300.0;
  const size_t k = fire(s, Vec2(0.1, 0.0), Vec2(0, -1), speed);
  EXPECT_NEAR(s.particles().r[k].y(), 0.5 * s.scene().dx, 1e-12);
  EXPECT_LE(runToWall(s), 6);
  EXPECT_EQ(s.wallReflections(), 1u);
  EXPECT_LT(std::abs(s.particles().v[k].y()), 0.05 * speed);
  EXPECT_GT(s.particles().r[k].y(), 0.0);
}

TEST(ImpermeableWalls, AParticleFiredAtASolidIsMirroredBack) {
  // The same at the disc (radius 0.06 about (0.25, 0.25)): a particle just above its top,
  // fired down through the surface, comes back out above it.
  Solver s(loadSceneText(kBox));
  const Vec2 centre(0.25, 0.25);
  const double speed = 300.0;
  const size_t k = fire(s, centre + Vec2(0, 0.06 + 0.5 * 0.02), Vec2(0, -1), speed);
  const double gap = (s.particles().r[k] - centre).norm() - 0.06;
  ASSERT_GT(gap, 0.0);
  ASSERT_LT(gap, 2.0 * 0.02);
  EXPECT_LE(runToWall(s), 10);  // about dx / 4 a step
  const ParticleSet& ps = s.particles();
  EXPECT_EQ(s.wallReflections(), 1u);
  EXPECT_GT((ps.r[k] - centre).norm(), 0.06);
  // Hit about 10 degrees off its normal: the tangential part, sin(10) of the speed, stays.
  EXPECT_LT(std::abs(ps.v[k].dot((ps.r[k] - centre).normalized())), 0.05 * speed);
}
