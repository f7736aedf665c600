// The line-force closure (Young's force, method.md 7; Wetting::applyLineForces) and the cap
// body it starts from: the wall takes exactly alpha cos(theta_D) per contact line, a full
// drop's two lines cancel (momentum conserved), and the hysteresis laws hold a line inside
// [theta_r, theta_a] with a force between the two bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "TestUtil.hpp"

using namespace droplet_sph;

namespace {

// config/scenes/cap_hysteresis.yaml at 0.5/30 with a static theta_D and a cap at `cap` degrees.
Scene capScene(double thetaD, double cap, const Overrides& more = {}) {
  Overrides o{{"resolution.dx", "0.5/30"}, {"wetting.angle_law", "static"}, {"wetting.theta_deg", std::to_string(thetaD)},
              {"bodies.0.theta_deg", std::to_string(cap)}};
  o.insert(o.end(), more.begin(), more.end());
  return loadSceneFile(test::sourcePath("config/scenes/cap_hysteresis.yaml"), o);
}

TEST(LineForce, CapBodyHoldsItsAreaAndShape) {
  // The 60-degree cap of area pi 0.25^2 / 2 mirrored at x = 0: in the domain half of it.
  // Its lattice area differs from the exact one by the staircase of a 16-particle-high cap:
  // about 1 dx along the arc's length (0.55) over the area (0.049): 2% at 0.5/30.
  const Scene s = capScene(60, 60);
  const Body& cap = *s.drop();
  EXPECT_EQ(cap.shape, Body::Shape::Cap);
  EXPECT_NEAR(cap.radius, 0.25, 1e-6);  // D0 = 0.5, the half disc of the same area
  const double t = kPi / 3, R = std::sqrt(cap.area / (t - std::sin(t) * std::cos(t)));
  EXPECT_NEAR(cap.capRadius, R, 1e-12);
  EXPECT_NEAR(cap.capCentre.y(), -R * std::cos(t), 1e-12);  // below the wall for t < 90 degrees
  Solver solver(s);
  double liquid = 0.0;
  for (size_t i = 0; i < solver.particles().nFluid; ++i) liquid += solver.particles().phase[i] == kLiquid;
  EXPECT_NEAR(liquid * s.dx * s.dx / (0.5 * cap.area), 1.0, 0.02);
}

TEST(LineForce, WallTakesAlphaCosThetaDAtEachLine) {
  // One contact line in the domain, far from the symmetry plane (no ghosts in its support):
  // the fluid receives alpha cos(theta_D) toward the gas, exactly, by the normalisation.
  // Also with a gas 1000 times lighter, where Young's force (by mass) and the traction's
  // take-back (by volume) are spread with different weights.
  for (const char* gasRho : {"1", "0.001"})
    for (double theta : {20.0, 60.0, 90.0, 150.0}) {
      Solver solver(capScene(theta, 60, {{"surface_tension.alpha", "2"}, {"phases.gas.rho0", gasRho}}));
      const Vec2 reaction = solver.wetting().wallReaction();
      EXPECT_NEAR(reaction.x(), -2.0 * std::cos(theta * kPi / 180), 1e-9) << theta << " " << gasRho;  // gas toward +x
      EXPECT_NEAR(reaction.y(), 0.0, 1e-12) << theta << " " << gasRho;
    }
  // The paper's closure applies no line force.
  Solver eq12(capScene(60, 60, {{"wetting.closure", "eq12"}}));
  EXPECT_EQ(eq12.wetting().wallReaction(), Vec2(Vec2::Zero()));
}

TEST(LineForce, TractionIsTakenBackByVolumeWhateverTheDensities) {
  // At theta_D = 90 Young's force is zero and the closure only takes the interface's traction
  // S_l back. The stress pairs that make S_l depend on the particles' volumes, not on their
  // densities, so the take-back must not either: a gas 1000 times lighter (the same lattice,
  // the same P0 = rho0 c0^2 / gamma and background, at rest) must see the same force on every
  // particle.
  // With mass weights the gas near the line would give back 1/1000 of its share and keep its
  // stress-pair force (the glycerin blow-up of commit 943a538). Tolerance: round-off of forces
  // of order alpha / dx, relative 1e-9.
  Solver a(capScene(90, 60)), b(capScene(90, 60, {{"phases.gas.rho0", "0.001"}, {"phases.gas.c0", "632.45553203367587"}}));
  const ParticleSet &pa = a.particles(), &pb = b.particles();
  ASSERT_EQ(pa.nFluid, pb.nFluid);
  ASSERT_FALSE(a.wetting().contactLines().empty());
  double scale = 0.0;
  for (size_t i = 0; i < pa.nFluid; ++i) scale = std::max(scale, (pa.m[i] * pa.a[i]).norm());
  for (size_t i = 0; i < pa.nFluid; ++i) {
    ASSERT_EQ(pa.id[i], pb.id[i]);
    EXPECT_LT((pa.m[i] * pa.a[i] - pb.m[i] * pb.a[i]).norm(), 1e-9 * scale) << "particle " << pa.id[i] << " phase " << pa.phase[i];
  }
}

TEST(LineForce, WallShearAtTheLineIsTheFloorsViscousForce) {
  // A flow along the floor, u = U sin^2(pi (x - a) / (xmax - 2 a)) for a < x < xmax - a and zero
  // elsewhere (a = two kernel supports): the symmetry plane's ghosts and the free-slip side and
  // top see no viscous force, and the fluid-fluid viscous pairs are antisymmetric, so the change
  // of the fluid's total force from mu to 2 mu is the no-slip floor's viscous force at mu - an
  // independent path to the same number. The whole floor belongs to the one contact line:
  // lineWallShear (toward the gas, +x) must equal it, and be negative (the floor drags a flow
  // toward the gas back). Tolerance: round-off of sums of about 10^4 pair forces, relative 1e-9.
  auto run = [](double mu, double& total) {
    const std::string m = std::to_string(mu);
    Solver solver(capScene(60, 60, {{"phases.liquid.mu", m}, {"phases.gas.mu", m}}));
    const double a = 2.0 * solver.kernel().support(), xmax = solver.scene().xmax;
    solver.setVelocity([&](const Vec2& r, int) {
      const double x = r.x(), s = std::sin(kPi * (x - a) / (xmax - 2.0 * a));
      return Vec2(x > a && x < xmax - a ? 0.1 * s * s : 0.0, 0.0);
    });
    const ParticleSet& ps = solver.particles();
    total = 0.0;
    for (size_t i = 0; i < ps.nFluid; ++i) total += ps.m[i] * ps.a[i].x();
    EXPECT_EQ(solver.wetting().lineWallShear().size(), 1u);
    return solver.wetting().lineWallShear().at(0);
  };
  double f1 = 0.0, f2 = 0.0;
  const double shear = run(0.15, f1), shear2 = run(0.3, f2);
  EXPECT_LT(shear, 0.0);
  EXPECT_NEAR(shear, f2 - f1, 1e-9 * std::abs(f1) + 1e-12);
  EXPECT_NEAR(shear2, 2.0 * shear, 1e-9 * std::abs(shear));  // linear in mu
}

TEST(LineForce, OnTheLiquidItLeavesTheGasAlone) {
  // wetting.line_force_on: liquid spreads Young's force and the traction's take-back over the
  // liquid within line_force_reach supports. Then the reach changes no gas particle's force
  // (bit for bit) and the wall still takes exactly alpha cos(theta_D); with line_force_on:
  // fluid the gas near the line takes a share, so a wider reach changes its forces. At
  // theta_D = 20 the gas holds most of the support around the line.
  auto forces = [](const char* on, const char* reach, Vec2& reaction) {
    Solver solver(capScene(20, 20, {{"wetting.line_force_on", on}, {"wetting.line_force_reach", reach}}));
    reaction = solver.wetting().wallReaction();
    const ParticleSet& ps = solver.particles();
    std::vector<Vec2> f(ps.nFluid);
    for (size_t i = 0; i < ps.nFluid; ++i) f[i] = ps.m[i] * ps.a[i];
    return std::make_pair(f, std::vector<int32_t>(ps.phase.begin(), ps.phase.begin() + ps.nFluid));
  };
  Vec2 r2, r3, rf1, rf2;
  const auto [l2, phase] = forces("liquid", "2", r2);
  const auto [l3, unused] = forces("liquid", "3", r3);
  const auto [f1, unused1] = forces("fluid", "1", rf1);
  const auto [f2, unused2] = forces("fluid", "2", rf2);
  for (const Vec2& r : {r2, r3, rf1, rf2}) EXPECT_NEAR(r.x(), -std::cos(20 * kPi / 180), 1e-9);
  double gasChangeLiquid = 0.0, gasChangeFluid = 0.0, liquidChange = 0.0;
  for (size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] == kGas) {
      gasChangeLiquid = std::max(gasChangeLiquid, (l3[i] - l2[i]).norm());
      gasChangeFluid = std::max(gasChangeFluid, (f2[i] - f1[i]).norm());
    } else {
      liquidChange = std::max(liquidChange, (l3[i] - l2[i]).norm());
    }
  }
  EXPECT_EQ(gasChangeLiquid, 0.0);
  EXPECT_GT(liquidChange, 1e-4);  // the liquid's share of Young's force moves with the reach
  EXPECT_GT(gasChangeFluid, 1e-4);
}

TEST(LineForce, FullDropLinesCancel) {
  // A full cap (no symmetry plane): two lines whose forces are equal and opposite, so the
  // line forces add no momentum to the fluid (to round-off).
  const Scene s = capScene(40, 60, {{"domain.xmin", "-0.8"}, {"boundaries.left", "free_slip"}});
  Solver solver(s);
  ASSERT_EQ(solver.wetting().contactLines().size(), 2u);
  EXPECT_NEAR(solver.wetting().wallReaction().x(), 0.0, 1e-12);
  for (double t : solver.wetting().lineThetas()) EXPECT_NEAR(t, 40 * kPi / 180, 1e-15);
}

TEST(LineForce, HysteresisHoldsTheForceInsideTheWindow) {
  // Window [40, 80]: a new line starts at the middle of the force window,
  // F = (cos 40 + cos 80) / 2 = 0.470 (theta 61.97), and a step later it is still within it.
  const Scene s = capScene(60, 60, {{"wetting.angle_law", "hysteresis"}, {"wetting.theta_a_deg", "80"}, {"wetting.theta_r_deg", "40"}});
  Solver solver(s);
  const double mid = std::acos(0.5 * (std::cos(40 * kPi / 180) + std::cos(80 * kPi / 180)));
  ASSERT_FALSE(solver.wetting().lineThetas().empty());
  for (double t : solver.wetting().lineThetas()) EXPECT_NEAR(t, mid, 1e-12);
  EXPECT_NEAR(solver.wetting().thetaAdvancing(), 80 * kPi / 180, 1e-15);
  EXPECT_NEAR(solver.wetting().thetaReceding(), 40 * kPi / 180, 1e-15);
  for (int k = 0; k < 200; ++k) solver.step();
  for (double t : solver.wetting().lineThetas()) {
    EXPECT_GE(t, 40 * kPi / 180);
    EXPECT_LE(t, 80 * kPi / 180);
  }
  // A window that does not contain the drop's angle: the force sits at its bound.
  solver.setHysteresis(70 * kPi / 180, 75 * kPi / 180, false);
  for (int k = 0; k < 5; ++k) solver.step();
  for (double t : solver.wetting().lineThetas()) EXPECT_NEAR(t, 70 * kPi / 180, 1e-9);
  EXPECT_THROW(solver.setHysteresis(80 * kPi / 180, 70 * kPi / 180, false), std::invalid_argument);
  EXPECT_THROW(solver.setHysteresis(0.0, 70 * kPi / 180, false), std::invalid_argument);
  Solver eq12(capScene(60, 60, {{"wetting.closure", "eq12"}}));
  EXPECT_THROW(eq12.setHysteresis(0.7, 1.2, false), std::invalid_argument);
}

TEST(LineForce, KistlerHysteresisWidensTheWindowWithTheLineSpeed) {
  // Under kistler_hysteresis the ends follow eq. 16 with the drop's line speed: at rest the
  // window is [theta_r, theta_a]; a spreading line raises the advancing end (f_H(Ca + f_H^-1(theta_a))).
  const Scene s = capScene(60, 90, {{"wetting.angle_law", "kistler_hysteresis"}, {"wetting.theta_a_deg", "50"},
                                    {"wetting.theta_r_deg", "30"}, {"phases.liquid.mu", "0.3"}});
  Solver solver(s);
  for (int k = 0; k < 2000; ++k) solver.step();
  const Wetting& w = solver.wetting();
  ASSERT_GT(w.lineSpeed(), 0.0);  // the 90-degree cap spreads toward 50
  EXPECT_NEAR(w.thetaAdvancing(), kistlerAngle(w.lineCapillaryNumber(), 50 * kPi / 180), 1e-12);
  EXPECT_GT(w.thetaAdvancing(), 50 * kPi / 180);
  EXPECT_NEAR(w.thetaReceding(), 30 * kPi / 180, 1e-12);  // not receding: the static end
}

TEST(LineForce, AngleRangeNoteFollowsTheClosure) {
  WettingProps w;
  w.model = WettingProps::Model::Corrected;
  w.closure = WettingProps::Closure::LineForce;
  w.thetaDeg = 150.0;
  EXPECT_EQ(angleRangeNote(w), "");  // eq. 12 would note it (above 135)
  w.thetaDeg = 20.0;
  EXPECT_NE(angleRangeNote(w).find("outside [30, 160], the range the line-force closure"), std::string::npos)
      << angleRangeNote(w);
  w.law = WettingProps::AngleLaw::Hysteresis;
  w.thetaRDeg = 50, w.thetaADeg = 165;
  EXPECT_NE(angleRangeNote(w).find("theta_a = 165"), std::string::npos) << angleRangeNote(w);
  w.thetaADeg = 80;
  EXPECT_EQ(angleRangeNote(w), "");
}

}  // namespace

namespace {

// A one-line SceneError naming each of `parts`.
void expectSceneError(const Overrides& o, std::initializer_list<const char*> parts) {
  try {
    loadSceneFile(test::sourcePath("config/scenes/cap_hysteresis.yaml"), o);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg;
  }
}

TEST(LineForce, BadHysteresisAndCapInputIsRefused) {
  expectSceneError({{"wetting.theta_r_deg", "75"}}, {"wetting.theta_r_deg", "75", "must not exceed theta_a_deg = 70"});
  expectSceneError({{"wetting.theta_a_deg", "180"}}, {"wetting.theta_a_deg", "180", "(0, 180)"});
  expectSceneError({{"wetting.closure", "eq12"}}, {"wetting.angle_law", "hysteresis", "closure: line_force"});
  expectSceneError({{"wetting.closure", "young"}}, {"wetting.closure", "young", "eq12, line_force"});
  expectSceneError({{"bodies.0.wall", "left"}}, {"bodies.0.wall", "left", "not a wall"});
  expectSceneError({{"bodies.0.theta_deg", "0"}}, {"bodies.0.theta_deg", "(0, 180)"});
  expectSceneError({{"bodies.0.area", "2"}}, {"bodies.0.area", "high", "domain"});
  expectSceneError({{"bodies.0.at", "3"}}, {"bodies.0.at", "3"});
  expectSceneError({{"wetting.pinning_stiffness", "-1"}}, {"wetting.pinning_stiffness", "-1"});
}

}  // namespace
