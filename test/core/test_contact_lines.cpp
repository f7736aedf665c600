// The wetted base along a wall from its contact lines (Wetting.hpp: baseExtent).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "TestUtil.hpp"
#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/CapGeometry.hpp"
#include "droplet_sph/core/Diagnostics.hpp"
#include "droplet_sph/core/Solver.hpp"
#include "droplet_sph/core/Wetting.hpp"

using namespace droplet_sph;

namespace {

Scene box(BoundaryType left) {
  Scene s;
  s.xmin = 0, s.xmax = 1, s.ymin = 0, s.ymax = 1;
  s.boundary = {left, BoundaryType::FreeSlip, BoundaryType::NoSlip, BoundaryType::FreeSlip};
  return s;
}

// A line on the bottom wall (index of kBottom among the walls) at s, gas toward +s or -s.
ContactLine line(int wall, double s, bool gasUp) {
  ContactLine cl;
  cl.wall = wall, cl.s = s, cl.point = Vec2(s, 0);
  cl.towardGas = gasUp ? Vec2::UnitX() : Vec2(-Vec2::UnitX());
  return cl;
}

int bottomIndex(const std::vector<Wall>& walls) {
  for (size_t k = 0; k < walls.size(); ++k)
    if (walls[k].side == kBottom) return static_cast<int>(k);
  return -1;
}

}  // namespace

TEST(ContactLines, HalfDropMirrorsAtTheSymmetryPlane) {
  const Scene s = box(BoundaryType::Symmetry);
  const auto walls = sceneWalls(s);
  const int b = bottomIndex(walls);
  double lo = 0, hi = 0;
  ASSERT_TRUE(baseExtent(s, walls, b, {line(b, 0.3, true)}, lo, hi));
  EXPECT_DOUBLE_EQ(lo, -0.3);
  EXPECT_DOUBLE_EQ(hi, 0.3);
  // With its ghost image's line too (a base within a kernel support of the plane).
  ASSERT_TRUE(baseExtent(s, walls, b, {line(b, -0.05, false), line(b, 0.05, true)}, lo, hi));
  EXPECT_DOUBLE_EQ(lo, -0.05);
  EXPECT_DOUBLE_EQ(hi, 0.05);
  // The ghost image's line alone is no base (it would open a segment to the far wall).
  EXPECT_FALSE(baseExtent(s, walls, b, {line(b, -0.05, false)}, lo, hi));
}

TEST(ContactLines, FragmentsDoNotCountAndAFullDropHasTwoLines) {
  const Scene s = box(BoundaryType::FreeSlip);
  const auto walls = sceneWalls(s);
  const int b = bottomIndex(walls);
  double lo = 0, hi = 0;
  // A full drop from 0.2 to 0.6 and a fragment thrown off to 0.8-0.83.
  ASSERT_TRUE(baseExtent(s, walls, b,
                         {line(b, 0.2, false), line(b, 0.6, true), line(b, 0.8, false), line(b, 0.83, true)}, lo, hi));
  EXPECT_DOUBLE_EQ(lo, 0.2);
  EXPECT_DOUBLE_EQ(hi, 0.6);
  // Liquid reaching the left wall (no symmetry): the segment ends at the wall.
  ASSERT_TRUE(baseExtent(s, walls, b, {line(b, 0.4, true)}, lo, hi));
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 0.4);
  // No line on that wall: no base.
  EXPECT_FALSE(baseExtent(s, walls, b, {}, lo, hi));
}

// The note on angles outside the measured range (bench/angle_range.sh): its edges are
// inclusive, it names the value, and it is silent for the other models and inside the range.
TEST(ContactLines, AngleRangeNoteOnlyOutsideTheReachedRange) {
  WettingProps w;
  w.model = WettingProps::Model::Corrected;
  for (double theta : {kReachedThetaMinDeg, 60.0, 90.0, 120.0, kReachedThetaMaxDeg}) {
    w.thetaDeg = theta;
    EXPECT_EQ(angleRangeNote(w), "") << theta;
  }
  w.thetaDeg = 15.0;
  const std::string low = angleRangeNote(w);
  EXPECT_NE(low.find("theta_D = 15 degrees is outside [45, 135]"), std::string::npos) << low;
  EXPECT_NE(low.find("40-45"), std::string::npos) << low;
  EXPECT_EQ(low.find("measured with"), std::string::npos) << low;  // the defaults are the measured set-up
  w.thetaDeg = 175.0;
  EXPECT_NE(angleRangeNote(w).find("120-135"), std::string::npos);
  w.law = WettingProps::AngleLaw::Kistler;  // the law's theta_e counts, not the start value
  w.thetaEDeg = 95.0;
  EXPECT_EQ(angleRangeNote(w), "");
  w.thetaEDeg = 160.0;
  EXPECT_NE(angleRangeNote(w).find("theta_e = 160"), std::string::npos);
  w.law = WettingProps::AngleLaw::Static;  // band scaling moves the low end to 30
  w.bandScaling = true;
  w.thetaDeg = 30.0;
  EXPECT_EQ(angleRangeNote(w), "");
  w.thetaDeg = 20.0;
  EXPECT_NE(angleRangeNote(w).find("outside [30, 135], the range the corrected model with band scaling"),
            std::string::npos) << angleRangeNote(w);
  w.thetaDeg = 150.0;
  EXPECT_NE(angleRangeNote(w).find("overshoot"), std::string::npos);
  w.wallStress = WettingProps::WallStress::Colour;  // not the measured configuration: said so
  EXPECT_NE(angleRangeNote(w).find("measured with the default"), std::string::npos);
  w.model = WettingProps::Model::ThreePhase;
  EXPECT_EQ(angleRangeNote(w), "");
}

// The base is measured on the wall, not in the first layer. A lattice cap (cap_static at t = 0,
// dx = 0.5/45, Wendland C4 at h = 2.4 dx, a whole drop) at 30 and 150 degrees, where the first
// layer's crossing, dx / 2 above the wall, lies (dx / 2) |cot theta| = 0.87 dx from the wall's
// at each line: over eight sub-dx offsets of the cap along the wall (which average out the
// lattice's +-dx / 2 quantisation of each line) the first layer's base D misses the exact cap's
// by 2 (dx / 2) cot theta = +-1.73 dx in the mean, and the base on the wall must not: its mean
// error is held below 0.35 dx, a fifth of that bias. (At t = 0 no line speed is known, so each
// foot is the layer's z cot theta along the staircase's local angle, a few degrees off: 0.05 dx
// of foot per degree at 30. The arc's foot of a line at rest is checked by
// validation.Wetting.CapBaseErrorFallsAtEachRefinement.)
TEST(ContactLines, BaseIsOnTheWallNotInTheFirstLayer) {
  const double dx = 0.5 / 45;
  for (const double deg : {30.0, 150.0}) {
    double layerErr = 0.0, wallErr = 0.0;
    const int offsets = 8;
    for (int k = 0; k < offsets; ++k) {
      const double at = 0.02 + k * dx / offsets;
      const Scene scene = loadSceneFile(
          test::sourcePath("config/scenes/cap_static.yaml"),
          {{"resolution.dx", "0.5/45"}, {"domain.xmin", "-0.8"}, {"domain.xmax", "0.8"},
           {"boundaries.left", "free_slip"}, {"bodies.0.at", std::to_string(at)},
           {"bodies.0.theta_deg", std::to_string(deg)}});
      const Solver solver(scene);
      const Diagnostics d = measure(solver);
      const ParticleSet& ps = solver.particles();
      double area = 0.0;
      for (size_t i = 0; i < ps.nFluid; ++i) area += ps.phase[i] == kLiquid ? scene.dx * scene.dx : 0.0;
      const double exact = exactCap(area, deg * kPi / 180.0).wetted;
      const auto walls = sceneWalls(scene);
      const std::vector<ContactLine> lines = findContactLines(ps, scene, walls, nullptr);
      double lo = 0, hi = 0;
      ASSERT_TRUE(baseExtent(scene, walls, d.wettedWall, lines, lo, hi)) << deg;
      layerErr += (hi - lo - exact) / offsets;
      wallErr += (2 * d.spreadRadius - exact) / offsets;
    }
    const double bias = dx / std::tan(deg * kPi / 180.0);
    std::cout << deg << " degrees: base error in the first layer " << layerErr / dx << " dx, on the wall " << wallErr / dx
              << " dx\n";
    EXPECT_NEAR(layerErr, -bias, 0.35 * dx) << deg;  // the first layer's base: the bias is there
    EXPECT_NEAR(wallErr, 0.0, 0.35 * dx) << deg;
  }
}

// Above 90 degrees the feet point inward: on a base shorter than both together they must not
// cross and open a segment to the domain's ends. A 170-degree lattice cap (exact base 4.5 dx)
// has a first layer 8 dx wide and a staircase whose local angle reads up to 180, so each foot
// is the clamp's (dx / 2) cot 175 = -5.7 dx. The base on the wall is then at least zero and at
// most the first layer's, never the domain's width (1.6 here).
TEST(ContactLines, FeetOfAShortBaseDoNotCross) {
  const Scene scene = loadSceneFile(
      test::sourcePath("config/scenes/cap_static.yaml"),
      {{"resolution.dx", "0.5/45"}, {"domain.xmin", "-0.8"}, {"domain.xmax", "0.8"}, {"boundaries.left", "free_slip"},
       {"bodies.0.at", "0.0"}, {"bodies.0.area", "0.065"}, {"bodies.0.theta_deg", "170"}});
  const Solver solver(scene);
  const Diagnostics d = measure(solver);
  ASSERT_GE(d.wettedWall, 0);
  const auto walls = sceneWalls(scene);
  double lo = 0, hi = 0;
  ASSERT_TRUE(baseExtent(scene, walls, d.wettedWall, findContactLines(solver.particles(), scene, walls, nullptr), lo, hi));
  ASSERT_TRUE(std::isfinite(d.spreadRadius));
  EXPECT_GE(d.spreadRadius, 0.0);
  EXPECT_LE(2 * d.spreadRadius, hi - lo + 1e-12);
  EXPECT_LT(2 * d.spreadRadius, 0.1);
}

// A fragment is not a drop. On the first layer of a lattice cap (cap_static, 0.5/45, Wendland
// C4 at h = 2.4 dx: a kernel support of 4.8 dx), gas sites beyond a contact line are left as
// gaps and the next ones made liquid, in runs given outward from the line as (gap, run) site
// counts. A run of 2 dx, 2 dx from the drop, is a fragment of the drop's run: no lines of its
// own, and the drop's line where it was - and so is a second run beyond a longer first one.
// The same run 6 dx away (a gap longer than a support), or a run of 6 dx (longer than a
// support), is liquid of its own: two more lines, at its ends. A full drop with the same
// fragment on both sides keeps its two lines where they were (the rule reads both sides
// alike). Without the rule the first case has three lines too.
TEST(ContactLines, AFragmentBesideTheDropHasNoLinesOfItsOwn) {
  using Runs = std::vector<std::pair<int, int>>;
  auto lines = [](const Overrides& o, const Runs& runs, std::vector<ContactLine>* drop) {
    Overrides all{{"resolution.dx", "0.5/45"}, {"bodies.0.theta_deg", "60"}};
    all.insert(all.end(), o.begin(), o.end());
    const Scene scene = loadSceneFile(test::sourcePath("config/scenes/cap_static.yaml"), all);
    const Solver solver(scene);
    const auto walls = sceneWalls(scene);
    *drop = findContactLines(solver.particles(), scene, walls, nullptr);
    ParticleSet ps = solver.particles();
    for (const ContactLine& cl : *drop) {  // outward from each line, toward its gas
      std::vector<std::pair<double, size_t>> beyond;  // first-layer gas sites past the line
      for (size_t i = 0; i < ps.nFluid; ++i) {
        const double d = (ps.r[i] - cl.point).dot(cl.towardGas);
        if (ps.phase[i] == kGas && ps.r[i].y() < scene.dx && d > 0.0) beyond.push_back({d, i});
      }
      std::sort(beyond.begin(), beyond.end());
      int k = 0;
      for (const auto& [gap, run] : runs) {
        k += gap;
        for (int j = 0; j < run; ++j) ps.phase[beyond.at(k++).second] = kLiquid;
      }
    }
    return findContactLines(ps, scene, walls, nullptr);
  };
  std::vector<ContactLine> drop;
  const std::vector<ContactLine> fragment = lines({}, {{2, 2}}, &drop);
  ASSERT_EQ(drop.size(), 1u);
  ASSERT_EQ(fragment.size(), 1u);
  EXPECT_EQ(fragment[0].point, drop[0].point);
  const std::vector<ContactLine> chain = lines({}, {{2, 3}, {2, 2}}, &drop);
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_EQ(chain[0].point, drop[0].point);
  EXPECT_EQ(lines({}, {{6, 2}}, &drop).size(), 3u);
  EXPECT_EQ(lines({}, {{2, 6}}, &drop).size(), 3u);
  const std::vector<ContactLine> both = lines(
      {{"domain.xmin", "-0.8"}, {"domain.xmax", "0.8"}, {"boundaries.left", "free_slip"}}, {{2, 2}}, &drop);
  ASSERT_EQ(drop.size(), 2u);
  ASSERT_EQ(both.size(), 2u);
  for (size_t l = 0; l < 2; ++l) EXPECT_EQ(both[l].point, drop[l].point) << l;
}
