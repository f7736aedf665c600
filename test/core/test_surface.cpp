// The solid-surface abstraction (Surface.hpp): distances, closest points, normals
// and surface coordinates of polygons and circles, and the wall particles they make.
#include <gtest/gtest.h>

#include <cmath>

#include "droplet_sph/core/Surface.hpp"

using namespace droplet_sph;

namespace {
const SurfacePiece kBox = SurfacePiece::polygon({{0, 0}, {2, 0}, {2, 1}, {0, 1}});  // a pillar
}

TEST(Surface, BoxDistancesNormalsAndCoordinates) {
  // Outside a face: distance to the face, the face's outward normal, s along the boundary
  // counter-clockwise from (0, 0) (the top face runs from s = 3 at (2, 1) to s = 5 at (0, 1)).
  SurfacePoint q = kBox.closest({0.5, 1.3});
  EXPECT_NEAR(q.distance, 0.3, 1e-15);
  EXPECT_NEAR(q.normal.y(), 1.0, 1e-15);
  EXPECT_NEAR(q.tangent.x(), -1.0, 1e-15);  // normal turned by +90 degrees: along increasing s
  EXPECT_NEAR(q.s, 4.5, 1e-15);
  // Inside: negative distance to the nearest face.
  q = kBox.closest({1.9, 0.5});
  EXPECT_NEAR(q.distance, -0.1, 1e-15);
  EXPECT_NEAR(q.normal.x(), 1.0, 1e-15);
  EXPECT_NEAR(q.s, 2.5, 1e-15);
  // Beyond a corner: the distance to the corner, the normal along the line from it.
  q = kBox.closest({2.3, -0.4});
  EXPECT_NEAR(q.distance, 0.5, 1e-15);
  EXPECT_NEAR(q.normal.x(), 0.6, 1e-15);
  EXPECT_NEAR(q.normal.y(), -0.8, 1e-15);
  EXPECT_NEAR(q.s, 2.0, 1e-15);
  // On the corner itself: between the two faces' normals.
  q = kBox.closest({0, 0});
  EXPECT_NEAR(q.normal.x(), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.normal.y(), -std::sqrt(0.5), 1e-15);
  EXPECT_EQ(q.distance, 0.0);
  EXPECT_NEAR(kBox.length(), 6.0, 1e-15);
  // at() inverts s on the surface, wrapping around.
  for (double s : {0.0, 0.7, 2.0, 3.4, 5.99, 6.5, -0.5}) {
    const Vec2 p = kBox.at(s);
    EXPECT_NEAR(kBox.closest(p).distance, 0.0, 1e-14) << s;
    EXPECT_NEAR(kBox.closest(p).s, std::fmod(s + 6.0, 6.0), 1e-14) << s;
  }
}

TEST(Surface, CircleAndBadPolygons) {
  const SurfacePiece c = SurfacePiece::circle({1, 1}, 0.5);
  SurfacePoint q = c.closest({1, 2});
  EXPECT_NEAR(q.distance, 0.5, 1e-15);
  EXPECT_NEAR(q.normal.y(), 1.0, 1e-15);
  EXPECT_NEAR(q.s, 0.25 * kPi, 1e-15);  // a quarter turn from the +x point, radius 0.5
  EXPECT_NEAR(q.tangent.x(), -1.0, 1e-15);
  EXPECT_NEAR(c.closest({1.2, 1}).distance, -0.3, 1e-15);
  EXPECT_NEAR((c.at(0.5 * kPi) - Vec2(0.5, 1)).norm(), 0.0, 1e-15);  // half a turn
  EXPECT_THROW(SurfacePiece::circle({0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(SurfacePiece::polygon({{0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(SurfacePiece::polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), std::invalid_argument);  // clockwise
  EXPECT_THROW(SurfacePiece::polygon({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), std::invalid_argument);  // repeated
  EXPECT_THROW(SurfacePiece::polygon({{0, 0}, {2, 0}, {0, 1}, {2, 1}}), std::invalid_argument);  // a bow tie
}

// Every particle sits at its layer's depth (to dx/4), no two of one layer are closer than
// dx/2, and the band is covered: every point of the solid within the filled depth has a wall
// particle within 0.8 dx (a lattice of spacing dx leaves at most 0.71 dx).
void expectSmoothLayers(const SurfacePiece& s, double dx, int layers, const Vec2& lo, const Vec2& hi) {
  const std::vector<SurfaceParticle> w = s.wallParticles(dx, layers);
  ASSERT_FALSE(w.empty());
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(-w[i].surface.distance, (w[i].layer + 0.5) * dx, 0.25 * dx + 1e-12) << i;
    for (size_t j = i + 1; j < w.size(); ++j)
      if (w[j].layer == w[i].layer) {
        EXPECT_GE((w[i].r - w[j].r).norm(), 0.5 * dx - 1e-12) << i << " " << j;
      }
  }
  const double h = 0.1 * dx;
  for (double x = lo.x(); x <= hi.x(); x += h)
    for (double y = lo.y(); y <= hi.y(); y += h) {
      const double d = s.closest({x, y}).distance;
      if (d > 0.0 || d < -(layers - 0.5) * dx) continue;
      double best = 1e9;
      for (const SurfaceParticle& p : w) best = std::min(best, (p.r - Vec2(x, y)).norm());
      EXPECT_LT(best, 0.8 * dx) << "(" << x << ", " << y << ")";
    }
}

TEST(Surface, WallParticlesFollowTheSurface) {
  const double dx = 0.05;
  // A tilted box (30 degrees): layers parallel to its faces, not a staircase.
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  auto rot = [&](double x, double y) { return Vec2(c * x - s * y, s * x + c * y); };
  const SurfacePiece tilted = SurfacePiece::polygon({rot(0, 0), rot(1, 0), rot(1, 0.4), rot(0, 0.4)});
  expectSmoothLayers(tilted, dx, 3, {-0.3, -0.05}, {0.9, 0.9});
  // A floor with a 90-degree V groove cut into it: the solid is convex at the groove's lips
  // (its deeper layers shorten there) and reflex at the groove's bottom (its layers follow
  // arcs); and an L-shaped solid with one reflex vertex.
  const SurfacePiece groove = SurfacePiece::polygon({{0, -0.5}, {1.5, -0.5}, {1.5, 0}, {1.0, 0}, {0.75, -0.25}, {0.5, 0}, {0, 0}});
  expectSmoothLayers(groove, dx, 3, {0, -0.5}, {1.5, 0});
  const SurfacePiece ell = SurfacePiece::polygon({{0, 0}, {1, 0}, {1, 0.4}, {0.4, 0.4}, {0.4, 1}, {0, 1}});
  expectSmoothLayers(ell, dx, 3, {0, 0}, {1, 1});
  // A fibre.
  expectSmoothLayers(SurfacePiece::circle({0, 0}, 0.3), dx, 3, {-0.3, -0.3}, {0.3, 0.3});
  // The particles carry their own closest-point data.
  for (const SurfaceParticle& p : tilted.wallParticles(dx, 2)) {
    const SurfacePoint q = tilted.closest(p.r);
    EXPECT_NEAR((p.surface.point - q.point).norm(), 0.0, 1e-15);
    EXPECT_NEAR(p.surface.normal.norm(), 1.0, 1e-12);
  }
}
