// Exact equilibrium caps the wetting cases compare with (method.md 5; hard case corner60).
#include <gtest/gtest.h>

#include <cmath>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/CapGeometry.hpp"
#include "droplet_sph/core/Types.hpp"

using namespace droplet_sph;

namespace {
constexpr double kRad = kPi / 180.0;
const double kHalfDrop = kPi * 0.25 * 0.25 / 2;  // the mirrored area of the R0 = 0.25 half drop
}  // namespace

TEST(Caps, FlatWallMatchesMethodTable) {
  // method.md 5 gives D/D0 = wetted / (2 R0) to 4-5 digits: half a unit of the last one.
  struct Ref {
    double deg, spread;
  };
  for (const Ref& r : {Ref{15, 2.9863}, Ref{30, 2.0821}, Ref{45, 1.6589}, Ref{60, 1.3850}, Ref{90, 1.0},
                       Ref{120, 0.6827}, Ref{150, 0.3588}, Ref{175, 0.0616}})
    EXPECT_NEAR(exactCap(kHalfDrop, r.deg * kRad).wetted / 0.5, r.spread, 5e-5) << r.deg;
  const Cap c60 = exactCap(kHalfDrop, 60 * kRad);  // relax60: height 0.1999, radius 0.3998
  EXPECT_NEAR(c60.height, 0.1999, 5e-5);
  EXPECT_NEAR(c60.radius, 0.3998, 5e-5);
}

TEST(Caps, CornerAt90IsTheQuarterDisc) {
  // At 90 degrees the centre is the corner itself: a quarter disc, A = pi R^2 / 4, wetting
  // R of each wall. Closed form against closed form: round-off only.
  const Cap c = exactCornerCap(kPi * 0.3 * 0.3 / 4, 90 * kRad);
  EXPECT_NEAR(c.radius, 0.3, 1e-12);
  EXPECT_NEAR(c.wetted, 0.3, 1e-12);
  EXPECT_NEAR(c.height, 0.3, 1e-12);
}

TEST(Caps, CornerAt60MatchesQuadrature) {
  // The quarter disc R0 = 0.25 of config/scenes/hard/corner60.yaml: R = 0.78933, L = 0.28891
  // from a trapezoidal quadrature of the disc inside the quadrant (2e5 intervals; its error
  // ~1e-9 is far below the 1e-5 tolerance, half a unit of the 5th digit).
  const Cap c = exactCornerCap(kPi * 0.25 * 0.25 / 4, 60 * kRad);
  EXPECT_NEAR(c.radius, 0.78933, 1e-5);
  EXPECT_NEAR(c.wetted, 0.28891, 1e-5);
  // Below 45 degrees the liquid fills the corner: no drop shape.
  EXPECT_TRUE(std::isnan(exactCornerCap(0.1, 40 * kRad).radius));
}

// The drop on a cylinder (config/scenes/cylinder.yaml): as the cylinder grows it
// becomes the flat cap; at any size the shape's area, counted independently on a fine grid
// (the drop's disc outside the solid's; 2000^2 cells of the drop's bounding box, error ~1e-4),
// is the one asked for, and the circles meet at theta (the law of cosines, round-off).
TEST(Caps, CylinderCapTendsToTheFlatOneAndHoldsItsArea) {
  for (double deg : {60.0, 90.0, 120.0}) {
    const Cap flat = exactCap(kHalfDrop, deg * kRad), big = exactCylinderCap(kHalfDrop, 1e4, deg * kRad);
    EXPECT_NEAR(big.radius / flat.radius, 1.0, 1e-4) << deg;
    EXPECT_NEAR(big.wetted / flat.wetted, 1.0, 1e-4) << deg;
    EXPECT_NEAR(big.height / flat.height, 1.0, 1e-4) << deg;
    const double Rs = 0.2;
    const Cap c = exactCylinderCap(kHalfDrop, Rs, deg * kRad);
    const double d = cylinderCapDistance(c.radius, Rs, deg * kRad);
    EXPECT_NEAR((Rs * Rs + c.radius * c.radius - d * d) / (2 * Rs * c.radius), std::cos(deg * kRad), 1e-12) << deg;
    const int n = 2000;
    const double h = 2 * c.radius / n;
    double area = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = -c.radius + (i + 0.5) * h, y = d - c.radius + (j + 0.5) * h;  // solid centre at 0
        if (x * x + (y - d) * (y - d) < c.radius * c.radius && x * x + y * y >= Rs * Rs) area += h * h;
      }
    EXPECT_NEAR(area / kHalfDrop, 1.0, 1e-3) << deg;
    EXPECT_NEAR(c.height, d + c.radius - Rs, 1e-12);
  }
}

// The drop in a wedge (config/scenes/wedge.yaml): as phi opens to 180 it is the flat
// cap and at theta = 90 - phi / 2 the triangle under a straight surface (closed forms, round-
// off; the flat limit at phi = 180 - 1e-7 degrees, a 1e-9 relative change); at phi = 90 (the
// domain corner) the disc of radius R centred -R cos theta from both walls, cut by them, holds
// the area (counted on a 2000^2 grid, error ~1e-4), its top (above 90 degrees) R (1 - cos theta)
// above a wall.
TEST(Caps, WedgeCapIsTheFlatCapTheTriangleAndTheCornerDisc) {
  for (double deg : {60.0, 90.0, 120.0}) {
    const Cap open = exactWedgeCap(kHalfDrop, (180 - 1e-7) * kRad, deg * kRad), flat = exactCap(kHalfDrop, deg * kRad);
    EXPECT_NEAR(open.radius / flat.radius, 1.0, 1e-8) << deg;
    EXPECT_NEAR(open.wetted / flat.wetted, 1.0, 1e-8) << deg;
    EXPECT_NEAR(open.height / flat.height, 1.0, 1e-8) << deg;
  }
  for (double deg : {60.0, 120.0}) {
    const Cap c = exactCornerCap(0.05, deg * kRad);
    const double R = c.radius, x0 = -R * std::cos(deg * kRad);
    const int n = 2000;
    const double h = (x0 + R) / n;
    double area = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = (i + 0.5) * h, y = (j + 0.5) * h;
        area += ((x - x0) * (x - x0) + (y - x0) * (y - x0) < R * R) * h * h;
      }
    EXPECT_NEAR(area / 0.05, 1.0, 1e-3) << deg;
    EXPECT_NEAR(c.wetted, x0 + std::sqrt(R * R - x0 * x0), 1e-12) << deg;  // where the circle meets y = 0
    EXPECT_NEAR(c.height, deg > 90 ? R + x0 : c.wetted, 1e-12) << deg;
  }
  // 60-degree wedge, theta 60: the equilateral triangle of side L, area sqrt(3) / 4 L^2.
  const Cap straight = exactWedgeCap(kHalfDrop, 60 * kRad, 60 * kRad);
  const double L = std::sqrt(4 * kHalfDrop / std::sqrt(3.0));
  EXPECT_NEAR(straight.wetted, 2 * L, 1e-12);
  EXPECT_NEAR(straight.height, L * std::sqrt(3.0) / 4, 1e-12);  // the middle of the top side, off either face
  EXPECT_EQ(straight.bulge, 0.0);
  EXPECT_EQ(exactWedgeCap(kHalfDrop, 60 * kRad, 30 * kRad).bulge, -1.0);  // a concave meniscus
  EXPECT_EQ(exactWedgeCap(kHalfDrop, 60 * kRad, 90 * kRad).bulge, 1.0);
}
