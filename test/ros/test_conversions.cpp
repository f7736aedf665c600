// RosConversions round trip (no master needed).
#include <gtest/gtest.h>

#include "droplet_sph/ros/RosConversions.hpp"

#include <algorithm>
#include <map>

using namespace droplet_sph;

TEST(RosConversions, PointCloud2RoundTrip) {
  Frame f;
  for (int i = 0; i < 7; ++i) {
    f.x.push_back(0.1 * i), f.y.push_back(-0.2 * i), f.vx.push_back(i), f.vy.push_back(-i);
    f.p.push_back(100 + i), f.rho.push_back(1.0 + 0.01 * i), f.phase.push_back(i % 3), f.id.push_back(i);
  }
  const sensor_msgs::PointCloud2 c = toPointCloud2(f, "droplet_sph", ros::Time(12.5));
  EXPECT_EQ(c.width * c.height, 7u);
  EXPECT_EQ(c.header.frame_id, "droplet_sph");
  ASSERT_EQ(c.fields.size(), 9u);
  const char* names[] = {"x", "y", "z", "vx", "vy", "pressure", "density", "phase", "mirror"};
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(c.fields[k].name, names[k]);
    EXPECT_EQ(c.fields[k].datatype, sensor_msgs::PointField::FLOAT32);
  }
  const Frame g = fromPointCloud2(c);
  ASSERT_EQ(g.x.size(), 7u);
  for (int i = 0; i < 7; ++i) {  // float32 on the wire: equal to float precision
    EXPECT_FLOAT_EQ(g.x[i], f.x[i]);
    EXPECT_FLOAT_EQ(g.y[i], f.y[i]);
    EXPECT_FLOAT_EQ(g.vx[i], f.vx[i]);
    EXPECT_FLOAT_EQ(g.p[i], f.p[i]);
    EXPECT_FLOAT_EQ(g.rho[i], f.rho[i]);
    EXPECT_EQ(g.phase[i], f.phase[i]);
  }
}

// Symmetry planes: each particle once more per image (a quarter: three images), mirrored in
// position and velocity and flagged mirror = 1; reading back keeps only the originals.
TEST(RosConversions, MirrorImagesAtSymmetryPlanes) {
  Frame f;
  f.x = {0.1, 0.3}, f.y = {0.2, 0.05}, f.vx = {1, 2}, f.vy = {-1, 3}, f.p = {5, 6}, f.rho = {1, 1};
  f.phase = {0, 1}, f.id = {0, 1};
  const std::vector<MirrorPlane> quarter = {{true, 0.0}, {false, 0.0}};
  const sensor_msgs::PointCloud2 c = toPointCloud2(f, "droplet_sph", ros::Time(1.0), quarter);
  ASSERT_EQ(c.width * c.height, 8u);
  const float* p = reinterpret_cast<const float*>(c.data.data());
  const int n = c.point_step / 4;
  // order: originals, image across x = 0, across y = 0, across both
  EXPECT_FLOAT_EQ(p[0 * n + 8], 0.0f);
  EXPECT_FLOAT_EQ(p[2 * n + 0], -0.1f);  // x mirrored
  EXPECT_FLOAT_EQ(p[2 * n + 1], 0.2f);
  EXPECT_FLOAT_EQ(p[2 * n + 3], -1.0f);  // vx mirrored
  EXPECT_FLOAT_EQ(p[2 * n + 8], 1.0f);
  EXPECT_FLOAT_EQ(p[6 * n + 0], -0.1f);  // both planes
  EXPECT_FLOAT_EQ(p[6 * n + 1], -0.2f);
  EXPECT_FLOAT_EQ(p[6 * n + 4], 1.0f);   // vy mirrored
  EXPECT_FLOAT_EQ(p[7 * n + 7], 1.0f);   // phase kept
  EXPECT_EQ(fromPointCloud2(c).x.size(), 2u);
}

// The markers of a half drop at 60 degrees on a bottom wall with its symmetry plane x = 0:
// the arc ends on the wall at the lines, both the line and its image get two arrows and a
// text, and the base spans the line and its image.
TEST(RosConversions, MarkersShowTheFitTangentsAndBase) {
  Diagnostics d;
  const double theta = 60.0 * kPi / 180, R = 0.4, s = R * std::sin(theta);
  d.fitCentre = Vec2(0.0, -R * std::cos(theta)), d.fitRadius = R, d.contactAngleFitDeg = 60.0;
  d.thetaDDeg = 60.0, d.spreadFactor = 2 * s / 0.5;
  LineView v;
  v.point = Vec2(s, 0.0), v.towardGas = Vec2(1, 0), v.wallNormal = Vec2(0, 1);
  v.interface = Vec2(-std::cos(theta), std::sin(theta)), v.localDeg = 60.0;
  d.lineViews = {v};
  const auto a = toMarkers(d, {{true, 0.0}}, {}, 0.5, "droplet_sph", ros::Time(1.0));
  ASSERT_FALSE(a.markers.empty());
  EXPECT_EQ(a.markers[0].action, visualization_msgs::Marker::DELETEALL);
  std::map<std::string, int> count;
  for (const auto& m : a.markers) ++count[m.ns];
  EXPECT_EQ(count["wall_tangent"], 2);
  EXPECT_EQ(count["interface_tangent"], 2);
  EXPECT_EQ(count["angles"], 2);
  for (const auto& m : a.markers) {
    if (m.ns == "fitted_circle" && m.type == visualization_msgs::Marker::LINE_STRIP) {
      // from the line over the top to its image: both ends on the wall at +-s
      EXPECT_NEAR(std::min(m.points.front().x, m.points.back().x), -s, 1e-12);
      EXPECT_NEAR(std::max(m.points.front().x, m.points.back().x), s, 1e-12);
      EXPECT_NEAR(m.points.front().y, 0.0, 1e-12);
      EXPECT_NEAR(m.points.back().y, 0.0, 1e-12);
      EXPECT_NEAR(m.points[60].y, R - R * std::cos(theta), 1e-12);  // the apex: the cap height
    }
    if (m.ns == "base" && m.type == visualization_msgs::Marker::LINE_LIST) {
      EXPECT_NEAR(std::abs(m.points[0].x - m.points[1].x), 2 * s, 1e-12);  // the line to its image
      EXPECT_NEAR(m.points[0].x + m.points[1].x, 0.0, 1e-12);
    }
    if (m.ns == "angles") {
      EXPECT_NE(m.text.find("60.0 deg (imposed 60.0)"), std::string::npos) << m.text;
    }
  }
}

// Solid bodies are outlined in rviz even with no drop on a wall: a box as its four
// corners closed, a circle as 96 chords whose ends lie on it (round-off).
TEST(RosConversions, MarkersOutlineTheSolidBodies) {
  Scene scene;
  Solid box, rod;
  box.surface = SurfacePiece::polygon({Vec2(0.2, 0.2), Vec2(0.8, 0.2), Vec2(0.8, 0.4), Vec2(0.2, 0.4)});
  rod.surface = SurfacePiece::circle(Vec2(0.5, 0.7), 0.1);
  scene.solids = {box, rod};
  const auto outlines = bodyOutlines(scene);
  ASSERT_EQ(outlines.size(), 2u);
  ASSERT_EQ(outlines[0].size(), 5u);
  EXPECT_EQ(outlines[0].front(), outlines[0].back());
  EXPECT_EQ(outlines[0][2], Vec2(0.8, 0.4));
  ASSERT_EQ(outlines[1].size(), 97u);
  for (const Vec2& p : outlines[1]) EXPECT_NEAR((p - Vec2(0.5, 0.7)).norm(), 0.1, 1e-12);
  const auto a = toMarkers(Diagnostics{}, {}, outlines, 1.0, "droplet_sph", ros::Time(1.0));
  ASSERT_EQ(a.markers.size(), 3u);  // DELETEALL, then one strip per body
  for (size_t k = 1; k < 3; ++k) {
    EXPECT_EQ(a.markers[k].ns, "bodies");
    EXPECT_EQ(a.markers[k].type, visualization_msgs::Marker::LINE_STRIP);
    EXPECT_EQ(a.markers[k].points.size(), outlines[k - 1].size());
  }
}

// /diagnostics levels at their thresholds (RosConversions.hpp): each condition alone, just
// inside and just past its bound.
TEST(Conversions, DiagnosticLevelsFollowTheStatedThresholds) {
  using diagnostic_msgs::DiagnosticStatus;
  Health ok;
  ok.state = "running", ok.publishRateAsked = 20.0, ok.publishRate = 16.0;  // exactly 0.8 of asked
  ok.densityDeviation = 0.03, ok.massDrift = 1e-9;
  const DiagnosticStatus a = toDiagnosticStatus(ok, "/n");
  EXPECT_EQ(a.level, DiagnosticStatus::OK) << a.message;
  EXPECT_EQ(a.name, "/n: solver");
  EXPECT_EQ(a.values.size(), 10u);
  Health slow = ok;
  slow.publishRate = 15.9;
  const DiagnosticStatus b = toDiagnosticStatus(slow, "/n");
  EXPECT_EQ(b.level, DiagnosticStatus::WARN);
  EXPECT_NE(b.message.find("publishing at 15.9 Hz of 20 asked"), std::string::npos) << b.message;
  slow.state = "paused";  // not running: publishing on change is by design
  EXPECT_EQ(toDiagnosticStatus(slow, "/n").level, DiagnosticStatus::OK);
  Health dense = ok;
  dense.densityDeviation = 0.031;
  EXPECT_EQ(toDiagnosticStatus(dense, "/n").level, DiagnosticStatus::WARN);
  Health lost = ok;
  lost.massDrift = -2e-9;
  EXPECT_EQ(toDiagnosticStatus(lost, "/n").level, DiagnosticStatus::WARN);
  Health failed = ok;
  failed.state = "failed", failed.lastError = "blow-up at step 3";
  const DiagnosticStatus e = toDiagnosticStatus(failed, "/n");
  EXPECT_EQ(e.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(e.message, "failed: blow-up at step 3");
  Health output = ok;
  output.lastError = "output failed: disk full";  // paused by an output error: ERROR too
  EXPECT_EQ(toDiagnosticStatus(output, "/n").level, DiagnosticStatus::ERROR);
}
