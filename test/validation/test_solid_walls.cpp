// Solid bodies against the domain's own walls: the same drop on a tilted solid
// plate and on the domain floor, at 0.5/30 so that it fits in CI; the study is
// bench/tilted_wall.sh (bench/RESULTS.md, walls of any shape).
#include <gtest/gtest.h>

#include <cmath>

#include "../core/TestUtil.hpp"
#include "droplet_sph/core/CapGeometry.hpp"

using namespace droplet_sph;

namespace {

struct PlateRun {
  std::map<std::string, double> m;
  double area = 0;  // the liquid's (a full drop: no images)
};

PlateRun run(const std::string& file, const Overrides& o) {
  const Scene scene = loadSceneFile(test::sourcePath(file), o);
  std::vector<Diagnostics> history;
  PlateRun r;
  r.m = test::runCaseMetrics(scene, nullptr, &history);  // throws BlowUpError on NaN / escape
  r.area = history.front().liquidArea;
  for (const Diagnostics& d : history) EXPECT_EQ(d.wallPenetrations, 0u) << file << " at t = " << d.time;
  EXPECT_EQ(history.back().wallReflections, 0u) << file;  // none mirrored back (a running count)
  EXPECT_EQ(history.back().contactLines, 2) << file;  // still one drop on the wall
  std::cout << file << ": angle fit " << r.m.at("contact_angle_fit_deg") << ", base " << r.m.at("contact_angle_base_deg")
            << ", D/D0 " << r.m.at("spread_factor") << " (exact " << r.m.at("spread_factor_exact") << ")\n";
  return r;
}

}  // namespace

TEST(SolidWalls, DropOnAPlateTiltedBy30EqualsTheFloorCase) {
  // config/scenes/tilted_wall.yaml (a solid slab turned by 30 degrees, the relax60 drop as a
  // 90-degree cap on it relaxing to theta_D = 60, no gravity) against tilted_wall_floor.yaml
  // (the same on the domain floor), both to t = 4.4. Measured (2026-12-17, commit 0791db1:
  // wall layers through convex corners at the offset lines' meeting point): floor 60.47
  // degrees, D/D0 1.3802; tilted 59.48, 1.3851 (-0.99 degree, +0.36%); the goal is
  // 0.5 degree and 0.5% at t = 10 (met there, bench/tilted_wall.sh: -0.08, -0.16%). Tolerances 1.5 degrees and 1%: the
  // measured gap with room for the thread count's round-off; without the dx/2 rule the
  // plate came out 2.4 degrees and 2.5% off even untilted.
  const Overrides o{{"resolution.dx", "0.5/30"}};
  const PlateRun floor = run("config/scenes/tilted_wall_floor.yaml", o);
  Overrides tilted = o;
  tilted.push_back({"bodies.0.rotate_deg", "30"});
  const PlateRun plate = run("config/scenes/tilted_wall.yaml", tilted);
  EXPECT_NEAR(plate.m.at("contact_angle_fit_deg"), floor.m.at("contact_angle_fit_deg"), 1.5);
  EXPECT_NEAR(plate.m.at("spread_factor") / floor.m.at("spread_factor"), 1.0, 0.01);
  // The two drops hold the same liquid to 2% (the slab's dx/2 rule moves sites, loses none).
  EXPECT_NEAR(plate.area / floor.area, 1.0, 0.02);
  // Both near the exact cap of 60 degrees: within the closure's stated 3 degrees.
  EXPECT_NEAR(plate.m.at("contact_angle_fit_deg"), 60.0, 3.0);
}

TEST(SolidWalls, DropInA60DegreeWedgeTakesTheExactShape) {
  // config/scenes/wedge.yaml (the relax60 drop as the exact 90-degree drop in a 60-degree V
  // notch of a solid polygon, relaxing to theta_D, no gravity) at 0.5/20 to t = 4 against the
  // exact shape of its own area (exactWedgeCap): at 30 degrees a concave meniscus, at 120 a
  // drop. Measured (2026-12-17, commit 0791db1): 30: wetted -0.61%, height -1.35%, pressure
  // jump -1.929 against -1.886 (+2.3%); 120: wetted +0.75%, height -0.55%, jump 4.452
  // against 4.459 (-0.1%).
  // Tolerances: the wetted length 2% (the goal set for the cylinder), the height
  // 2.5% and the jump 5% (the coarse resolution's measured error with room for the thread
  // count's round-off). The jump's sign checks that the meniscus is read as one (the liquid
  // outside its fitted circle); the study at 0.5/30 is bench/wedge.sh.
  for (const char* deg : {"30", "120"}) {
    const PlateRun r = run("config/scenes/wedge.yaml", {{"resolution.dx", "0.5/20"}, {"wetting.theta_deg", deg}, {"time.end", "4"}});
    EXPECT_NEAR(r.m.at("spread_factor") / r.m.at("spread_factor_exact"), 1.0, 0.02) << deg;
    EXPECT_NEAR(r.m.at("drop_height") / r.m.at("drop_height_exact"), 1.0, 0.025) << deg;
    EXPECT_NEAR(r.m.at("pressure_jump") / r.m.at("pressure_jump_exact"), 1.0, 0.05) << deg;
    EXPECT_EQ(r.m.at("pressure_jump_exact") < 0, std::string(deg) == "30") << deg;
    // The angle the wetted length means (the circle fit fails at 30 here, on a short piece of
    // arc, and reports no angle): with the base read on the wall (2026-12-20) 28.40 / 122.52
    // (wetted +0.77% / -0.92%); read in the first layer it was 32.86 at 30, short by the
    // layer's dx cot(theta). 0.6% of wetted length is 1.3 degrees at 30, so 3.5 degrees holds
    // the measured miss and stays well inside the 2% bound's 4.3.
    EXPECT_NEAR(r.m.at("contact_angle_base_deg"), std::stod(deg), 3.5) << deg;
  }
}

TEST(SolidWalls, ABodysOwnHysteresisPairSetsItsLines) {
  // The 30-degree tilted plate of the first test with angle_law hysteresis: the scene's pair
  // [85, 95] holds a 90-degree cap (measured 90.62 at t = 4.4), the slab's own pair
  // theta_r 40 / theta_a 70 lets it advance to theta_a. Measured (2026-12-17, 0.5/30, t = 4.4):
  // 69.23 degrees, D/D0 1.2482 (the same cap on the domain floor, cap_hysteresis.yaml: 70.6).
  // Tolerance 1.5 degrees about 70: the advancing line stops within the floor case's 0.6 with
  // room; the scene's window lies 15 degrees off.
  const PlateRun r = run("config/scenes/tilted_wall.yaml",
                         {{"resolution.dx", "0.5/30"}, {"bodies.0.rotate_deg", "30"}, {"wetting.angle_law", "hysteresis"},
                          {"wetting.theta_a_deg", "95"}, {"wetting.theta_r_deg", "85"}, {"bodies.0.theta_a_deg", "70"},
                          {"bodies.0.theta_r_deg", "40"}});
  EXPECT_NEAR(r.m.at("contact_angle_fit_deg"), 70.0, 1.5);
}
