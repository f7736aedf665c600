// The line-force closure over the angle range and the hysteresis laws (issue: the contact
// angle over the whole range), at 0.5/30 so that they fit in CI; the full sweep is
// bench/angle_range.sh (bench/RESULTS.md, contact-angle range). References: the exact caps of
// method.md 7 (Analysis exactCap) for the drop's own simulated area.
#include <gtest/gtest.h>

#include <cmath>

#include "../core/TestUtil.hpp"
#include "droplet_sph/core/CapGeometry.hpp"

using namespace droplet_sph;

namespace {

constexpr double kDeg = kPi / 180.0;

struct AngleRun {
  std::map<std::string, double> m;
  std::vector<Diagnostics> history;
  double area = 0;  // the mirrored liquid area
};

AngleRun run(const std::string& file, const Overrides& o) {
  const Scene scene = loadSceneFile(test::sourcePath(file), o);
  AngleRun r;
  r.m = test::runCaseMetrics(scene, nullptr, &r.history);  // throws BlowUpError on NaN / escape
  r.area = 2.0 * r.history.front().liquidArea;
  EXPECT_EQ(r.history.back().wallReflections, 0u);  // none mirrored back from the wall (a running count)
  for (const Diagnostics& d : r.history) {
    EXPECT_EQ(d.wallPenetrations, 0u) << d.time;
    EXPECT_TRUE(std::isfinite(d.kineticEnergyLiquid)) << d.time;
  }
  std::cout << file << ": angle fit " << r.m.at("contact_angle_fit_deg") << ", D/D0 " << r.m.at("spread_factor") << "\n";
  return r;
}

// D/D0 of the exact cap of the run's area at theta (D0 = 0.5, the relax60 drop).
double exactSpread(const AngleRun& r, double thetaDeg) { return exactCap(r.area, thetaDeg * kDeg).wetted / 0.5; }

TEST(ContactAngle, LineForceHolds150ThatEq12Cannot) {
  // The relax60 half drop switched from 90 to theta_D = 150 (theta175.yaml at 0.5/30, run to
  // t = 10: at t = 4.4 the angle still rises). Eq. 12 stalls at 134 there (bench/RESULTS.md);
  // the line force (commit of 2026-12-16, walls' own stress band): 148.3 degrees, D/D0 +14%
  // (the base is 11 particles wide at 0.5/30 and comes out about one particle wide); with
  // Lafaurie's tensor (2026-12-20) 148.1, +12.9% read in the first layer, about -3% with the
  // base on the wall (the first layer's is dx |cot 150| = 1.7 dx longer).
  // Tolerances 3 degrees (the closure's stated range) and 20%.
  const AngleRun r = run("config/scenes/hard/theta175.yaml", {{"resolution.dx", "0.5/30"}, {"wetting.theta_deg", "150"},
                                                              {"wetting.closure", "line_force"}, {"time.end", "10"}});
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 150.0, 3.0);
  EXPECT_NEAR(r.m.at("spread_factor") / exactSpread(r, 150), 1.0, 0.20);
}

TEST(ContactAngle, LineForceReaches30FromA45DegreeCap) {
  // The relax60 drop's area as a 45-degree cap (cap_small_angle.yaml at 0.5/30, t = 12)
  // relaxing to theta_D = 30. The first line-force closure (walls' stress pairs cut to their
  // normal part) stalled at 37-39 degrees here, with a one-particle film running ahead;
  // with the Hu-Adams tensor: 31.77 degrees, D/D0 -2.8% (0.5/45: 31.01, -0.4%; bench/RESULTS.md);
  // with Lafaurie's tensor (the default since 2026-12-20): 32.84 degrees, D/D0 -5.8% read in the
  // first layer, about -3.7% on the wall, the film 8 particles thick. Tolerances 3 degrees (the
  // closure's stated range) and 7% (the first layer's miss with room; eq. 12 stalls at 39.6
  // here, -15%).
  const AngleRun r = run("config/scenes/hard/cap_small_angle.yaml", {{"resolution.dx", "0.5/30"},
                                                                     {"wetting.closure", "line_force"},
                                                                     {"wetting.theta_deg", "30"},
                                                                     {"bodies.0.theta_deg", "45"}});
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 30.0, 3.0);
  EXPECT_NEAR(r.m.at("spread_factor") / exactSpread(r, 30), 1.0, 0.07);
}

TEST(ContactAngle, HysteresisAdvancesToThetaAAndStops) {
  // A 90-degree cap with theta_a = 70, theta_r = 40 (cap_hysteresis.yaml at 0.5/30, t = 4):
  // spreads at theta_a and stays there. Measured 68.9 degrees, D/D0 +2.9% of the 70-degree cap
  // with the Hu-Adams tensor; 70.5, -0.8% with Lafaurie's (the default since 2026-12-20), about
  // +0.1% with the base on the wall.
  // Tolerances 2.5 degrees and 5%; and the last 40% of the run moves the base by < 0.5 dx.
  const AngleRun r = run("config/scenes/cap_hysteresis.yaml", {{"resolution.dx", "0.5/30"}});
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 70.0, 2.5);
  EXPECT_NEAR(r.m.at("spread_factor") / exactSpread(r, 70), 1.0, 0.05);
  double lo = 1e9, hi = -1e9;
  for (const Diagnostics& d : r.history)
    if (d.time >= 2.4) lo = std::min(lo, d.spreadRadius), hi = std::max(hi, d.spreadRadius);
  EXPECT_LT(hi - lo, 0.5 * 0.5 / 30);
}

TEST(ContactAngle, HysteresisPinsACapInsideTheWindow) {
  // A 50-degree cap inside [40, 100]. The nearest wrong behaviour, a static law at the window's
  // middle force (cos theta = (cos 40 + cos 100) / 2: 72.8 degrees), would take the cap to 72.8
  // and its base in by 5.3 dx at 0.5/30. Measured: the base moves 1.4 dx in the first transient
  // (the lattice cap settling, the anchors' holding force building up: pinning_stiffness) and the
  // circle fit reads 55.7, then the line holds. Tolerances: the base within 2.5 dx of its start
  // and the angle within 8 degrees of 50, both under half of the static law's move.
  const AngleRun r = run("config/scenes/cap_hysteresis.yaml", {{"resolution.dx", "0.5/30"}, {"bodies.0.theta_deg", "50"},
                                                          {"wetting.theta_a_deg", "100"}, {"wetting.theta_r_deg", "40"}});
  const double start = r.history.front().spreadRadius;
  double drift = 0;
  for (const Diagnostics& d : r.history) drift = std::max(drift, std::abs(d.spreadRadius - start));
  EXPECT_LT(drift, 2.5 * 0.5 / 30);
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 50.0, 8.0);
  // Held, not still moving: the last second moves the base by less than 0.5 dx.
  double lo = 1e9, hi = -1e9;
  for (const Diagnostics& d : r.history)
    if (d.time >= 3.0) lo = std::min(lo, d.spreadRadius), hi = std::max(hi, d.spreadRadius);
  EXPECT_LT(hi - lo, 0.5 * 0.5 / 30);
}

}  // namespace
