// Surface tension (Hu-Adams stress tensor, paper eqs. 9-10) on the static drop (Laplace),
// a flat interface, the oscillating drop (paper 4.1) and momentum conservation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../core/TestUtil.hpp"

using namespace droplet_sph;

namespace {

Scene scene(const std::string& file, const Overrides& o = {}) {
  return loadSceneFile(test::sourcePath("config/scenes/" + file), o);
}

TEST(SurfaceTension, LaplaceJumpDensityRatio1) {
  Solver* s = nullptr;
  auto m = test::runCaseMetrics(scene("laplace.yaml", {{"time.end", "1.5"}}), &s);
  const double err = m["pressure_jump"] / m["pressure_jump_exact"] - 1;
  std::cout << "laplace ratio 1 dx 1/40: jump " << m["pressure_jump"] << " (error " << err
            << "), spurious Ca " << m["spurious_capillary_number"] << ", interface particles "
            << m["interface_particles"] << " of " << s->particles().nFluid << "\n";
  EXPECT_DOUBLE_EQ(m["pressure_jump_exact"], 4.0);
  EXPECT_LT(std::abs(err), 0.05);                     // goal: within 5% at ratio 1
  EXPECT_LT(m["spurious_capillary_number"], 1e-3);    // goal: below 1e-3 after settling
  EXPECT_LT(m["interface_particles"], 0.3 * s->particles().nFluid);  // the rest skip the work
}

TEST(SurfaceTension, LaplaceJumpDensityRatio1000) {
  auto m = test::runCaseMetrics(scene("laplace1000.yaml", {{"time.end", "0.7"}}));
  const double err = m["pressure_jump"] / m["pressure_jump_exact"] - 1;
  std::cout << "laplace ratio 1000 dx 1/40: jump " << m["pressure_jump"] << " (error " << err
            << "), spurious Ca (all) " << m["spurious_capillary_number"] << ", (liquid) "
            << m["spurious_capillary_number_liquid"] << "\n";
  EXPECT_LT(std::abs(err), 0.10);  // goal: within 10% at ratio 1000
}

TEST(SurfaceTension, LaplaceErrorFallsAtEachRefinement) {
  // The static drop R = 0.25 at 5, 10 and 20 particles per radius (dx 1/20, 1/40, 1/80,
  // h = 1.3 dx) against alpha / R. Measured with Lafaurie's tensor (the default): +4.16, +1.02,
  // +0.12%; with the paper's (hu_adams) +3.96, +0.26, -1.41%, a sign change, which the sign
  // check below refuses. Each halving of dx must at least halve the error (first order; the
  // measured ratios are 0.25 and 0.12) with the error keeping its sign.
  double last = 0.0;
  for (const char* dx : {"1/20", "1/40", "1/80"}) {
    auto m = test::runCaseMetrics(scene("laplace.yaml", {{"resolution.dx", dx}, {"time.end", "1.5"}}));
    const double err = m["pressure_jump"] / m["pressure_jump_exact"] - 1;
    std::cout << "laplace dx " << dx << ": jump " << m["pressure_jump"] << " (error " << err << ")\n";
    if (last != 0.0) {
      EXPECT_GT(err * last, 0.0) << dx << ": the error changed sign";
      EXPECT_LT(std::abs(err), 0.5 * std::abs(last)) << dx;
    }
    last = err;
  }
}

TEST(SurfaceTension, FlatInterfaceFeelsNoForce) {
  // A liquid layer under gas, periodic in x, walls top and bottom, no gravity: the flat
  // interface must stay at rest with equal pressure on both sides. A spurious tangential or
  // net normal force would keep a flow going.
  const std::string yaml = R"(
name: flat_interface
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/25, h_over_dx: 1.3}
boundaries: {left: periodic, right: periodic, bottom: no_slip, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 0.1, c0: 20, background: 100}
  gas: {rho0: 1, mu: 0.1, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies: [{shape: box, phase: liquid, min: [0, 0], max: [0.5, 0.25]}]
surface_tension: {alpha: 1}
time: {dt: adaptive, end: 3}
)";
  // Lafaurie's tensor (the default) has no normal stress: the flat band needs no pressure dip
  // and nothing moves from the start (measured |v| 1e-13, round-off). The paper's tensor's
  // normal stress -alpha |gradC| / 2 makes an acoustic transient as the pressure adjusts to it
  // (measured 2.2e-3 -> 9.3e-6 and dp 2.0e-3): it must decay by more than 100x.
  // The curvature form: kappa fitted along a flat band is zero up to round-off, so no force.
  for (const char* tensor : {"lafaurie", "hu_adams", "curvature"}) {
    const bool curvature = std::string(tensor) == "curvature";
    Solver s(loadSceneText(yaml, {{curvature ? "surface_tension.form" : "surface_tension.tensor", tensor}}));
    ASSERT_GT(s.interfaceParticles(), 0u);  // the interface carries stress: not vacuous
    auto state = [&] {
      const ParticleSet& ps = s.particles();
      double vmax = 0, pl = 0, pg = 0, nl = 0, ng = 0;
      for (size_t i = 0; i < ps.nFluid; ++i) {
        vmax = std::max(vmax, ps.v[i].norm());
        if (ps.r[i].y() > 0.05 && ps.r[i].y() < 0.15) pl += ps.p[i], nl += 1;
        if (ps.r[i].y() > 0.35 && ps.r[i].y() < 0.45) pg += ps.p[i], ng += 1;
      }
      return std::pair<double, double>{vmax, pl / nl - pg / ng};
    };
    test::runTo(s, 0.5);
    const auto early = state();
    test::runTo(s, 3.0);
    const auto late = state();
    std::cout << "flat interface (" << tensor << "): max |v| " << early.first << " at t = 0.5, " << late.first
              << " at t = 3; p_liquid - p_gas " << late.second << "\n";
    // Bounds: |v| < 1e-4 (5e-5 of the capillary velocity sqrt(alpha/(rho L)) = 2), and the
    // pressure difference is < 0.005, 0.1% of a drop's Laplace jump alpha/R = 4 at this size;
    // with the paper's tensor the transient has also decayed by more than 100x.
    if (std::string(tensor) == "hu_adams") {
      EXPECT_LT(late.first, 0.01 * early.first);
    }
    EXPECT_LT(late.first, 1e-4) << tensor;
    EXPECT_LT(std::abs(late.second), 5e-3) << tensor;
  }
}

TEST(SurfaceTension, OscillatingRodPeriod) {
  auto m = test::runCaseMetrics(scene("rod.yaml", {{"time.end", "1.0"}}));
  std::cout << "rod 30x30: period " << m["period"] << " (semi-axis " << m["period_semi_axis"]
            << "), viscous theory " << m["period_viscous_theory"] << ", inviscid " << m["period_exact"]
            << ", paper 0.37; amplitude (centre of mass x) " << m["amplitude"] << ", semi-axis "
            << m["amplitude_semi_axis"] << "; damping " << m["damping_rate"] << " (theory "
            << m["damping_rate_theory"] << ")\n";
  EXPECT_NEAR(m["period_exact"], 0.2945, 1e-4);  // 2 pi / sqrt(6 alpha / (2 R^3))
  ASSERT_GE(m["oscillation_extrema"], 3);         // a full period was seen
  // Against the exact linear theory of two viscous fluids (DropModes.hpp dropModeExact: 0.3680
  // at mu 0.05; the irrotational estimate, 0.3482, leaves out the interface's boundary layer).
  // Measured 0.3635 (-1.2%); bench/rod_study.sh gives -0.6 to -5.5% over mu 0.01-0.05 and
  // N = 30-120, and the box's no-slip walls, which the theory does not have, lengthen it by
  // about 1%: 4% allowed. The damping rate: measured 6.57 against 5.52 (+19%; the box walls
  // and the particles' own dissipation add to it, 6.3-7.1 in the study): 30% allowed.
  EXPECT_LT(std::abs(m["period"] / m["period_viscous_theory"] - 1), 0.04);
  EXPECT_LT(std::abs(m["damping_rate"] / m["damping_rate_theory"] - 1), 0.30);
  EXPECT_GT(m["amplitude"], 0.004);  // the drop was really set oscillating (paper: 0.012)
}

TEST(SurfaceTension, OscillatingRodErrorsFallAtEachRefinement) {
  // rod_free.yaml (its exact normal mode 2 at t = 0.3, mu 0.01) at 0.5/20, 30, 45: the damped
  // cosine's period and damping rate against the exact theory for the lattice area's radius.
  // Measured +8.3, +3.6, +1.4% and -38.6, -20.8, -8.9% (bench/rod_convergence.sh, whose fit
  // is the same): each step must cut the error by 1.5x at least (an observed order of 1 at
  // the dx ratio 1.5; measured 2.1-2.3 in period and 1.5-2.1 in damping) with its sign kept.
  // Past 0.5/45 the damping's error changes sign near 0.5/65 and grows (docs/convergence.md):
  // this check holds the coarse end, where a change that slows convergence shows first.
  double lastPeriod = 0.0, lastDamping = 0.0;
  for (const char* dx : {"0.5/20", "0.5/30", "0.5/45"}) {
    auto m = test::runCaseMetrics(scene("rod_free.yaml", {{"resolution.dx", dx}}));
    const double ePeriod = m["period_fit"] / m["period_viscous_theory_lattice"] - 1;
    const double eDamping = m["damping_rate_fit"] / m["damping_rate_theory_lattice"] - 1;
    std::cout << "rod_free " << dx << ": period " << m["period_fit"] << " (error " << ePeriod << "), damping "
              << m["damping_rate_fit"] << " (error " << eDamping << ")\n";
    if (lastPeriod != 0.0) {
      EXPECT_GT(ePeriod * lastPeriod, 0.0) << dx << ": the period's error changed sign";
      EXPECT_GT(eDamping * lastDamping, 0.0) << dx << ": the damping's error changed sign";
      EXPECT_LT(std::abs(ePeriod), std::abs(lastPeriod) / 1.5) << dx;
      EXPECT_LT(std::abs(eDamping), std::abs(lastDamping) / 1.5) << dx;
    }
    lastPeriod = ePeriod, lastDamping = eDamping;
  }
}

// The same drop modelled whole (no symmetry planes, the whole 1 x 1 box)
// must oscillate like the quarter. Its centre of mass does not move, so the analysis reads the
// interface (the liquid's quadrupole moment); before, it reported the centre-of-mass noise
// (period 0.19, a negative damping rate).
TEST(SurfaceTension, OscillatingRodFullDropMatchesQuarter) {
  const auto quarter = test::runCaseMetrics(scene("rod.yaml", {{"time.end", "1.0"}}));
  const auto full = test::runCaseMetrics(
      scene("rod.yaml", {{"time.end", "1.0"},
                         {"domain.xmax", "1"},
                         {"domain.ymax", "1"},
                         {"boundaries.left", "no_slip"},
                         {"boundaries.bottom", "no_slip"},
                         {"bodies", "[{shape: circle, phase: liquid, center: [0.5, 0.5], radius: 0.1875}]"},
                         {"velocity_field.center", "[0.5, 0.5]"}}));
  std::cout << "rod quarter / full: period " << quarter.at("period") << " / " << full.at("period")
            << ", damping " << quarter.at("damping_rate") << " / " << full.at("damping_rate")
            << ", centre-of-mass amplitude " << quarter.at("amplitude") << " / " << full.at("amplitude") << "\n";
  ASSERT_GE(full.at("oscillation_extrema"), 3);
  // The mirror images of the quarter are the full drop (symmetry planes are exact mirrors;
  // measured 0.3635 both): 1% allows the no-slip vs mirror difference at the far walls only.
  EXPECT_NEAR(full.at("period") / quarter.at("period"), 1.0, 0.01);
  EXPECT_GT(full.at("damping_rate"), 0.0);
  EXPECT_NEAR(full.at("damping_rate") / quarter.at("damping_rate"), 1.0, 0.05);  // measured 6.32 both
  EXPECT_LT(std::abs(full.at("amplitude")), 1e-6);  // a full drop's centre stays put (momentum)
}

TEST(SurfaceTension, MomentumConservedToRoundOff) {
  Scene sc = scene("laplace.yaml", {{"resolution.dx", "1/24"}});
  Solver s(sc);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.3);
  s.setVelocity([&](const Vec2&, int) { return Vec2(n(rng), n(rng)); });
  const ParticleSet& ps = s.particles();
  double scale = 0;
  for (size_t i = 0; i < ps.nFluid; ++i) scale += ps.m[i] * ps.v[i].norm();
  const Vec2 p0 = measure(s).momentum;
  for (int k = 0; k < 300; ++k) s.step();
  EXPECT_GT(s.interfaceParticles(), 0u);
  EXPECT_LT((measure(s).momentum - p0).norm(), 1e-12 * scale);  // pair terms antisymmetric
}

}  // namespace
