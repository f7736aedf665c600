// gas: none, the free-surface liquid, against the exact references the two-phase cases meet
// (bench/RESULTS.md, "Free-surface liquid": the same cases side by side with two phases).
#include <gtest/gtest.h>

#include <cmath>

#include "../core/TestUtil.hpp"

using namespace droplet_sph;

namespace {

Scene scene(const std::string& file, Overrides o) {
  o.insert(o.begin(), {"gas", "none"});
  return loadSceneFile(test::sourcePath("config/scenes/" + file), o);
}

TEST(FreeSurface, LaplaceJumpWithoutTheGas) {
  Solver* s = nullptr;
  auto m = test::runCaseMetrics(scene("laplace.yaml", {{"time.end", "1.0"}}), &s);
  const double err = m["pressure_jump"] / m["pressure_jump_exact"] - 1;
  std::cout << "free-surface laplace dx 1/40: jump " << m["pressure_jump"] << " (error " << err << "), spurious Ca "
            << m["spurious_capillary_number"] << ", " << s->particles().nFluid << " particles\n";
  EXPECT_EQ(s->particles().nFluid, 316u);  // the drop's only (two phases: 1600)
  // Measured +0.8% (two phases: +0.3%); 3% leaves room for the curvature's depth bias
  // (kappa from the outer two rows, ~1 dx inside the surface: +dx/R = +4% at worst).
  EXPECT_LT(std::abs(err), 0.03);
  // Measured 0.006, ten times the two phases' (no gas damps the surface's noise): 0.02.
  EXPECT_LT(m["spurious_capillary_number"], 0.02);
}

TEST(FreeSurface, OscillatingRodPeriodWithoutOuterFluid) {
  // The quarter rod (0.5/30, 98 particles) with nothing outside: the inviscid period
  // 2 pi / sqrt(6 alpha / (rho R^3)) = 0.2083, with viscous damping 0.2121. Measured 0.2174
  // (+2.5%; two phases: +4.4% against theirs); 6% is the two-phase test's bound. The damping
  // is not asserted: measured 0.4 against 5.7 (bench/RESULTS.md: a miss).
  auto m = test::runCaseMetrics(scene("rod.yaml", {}));
  std::cout << "free-surface rod: period " << m["period"] << " (theory " << m["period_irrotational_theory"]
            << "), damping " << m["damping_rate"] << " (theory " << m["damping_rate_irrotational_theory"] << ")\n";
  EXPECT_NEAR(m["period_exact"], 2 * kPi / std::sqrt(6 / std::pow(0.1875, 3)), 1e-9);
  EXPECT_NEAR(m["period"] / m["period_irrotational_theory"], 1.0, 0.06);
}

// No wetting case at rest: the free-surface drop on a wall does not come to rest with either
// closure (relax60 at 0.5/30: the liquid's kinetic energy stays at 1e-4 to 1e-3 from t = 5 to
// 16, the fit angle wanders 57-76 degrees; two phases reach 1e-8), so an angle at a fixed end
// time would be one of its speed. bench/RESULTS.md has the numbers.

TEST(FreeSurface, WaterImpactFinishesWithAWiderKernel) {
  // The 90-degree water impact (776 particles, 100 across) blows up at h = dx (0.49 ms
  // without surface tension too: the lattice's columns meet at the impact point and pair up
  // under tension). With h = 1.3 dx (quintic, support 3.9 dx) it reaches the end and spreads
  // past eq. 15's lower branch. Its maximum is not a measurement to compare: re-sorting every
  // 50, 100 or 200 steps (round-off only) gives max D/D0 4.33, 3.28 and 3.31 (before walls
  // were impermeable 3.85, 2.73 and 3.51; two phases, h = dx: 2.87), so only that it spreads
  // is asserted (bench/RESULTS.md, free-surface liquid).
  auto m = test::runCaseMetrics(scene("impact_water.yaml", {{"resolution.h_over_dx", "1.3"}}));
  std::cout << "free-surface water impact, h = 1.3 dx: max D/D0 " << m["max_spread_factor"] << " at t = "
            << m["time_of_max_spread"] << " (eq. 15 " << m["max_spread_factor_eq15_thin_film"] << " - "
            << m["max_spread_factor_eq15_thick_film"] << ")\n";
  EXPECT_GT(m["max_spread_factor"], m["max_spread_factor_eq15_thin_film"]);
}

}  // namespace
