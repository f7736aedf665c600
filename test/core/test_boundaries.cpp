// Boundary treatments: a symmetry plane gives the same flow as the full mirrored domain;
// a blown-up run stops with a BlowUpError naming the step and the particle.
#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.hpp"
#include "droplet_sph/core/Diagnostics.hpp"

using namespace droplet_sph;

namespace {

std::string dropInBox(const std::string& xmin, const std::string& left) {
  return R"(
name: drop_in_box
domain: {xmin: )" + xmin + R"(, xmax: 0.5, ymin: 0, ymax: 1}
resolution: {dx: 1/40}
boundaries: {left: )" + left + R"(, right: no_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 2, mu: 0.01, c0: 15, background: 0.5}
  gas: {rho0: 1, mu: 0.01, gamma: 1.4, c0: 15, background: 0.5}
fill: gas
bodies: [{shape: circle, phase: liquid, center: [0, 0.3], radius: 0.2, velocity: [0, -0.5]}]
gravity: [0, -1]
time: {dt: adaptive, end: 1}
)";
}

struct Moments {
  double mass = 0, ke = 0, yc = 0, x2 = 0;
};

Moments liquidMoments(const Solver& s) {
  const ParticleSet& ps = s.particles();
  Moments m;
  for (size_t i = 0; i < ps.nFluid; ++i) {
    if (ps.phase[i] != kLiquid) continue;
    m.mass += ps.m[i];
    m.ke += 0.5 * ps.m[i] * ps.v[i].squaredNorm();
    m.yc += ps.m[i] * ps.r[i].y();
    m.x2 += ps.m[i] * ps.r[i].x() * ps.r[i].x();
  }
  m.yc /= m.mass;
  m.x2 /= m.mass;
  return m;
}

TEST(Boundaries, SymmetryPlaneEqualsFullMirroredDomain) {
  Solver full(loadSceneText(dropInBox("-0.5", "no_slip")));
  Solver half(loadSceneText(dropInBox("0", "symmetry")));
  EXPECT_EQ(full.particles().nFluid, 2 * half.particles().nFluid);
  test::runTo(full, 0.15);
  test::runTo(half, 0.15);
  ASSERT_EQ(full.stepCount(), half.stepCount());  // same adaptive steps
  const Moments f = liquidMoments(full), h = liquidMoments(half);
  // The mirror images reproduce the other half exactly in exact arithmetic; only the
  // summation order differs. That round-off grows (measured: relative KE difference 5e-15
  // at t = 0.001, 1e-7 at t = 0.02, then steady at ~1e-7), so 1e-6 relative; a missing
  // ghost or a wrongly mirrored velocity gives differences of order 1e-2.
  EXPECT_NEAR(f.ke, 2 * h.ke, 1e-6 * f.ke);
  EXPECT_NEAR(f.yc, h.yc, 1e-8);
  EXPECT_NEAR(f.x2, h.x2, 1e-8);
  EXPECT_GT(f.ke, 1e-3);  // something happened: the drop is falling and deforming
  // The full run stays mirror-symmetric: total x momentum ~ 0.
  EXPECT_LT(std::abs(measure(full).momentum.x()), 1e-9);
}

TEST(Boundaries, BlowUpIsDetectedWithStepAndParticle) {
  // Sound speed far too low for the impact speed: the wall's pressure cannot hold the drop
  // (the integrator mirrors what reaches its first layer back, and the run blows up).
  Scene scene = loadSceneText(dropInBox("0", "symmetry"),
                              {{"bodies.0.velocity", "[0, -400]"}, {"phases.liquid.c0", "0.01"},
                               {"phases.gas.c0", "0.01"}});
  Solver s(scene);
  try {
    for (int i = 0; i < 5000; ++i) s.step();
    FAIL() << "no blow-up detected";
  } catch (const BlowUpError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("blow-up at step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle"), std::string::npos) << msg;
    EXPECT_NE(msg.find(" at ("), std::string::npos) << msg;  // where it was
  }
}

TEST(Boundaries, ACollapsedTimeStepIsABlowUp) {
  // A run-away velocity drives the acoustic limit 0.25 h / (c + |v|) far down: the run must
  // stop with a message, not crawl on at ever smaller steps.
  Solver s(loadSceneText(dropInBox("0", "symmetry")));
  s.setVelocity([](const Vec2&, int) { return Vec2(0.0, -1e9); });
  try {
    s.step();
    FAIL() << "no blow-up detected";
  } catch (const BlowUpError& e) {
    EXPECT_NE(std::string(e.what()).find("the time step fell to"), std::string::npos) << e.what();
  }
}

}  // namespace
