// The one place where core types become ROS messages (and back, for tests).
#pragma once
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "droplet_sph/core/Diagnostics.hpp"
#include "droplet_sph/core/H5Output.hpp"

namespace droplet_sph {

// A symmetry plane of the scene, x = at (vertical) or y = at: what is drawn is mirrored there.
struct MirrorPlane {
  bool vertical = true;
  double at = 0.0;
  Vec2 image(const Vec2& p) const { return vertical ? Vec2(2 * at - p.x(), p.y()) : Vec2(p.x(), 2 * at - p.y()); }
  Vec2 imageDirection(const Vec2& d) const { return vertical ? Vec2(-d.x(), d.y()) : Vec2(d.x(), -d.y()); }
};
std::vector<MirrorPlane> mirrorPlanes(const Scene& scene);

// PointCloud2 with float32 fields x y z(=0) vx vy pressure density phase mirror, one point
// per particle of the frame (mirror 0) and one per particle and image across the given
// planes (mirror 1: for two planes the three images of a quarter), in `frameId`.
sensor_msgs::PointCloud2 toPointCloud2(const Frame& frame, const std::string& frameId, const ros::Time& stamp,
                                       const std::vector<MirrorPlane>& mirrors = {});
// Back to a frame (float32 precision; id and time are not carried; mirror images left out).
Frame fromPointCloud2(const sensor_msgs::PointCloud2& cloud);

// Each solid body's surface as a closed line for rviz: a polygon's vertices with
// the first repeated, a circle as 96 chords.
std::vector<std::vector<Vec2>> bodyOutlines(const Scene& scene);

// What the contact-angle numbers mean, for rviz: the fitted circle, at each contact line the
// wall tangent and the interface tangent with the measured and imposed angles as text, and
// the base D (mirror images drawn too); the bodies' outlines whether or not a drop touches a
// wall. `scale` is a length of the scene (line widths, arrow and text sizes follow it). The
// first marker clears the previous set.
visualization_msgs::MarkerArray toMarkers(const Diagnostics& d, const std::vector<MirrorPlane>& mirrors,
                                          const std::vector<std::vector<Vec2>>& outlines, double scale,
                                          const std::string& frameId, const ros::Time& stamp);

// The node's health for /diagnostics (docs/ros_api.md, "Diagnostics").
struct Health {
  std::string state;             // idle | running | paused | finished | failed
  double simTime = 0.0;
  long step = 0;
  double publishRate = 0.0;      // publications per second while running (last second)
  double publishRateAsked = 0.0;
  double realTimeFactor = 0.0, stepsPerS = 0.0;
  double massDrift = 0.0;        // relative to the initial mass
  double densityDeviation = 0.0; // max |rho / rho0 - 1| over the fluid
  std::string lastError;
};
// The thresholds of the levels: ERROR for a failed run or a last error (output, a refused
// load); WARN while running below kRateWarnFraction of the asked publish rate, for a density
// deviation above kDensityWarn (three times the 1% a weakly compressible scene is set up
// for: its sound speed is ~10 times the fastest flow, method.md 1) or a mass drift above
// kMassWarn (the masses are constant: any drift is a lost particle); else OK.
constexpr double kRateWarnFraction = 0.8, kDensityWarn = 0.03, kMassWarn = 1e-9;
diagnostic_msgs::DiagnosticStatus toDiagnosticStatus(const Health& h, const std::string& nodeName);

}  // namespace droplet_sph
