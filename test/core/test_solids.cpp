// Solid bodies: scene keys and their errors, the wall particles the solver makes
// from a solid's surface, and contact lines found along it (arc length), a closed surface's
// base across s = 0 included.
#include <gtest/gtest.h>

#include <cmath>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/CapGeometry.hpp"
#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Solver.hpp"
#include "droplet_sph/core/Wetting.hpp"

using namespace droplet_sph;

namespace {

// A 1 x 1 box at dx = 0.025, a solid slab (0.6 x 0.2) in it, a 90-degree cap (R = 0.1784)
// standing on the middle of the slab's top face (s = 0.6 + 0.2 + 0.3).
const char* kSlab = R"(
name: slab
domain: {xmin: 0, xmax: 1, ymin: 0, ymax: 1}
resolution: {dx: 0.5/20, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: free_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, c0: 20, background: 100}
  gas: {rho0: 1, mu: 0.15, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: box, phase: solid, min: [0.2, 0.2], max: [0.8, 0.4]}
  - {shape: cap, phase: liquid, wall: bodies.0, at: 1.1, area: 0.05, theta_deg: 90}
surface_tension: {alpha: 1}
wetting: {model: corrected, closure: line_force, theta_deg: 60}
time: {dt: adaptive, end: 0.1}
output: {interval: 0.01, frame_interval: 0.05}
)";

// The slab scene with its first body's line replaced (when `body0` is given).
std::string slabWith(const std::string& body0) {
  std::string text = kSlab;
  const std::string old = "  - {shape: box, phase: solid, min: [0.2, 0.2], max: [0.8, 0.4]}";
  if (!body0.empty()) text.replace(text.find(old), old.size(), "  - " + body0);
  return text;
}

std::string loadError(const Overrides& sets, const std::string& body0 = "", const std::string& body1 = "") {
  std::string text = slabWith(body0);
  if (!body1.empty()) {
    const std::string old = "  - {shape: cap, phase: liquid, wall: bodies.0, at: 1.1, area: 0.05, theta_deg: 90}";
    text.replace(text.find(old), old.size(), "  - " + body1);
  }
  try {
    loadSceneText(text, sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Solids, KeysLoadAndBoxesTurnAboutAPoint) {
  const Scene s = loadSceneText(kSlab);
  ASSERT_EQ(s.solids.size(), 1u);
  EXPECT_EQ(s.solids[0].key, "bodies.0");
  EXPECT_TRUE(s.solids[0].noSlip);
  ASSERT_EQ(s.bodies.size(), 1u);  // the cap; the solid is not a fluid body
  EXPECT_NEAR(s.bodies[0].center.x(), 0.5, 1e-12);
  EXPECT_NEAR(s.bodies[0].center.y(), 0.4, 1e-12);
  // Turned by 30 degrees about the top face's middle: that point stays, the face's normal turns.
  const Scene t = loadSceneText(kSlab, {{"bodies.0.rotate_deg", "30"}, {"bodies.0.about", "[0.5, 0.4]"}});
  const SurfacePoint q = t.solids[0].surface.closest(Vec2(0.5, 0.4) + 0.05 * Vec2(-0.5, std::sqrt(0.75)));
  EXPECT_NEAR(q.distance, 0.05, 1e-12);
  EXPECT_NEAR(q.normal.x(), -0.5, 1e-12);
  EXPECT_NEAR(q.normal.y(), std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(t.bodies[0].wallNormal.x(), -0.5, 1e-12);  // the cap stands on the turned face
  EXPECT_FALSE(loadSceneText(kSlab, {{"bodies.0.wall", "free_slip"}}).solids[0].noSlip);
}

// Each bad input: a one-line SceneError naming the key and what is allowed.
TEST(Solids, BadInputIsRejectedWithOneLine) {
  struct Bad {
    const char* what;
    Overrides sets;
    std::vector<const char*> mustContain;
    std::string body0 = "", body1 = "";  // replacements of the two bodies' lines
  };
  const char* poly = "{shape: polygon, phase: solid, vertices: [[0.2, 0.2], [0.8, 0.2], [0.8, 0.4], [0.2, 0.4]]}";
  const std::vector<Bad> cases = {
      {"crossing edges", {}, {"bodies.0.vertices", "cross"},
       "{shape: polygon, phase: solid, vertices: [[0.2, 0.2], [0.8, 0.2], [0.3, 0.4], [0.7, 0.4]]}"},
      {"clockwise", {}, {"bodies.0.vertices", "counter-clockwise"},
       "{shape: polygon, phase: solid, vertices: [[0.2, 0.2], [0.2, 0.4], [0.8, 0.4], [0.8, 0.2]]}"},
      {"no vertices", {}, {"bodies.0.vertices", "required key is missing"}, "{shape: polygon, phase: solid}"},
      {"vertex not a point", {}, {"bodies.0.vertices.1", "two numbers"},
       "{shape: polygon, phase: solid, vertices: [[0.2, 0.2], [0.8], [0.8, 0.4]]}"},
      {"edge under dx", {}, {"bodies.0.vertices", "under dx"},
       "{shape: polygon, phase: solid, vertices: [[0.2, 0.2], [0.8, 0.2], [0.8, 0.4], [0.79, 0.4], [0.2, 0.4]]}"},
      {"outside the domain", {{"bodies.0.min", "[-0.1, 0.2]"}}, {"bodies.0", "inside the domain"}},
      {"near a periodic side", {{"boundaries.left", "periodic"}, {"boundaries.right", "periodic"}, {"bodies.0.min", "[0.05, 0.2]"}},
       {"bodies.0", "left side (periodic)", "kernel support"}},
      {"thinner than 2 dx", {{"bodies.0.max", "[0.8, 0.23]"}}, {"bodies.0.max", "2 dx"}},
      {"fluid body in the solid", {}, {"liquid body overlaps the solid bodies.0"}, poly,
       "{shape: circle, phase: liquid, center: [0.5, 0.45], radius: 0.1}"},
      {"cap on an unknown wall", {{"bodies.1.wall", "bodies.7"}}, {"bodies.1.wall", "bodies.0"}},
      {"cap base off the face", {{"bodies.1.at", "1.35"}}, {"bodies.1.at", "flat face"}},
      {"half a hysteresis pair", {{"wetting.angle_law", "hysteresis"}, {"wetting.theta_a_deg", "95"}, {"wetting.theta_r_deg", "85"},
                                   {"bodies.0.theta_a_deg", "70"}}, {"bodies.0.theta_r_deg", "together"}},
      {"hysteresis pair reversed", {{"wetting.angle_law", "hysteresis"}, {"wetting.theta_a_deg", "95"}, {"wetting.theta_r_deg", "85"},
                                    {"bodies.0.theta_a_deg", "40"}, {"bodies.0.theta_r_deg", "70"}}, {"bodies.0.theta_r_deg", "must not exceed"}},
      {"hysteresis pair with the static law", {{"bodies.0.theta_a_deg", "70"}, {"bodies.0.theta_r_deg", "40"}},
       {"bodies.0", "angle_law hysteresis"}},
      {"hysteresis pair and theta_deg", {{"wetting.angle_law", "hysteresis"}, {"wetting.theta_a_deg", "95"}, {"wetting.theta_r_deg", "85"},
                                         {"bodies.0.theta_a_deg", "70"}, {"bodies.0.theta_r_deg", "40"}, {"bodies.0.theta_deg", "50"}},
       {"bodies.0.theta_a_deg", "not both"}},
      {"cap on a convex corner", {{"bodies.1.at", "0"}}, {"bodies.1.at", "vertex 0", "convex corner"}},
      {"wedge cap longer than its faces", {{"bodies.1.at", "0"}, {"bodies.1.area", "0.5"}}, {"bodies.1.area", "longer than its faces"},
       "{shape: polygon, phase: solid, vertices: [[0.5, 0.3], [0.3, 0.6], [0.1, 0.6], [0.1, 0.1], [0.9, 0.1], [0.9, 0.6], [0.7, 0.6]]}"},
      {"cap coordinate off the surface", {{"bodies.1.at", "2"}}, {"bodies.1.at", "allowed range"}},
      {"solid cap", {{"bodies.1.phase", "solid"}}, {"bodies.1.shape", "circle, box, polygon or pillars row"}},
      {"fluid polygon", {{"bodies.0.phase", "liquid"}}, {"bodies.0.shape", "phase: solid"}, poly},
      {"bad wall type", {{"bodies.0.wall", "sticky"}}, {"bodies.0.wall", "no_slip"}},
  };
  for (const Bad& b : cases) {
    const std::string msg = loadError(b.sets, b.body0, b.body1);
    EXPECT_EQ(msg.find('\n'), std::string::npos) << b.what << ": " << msg;
    for (const char* part : b.mustContain) EXPECT_NE(msg.find(part), std::string::npos) << b.what << ": " << msg;
  }
}

// The solver's particles: no fluid inside the slab, its wall particles in surface-following
// layers (3 for the quintic kernel at h = dx), and the cap's two contact lines found on the
// slab's top face at the base ends, with the face's normal - also when the slab is turned.
TEST(Solids, SolverMakesWallsAndFindsLinesAlongTheSurface) {
  for (double turn : {0.0, 30.0}) {
    const Scene scene = loadSceneText(kSlab, {{"bodies.0.rotate_deg", std::to_string(turn)}, {"bodies.0.about", "[0.5, 0.4]"}});
    Solver solver(scene);
    const ParticleSet& ps = solver.particles();
    const SurfacePiece& slab = scene.solids[0].surface;
    for (size_t i = 0; i < ps.nFluid; ++i) ASSERT_GT(slab.distance(ps.r[i]), 0.0) << i;
    size_t inSlab = 0;
    for (size_t w = ps.wallBegin(); w < ps.ghostBegin(); ++w) {
      const double d = slab.distance(ps.r[w]);
      if (d >= 0) continue;
      ++inSlab;
      // Layer k at depth (k + 1/2) dx: within dx/4 of one of them, none deeper than 3 dx.
      const double k = -d / scene.dx - 0.5;
      EXPECT_NEAR(k, std::round(k), 0.25 + 1e-9) << turn;
      EXPECT_LT(-d, 3 * scene.dx) << turn;
    }
    // Layer k follows the rectangle at depth d = (k + 1/2) dx, perimeter 1.6 - 8 d: 60 + 52 + 44
    // particles at dx apart; a corner may take one more or less per layer.
    EXPECT_NEAR(double(inSlab), 156.0, 4.0) << turn;
    const auto walls = sceneWalls(scene);
    ASSERT_EQ(walls.size(), 5u);  // four sides, then the slab
    EXPECT_EQ(walls[4].side, -1);
    const std::vector<ContactLine> lines = findContactLines(ps, scene, walls);
    std::vector<const ContactLine*> onSlab;
    for (const ContactLine& cl : lines)
      if (cl.wall == 4) onSlab.push_back(&cl);
    ASSERT_EQ(onSlab.size(), 2u) << turn;
    const double R = scene.bodies[0].capRadius, t = turn * kPi / 180;
    for (const ContactLine* cl : onSlab) {
      // The base ends at s = 1.1 -+ R, to half a spacing of the lattice that cut the cap.
      EXPECT_NEAR(std::abs(cl->s - 1.1), R, 0.5 * scene.dx + 1e-9) << turn;
      EXPECT_NEAR(cl->wallNormal.x(), -std::sin(t), 1e-12);
      EXPECT_NEAR(cl->wallNormal.y(), std::cos(t), 1e-12);
      // The top face runs toward -x (counter-clockwise around the slab): past the middle
      // (s > 1.1) the gas lies toward +s.
      EXPECT_NEAR(cl->towardGas.dot(cl->wallTangent), cl->s > 1.1 ? 1.0 : -1.0, 1e-12) << "s = " << cl->s;
    }
    double lo = 0, hi = 0;
    ASSERT_TRUE(baseExtent(scene, walls, 4, lines, lo, hi));
    EXPECT_NEAR(0.5 * (hi - lo), R, 0.5 * scene.dx + 1e-9);
  }
}

// On a closed surface the wetted base may straddle s = 0: a cap over a circle's +x point.
TEST(Solids, BaseOnAClosedSurfaceWrapsAroundSEqualsZero) {
  Scene s;
  s.xmin = 0, s.xmax = 1, s.ymin = 0, s.ymax = 1;
  s.boundary = {BoundaryType::Periodic, BoundaryType::Periodic, BoundaryType::Periodic, BoundaryType::Periodic};
  Solid circle;
  circle.key = "bodies.0", circle.surface = SurfacePiece::circle(Vec2(0.5, 0.5), 0.2);
  s.solids.push_back(circle);
  const auto walls = sceneWalls(s);  // no wall sides: the circle only
  ASSERT_EQ(walls.size(), 1u);
  const double L = walls[0].surface.length();
  auto line = [&](double at, bool gasTowardPlusS) {
    const SurfacePoint q = walls[0].closest(walls[0].at(at));
    ContactLine cl;
    cl.wall = 0, cl.s = at, cl.point = q.point, cl.wallNormal = q.normal, cl.wallTangent = q.tangent;
    cl.towardGas = gasTowardPlusS ? q.tangent : Vec2(-q.tangent);
    return cl;
  };
  double lo = 0, hi = 0;
  // The liquid from s = L - 0.1 on, around through 0, to s = 0.1.
  ASSERT_TRUE(baseExtent(s, walls, 0, {line(0.1, true), line(L - 0.1, false)}, lo, hi));
  EXPECT_NEAR(lo, L - 0.1, 1e-12);
  EXPECT_NEAR(hi, L + 0.1, 1e-12);
  // The other way round: the liquid from 0.1 to L - 0.1.
  ASSERT_TRUE(baseExtent(s, walls, 0, {line(0.1, false), line(L - 0.1, true)}, lo, hi));
  EXPECT_NEAR(hi - lo, L - 0.2, 1e-12);
}

// A body's own wettability: each contact line takes the angle of the
// surface under it, here a 30-degree stripe on a 110-degree slab (config/scenes/stripe.yaml's
// layout), and bad segments are refused.
TEST(Solids, EachLineTakesTheAngleOfTheSurfaceUnderIt) {
  const Overrides stripe{{"bodies.0.theta_deg", "110"}, {"bodies.0.segments", "[{from: 1.0, to: 1.5, theta_deg: 30}]"}};
  const Scene scene = loadSceneText(kSlab, stripe);
  const Solver solver(scene);  // its first force evaluation locates the lines
  const auto& lines = solver.wetting().contactLines();
  const auto& thetas = solver.wetting().lineThetas();
  int onSlab = 0;
  for (size_t l = 0; l < lines.size(); ++l) {
    if (lines[l].wall != 4) continue;
    ++onSlab;
    // The cap's base ends at s = 1.1 -+ 0.178: 1.278 lies in the stripe [1.0, 1.5), 0.922
    // before it.
    const double expected = lines[l].s >= 1.0 && lines[l].s < 1.5 ? 30.0 : 110.0;
    EXPECT_NEAR(thetas[l] * 180 / kPi, expected, 1e-9) << "s = " << lines[l].s;
  }
  EXPECT_EQ(onSlab, 2);
  // The summary's target: the angle under the base's middle (s = 1.1: the stripe).
  EXPECT_NEAR(targetContactAngle(scene) * 180 / kPi, 30.0, 1e-9);

  std::string msg = loadError({{"bodies.0.segments", "[{from: 1.2, to: 1.1, theta_deg: 30}]"}});
  EXPECT_NE(msg.find("bodies.0.segments.0.to"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must exceed from"), std::string::npos) << msg;
  msg = loadError({{"bodies.0.segments", "[{from: 1.2, to: 2.0, theta_deg: 30}]"}});  // the perimeter is 1.6
  EXPECT_NE(msg.find("bodies.0.segments.0.to"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed range [0, 1.6]"), std::string::npos) << msg;
  msg = loadError({{"bodies.0.theta_deg", "180"}});
  EXPECT_NE(msg.find("bodies.0.theta_deg"), std::string::npos) << msg;
  msg = loadError({{"bodies.0.theta_deg", "50"}, {"wetting.angle_law", "kistler"}, {"wetting.theta_e_deg", "60"}});
  EXPECT_NE(msg.find("bodies.0: a body's own theta_deg or segments need"), std::string::npos) << msg;
}

// A pillars row: one box solid per pillar on the floor, the row's keys shared.
TEST(Solids, PillarsRowStandsOnTheFloor) {
  const std::string row = "{shape: pillars, phase: solid, width: 0.1, gap: 0.1, height: 0.1, from: 0.1, to: 0.9, theta_deg: 120}";
  std::string text = slabWith(row);
  const std::string cap = "  - {shape: cap, phase: liquid, wall: bodies.0, at: 1.1, area: 0.05, theta_deg: 90}";
  text.replace(text.find(cap), cap.size(), "  - {shape: circle, phase: liquid, center: [0.5, 0.3], radius: 0.1}");
  const Scene s = loadSceneText(text, {{"boundaries.bottom", "no_slip"}});
  ASSERT_EQ(s.solids.size(), 4u);  // at x = 0.1, 0.3, 0.5, 0.7 (the next would end past 0.9)
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s.solids[k].key, "bodies.0");
    EXPECT_DOUBLE_EQ(s.solids[k].thetaDeg, 120.0);
    const SurfacePoint top = s.solids[k].surface.closest(Vec2(0.15 + 0.2 * k, 0.15));
    EXPECT_NEAR(top.distance, 0.05, 1e-12) << k;  // its top at y = 0.1
  }
  std::string msg = loadError({{"boundaries.bottom", "symmetry"}}, row);
  EXPECT_NE(msg.find("bodies.0.shape"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a wall"), std::string::npos) << msg;
  msg = loadError({}, "{shape: pillars, phase: solid, width: 0.01, gap: 0.1, height: 0.1, from: 0.1, to: 0.9}");
  EXPECT_NE(msg.find("bodies.0.width"), std::string::npos) << msg;
}

// A cap in a wedge (config/scenes/wedge.yaml's notch at dx = 0.5/20): the body the scene
// builds holds the area asked for (counted on a 1500^2 grid over its bounding box: error
// ~ perimeter * cell / area ~ 1e-3) and its arc meets both faces L from the apex at theta
// inside the liquid (round-off), for a concave meniscus, a straight surface and a drop.
TEST(Solids, WedgeCapHoldsItsAreaAndMeetsBothFacesAtTheta) {
  const std::string notch =
      "{shape: polygon, phase: solid, vertices: [[0.5, 0.15], [0.18823085, 0.69], [0.1, 0.69], [0.1, 0.05], [0.9, 0.05], "
      "[0.9, 0.69], [0.81176915, 0.69]]}";  // faces 30 degrees off the vertical (0.54 tan 30 = 0.31176915)
  for (double deg : {30.0, 60.0, 100.0}) {
    std::string text = slabWith(notch);
    const std::string cap = "at: 1.1, area: 0.05, theta_deg: 90";
    text.replace(text.find(cap), cap.size(), "at: 0, area: 0.03, theta_deg: " + std::to_string(deg));
    const Scene scene = loadSceneText(text);
    const Body& b = scene.bodies.at(0);
    ASSERT_EQ(b.capOn, Body::CapOn::Wedge);
    const Vec2 apex(0.5, 0.15);
    const int n = 1500;
    const double x0 = 0.1, y0 = 0.15, hx = 0.8 / n, hy = 0.55 / n;
    double area = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) area += b.contains(Vec2(x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy)) * hx * hy;
    EXPECT_NEAR(area / 0.03, 1.0, 3e-3) << deg;
    const double t = deg * kPi / 180, a = std::atan(0.31176915 / 0.54);
    const Cap exact = exactWedgeCap(0.03, 2 * a, t);
    EXPECT_NEAR(b.wedgeHalf, a, 1e-12);
    for (double side : {-1.0, 1.0}) {
      const Vec2 along(side * std::sin(a), std::cos(a)), inward(-side * std::cos(a), std::sin(a));  // the face, its normal
      const Vec2 p = apex + 0.5 * exact.wetted * along;
      if (b.capBulge == 0.0) {
        EXPECT_NEAR(b.wallNormal.dot(p - apex), b.wedgeChord, 1e-12) << deg;
        EXPECT_NEAR(deg, 90 - a * 180 / kPi, 1e-5);
        continue;
      }
      EXPECT_NEAR((p - b.capCentre).norm(), b.capRadius, 1e-12) << deg;
      // The liquid is inside the disc (a drop) or outside it (a meniscus) next to the face.
      EXPECT_NEAR(-b.capBulge * inward.dot(b.capCentre - p) / b.capRadius, std::cos(t), 1e-12) << deg << " " << side;
    }
  }
}
