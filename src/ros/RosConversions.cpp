#include "droplet_sph/ros/RosConversions.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace droplet_sph {

namespace {
const char* kFields[] = {"x", "y", "z", "vx", "vy", "pressure", "density", "phase", "mirror"};
constexpr int kNumFields = 9;

// The images of a point across every combination of the planes (the point itself first).
template <class F>
void forEachImage(const std::vector<MirrorPlane>& mirrors, F&& f) {
  const size_t n = size_t(1) << mirrors.size();
  for (size_t mask = 0; mask < n; ++mask) f(mask);
}
Vec2 imageOf(const std::vector<MirrorPlane>& mirrors, size_t mask, Vec2 p) {
  for (size_t k = 0; k < mirrors.size(); ++k)
    if (mask & (size_t(1) << k)) p = mirrors[k].image(p);
  return p;
}
Vec2 directionOf(const std::vector<MirrorPlane>& mirrors, size_t mask, Vec2 d) {
  for (size_t k = 0; k < mirrors.size(); ++k)
    if (mask & (size_t(1) << k)) d = mirrors[k].imageDirection(d);
  return d;
}

geometry_msgs::Point point(const Vec2& p) {
  geometry_msgs::Point q;
  q.x = p.x(), q.y = p.y(), q.z = 0.0;
  return q;
}
std_msgs::ColorRGBA colour(float r, float g, float b) {
  std_msgs::ColorRGBA c;
  c.r = r, c.g = g, c.b = b, c.a = 1.0f;
  return c;
}
}  // namespace

std::vector<MirrorPlane> mirrorPlanes(const Scene& scene) {
  std::vector<MirrorPlane> planes;
  for (int side = 0; side < 4; ++side)
    if (scene.boundary[side] == BoundaryType::Symmetry)
      planes.push_back({side == kLeft || side == kRight, scene.sideCoordinate(side)});
  return planes;
}

sensor_msgs::PointCloud2 toPointCloud2(const Frame& frame, const std::string& frameId, const ros::Time& stamp,
                                       const std::vector<MirrorPlane>& mirrors) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = frameId;
  cloud.header.stamp = stamp;
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(frame.x.size() << mirrors.size());
  cloud.is_dense = true;
  cloud.is_bigendian = false;
  cloud.fields.resize(kNumFields);
  for (int k = 0; k < kNumFields; ++k) {
    cloud.fields[k].name = kFields[k];
    cloud.fields[k].offset = 4 * k;
    cloud.fields[k].datatype = sensor_msgs::PointField::FLOAT32;
    cloud.fields[k].count = 1;
  }
  cloud.point_step = 4 * kNumFields;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(cloud.row_step);
  float* out = reinterpret_cast<float*>(cloud.data.data());
  forEachImage(mirrors, [&](size_t mask) {
    for (size_t i = 0; i < frame.x.size(); ++i, out += kNumFields) {
      const Vec2 r = imageOf(mirrors, mask, {frame.x[i], frame.y[i]});
      const Vec2 v = directionOf(mirrors, mask, {frame.vx[i], frame.vy[i]});
      out[0] = static_cast<float>(r.x());
      out[1] = static_cast<float>(r.y());
      out[2] = 0.0f;
      out[3] = static_cast<float>(v.x());
      out[4] = static_cast<float>(v.y());
      out[5] = static_cast<float>(frame.p[i]);
      out[6] = static_cast<float>(frame.rho[i]);
      out[7] = static_cast<float>(frame.phase[i]);
      out[8] = mask == 0 ? 0.0f : 1.0f;
    }
  });
  return cloud;
}

Frame fromPointCloud2(const sensor_msgs::PointCloud2& cloud) {
  Frame f;
  const size_t n = size_t(cloud.width) * cloud.height;
  sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y"), vx(cloud, "vx"), vy(cloud, "vy"),
      p(cloud, "pressure"), rho(cloud, "density"), phase(cloud, "phase"), mirror(cloud, "mirror");
  for (size_t i = 0; i < n; ++i, ++x, ++y, ++vx, ++vy, ++p, ++rho, ++phase, ++mirror) {
    if (*mirror != 0.0f) continue;
    f.x.push_back(*x), f.y.push_back(*y), f.vx.push_back(*vx), f.vy.push_back(*vy);
    f.p.push_back(*p), f.rho.push_back(*rho), f.phase.push_back(static_cast<int32_t>(*phase));
    f.id.push_back(static_cast<int32_t>(f.id.size()));
  }
  return f;
}

std::vector<std::vector<Vec2>> bodyOutlines(const Scene& scene) {
  std::vector<std::vector<Vec2>> out;
  for (const Solid& solid : scene.solids) {
    const SurfacePiece& piece = solid.surface;
    std::vector<Vec2> line = piece.isCircle() ? std::vector<Vec2>{} : piece.vertices();
    for (int k = 0; piece.isCircle() && k < 96; ++k) line.push_back(piece.at(piece.length() * k / 96));
    if (!line.empty()) line.push_back(line.front());
    out.push_back(std::move(line));
  }
  return out;
}

visualization_msgs::MarkerArray toMarkers(const Diagnostics& d, const std::vector<MirrorPlane>& mirrors,
                                          const std::vector<std::vector<Vec2>>& outlines, double scale,
                                          const std::string& frameId, const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frameId, clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  auto marker = [&](const char* ns, int type, const std_msgs::ColorRGBA& c) -> visualization_msgs::Marker& {
    visualization_msgs::Marker m;
    m.header.frame_id = frameId, m.header.stamp = stamp;
    m.ns = ns, m.id = id++, m.type = type, m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = 0.004 * scale;  // line width
    m.color = c;
    array.markers.push_back(m);
    return array.markers.back();
  };
  auto text = [&](const char* ns, const Vec2& at, const std::string& s, const std_msgs::ColorRGBA& c) {
    visualization_msgs::Marker& m = marker(ns, visualization_msgs::Marker::TEXT_VIEW_FACING, c);
    m.pose.position = point(at);
    m.scale.z = 0.045 * scale;  // text height
    m.text = s;
  };
  auto arrow = [&](const char* ns, const Vec2& from, const Vec2& dir, double length, const std_msgs::ColorRGBA& c) {
    visualization_msgs::Marker& m = marker(ns, visualization_msgs::Marker::ARROW, c);
    m.points = {point(from), point(from + length * dir)};
    m.scale.x = 0.008 * scale, m.scale.y = 0.02 * scale, m.scale.z = 0.03 * scale;  // shaft, head
  };
  for (const std::vector<Vec2>& outline : outlines) {
    visualization_msgs::Marker& m = marker("bodies", visualization_msgs::Marker::LINE_STRIP, colour(0.6f, 0.6f, 0.6f));
    for (const Vec2& p : outline) m.points.push_back(point(p));
  }
  if (d.lineViews.empty()) return array;
  const Vec2 n = d.lineViews.front().wallNormal, base0 = d.lineViews.front().point;
  auto height = [&](const Vec2& p) { return n.dot(p - base0); };
  char buf[96];

  // The fitted circle's arc above the wall: +-theta about the wall normal through its centre
  // (whole about a symmetry plane through the centre, as a half drop's fit is).
  if (std::isfinite(d.fitRadius)) {
    visualization_msgs::Marker& arc = marker("fitted_circle", visualization_msgs::Marker::LINE_STRIP, colour(1, 1, 0));
    const Vec2 t(-n.y(), n.x());  // along the wall
    const double theta = std::acos(std::clamp(-height(d.fitCentre) / d.fitRadius, -1.0, 1.0));
    for (int k = 0; k <= 120; ++k) {
      const double phi = theta * (2.0 * k / 120 - 1);
      arc.points.push_back(point(d.fitCentre + d.fitRadius * (std::cos(phi) * n + std::sin(phi) * t)));
    }
    if (std::isfinite(d.contactAngleFitDeg)) {  // no angle where the circle does not reach the wall
      std::snprintf(buf, sizeof buf, "circle fit %.1f deg", d.contactAngleFitDeg);
      text("fitted_circle", d.fitCentre + (d.fitRadius + 0.05 * scale) * n, buf, colour(1, 1, 0));
    }
  }
  // Each line and its images: wall tangent (white), interface tangent (cyan), the angles.
  const double length = std::isfinite(d.fitRadius) ? 0.6 * d.fitRadius : 0.1 * scale;
  std::vector<Vec2> ends;
  forEachImage(mirrors, [&](size_t mask) {
    for (const LineView& v : d.lineViews) {
      const Vec2 p = imageOf(mirrors, mask, v.point);
      ends.push_back(p);
      arrow("wall_tangent", p, directionOf(mirrors, mask, v.towardGas), length, colour(1, 1, 1));
      if (std::isfinite(v.interface.x()))
        arrow("interface_tangent", p, directionOf(mirrors, mask, v.interface), length, colour(0, 1, 1));
      std::snprintf(buf, sizeof buf, "%.1f deg (imposed %.1f)%s", v.localDeg, d.thetaDDeg, mask ? " [mirror]" : "");
      text("angles", p - 0.1 * scale * directionOf(mirrors, mask, v.towardGas) + 0.16 * scale * n, buf,
           colour(1, 1, 1));
    }
  });
  // The base D between the outermost lines (with images), and D/D0.
  if (ends.size() >= 2) {
    const Vec2 t(-n.y(), n.x());
    auto lo = ends.front(), hi = ends.front();
    for (const Vec2& e : ends) {
      if (t.dot(e) < t.dot(lo)) lo = e;
      if (t.dot(e) > t.dot(hi)) hi = e;
    }
    visualization_msgs::Marker& base = marker("base", visualization_msgs::Marker::LINE_LIST, colour(1, 0.5, 0));
    base.points = {point(lo), point(hi)};
    std::snprintf(buf, sizeof buf, "D = %.4g, D/D0 = %.3f", t.dot(hi - lo), d.spreadFactor);
    text("base", 0.5 * (lo + hi) + 0.05 * scale * n, buf, colour(1, 0.5, 0));
  }
  return array;
}

diagnostic_msgs::DiagnosticStatus toDiagnosticStatus(const Health& h, const std::string& nodeName) {
  using diagnostic_msgs::DiagnosticStatus;
  DiagnosticStatus d;
  d.name = nodeName + ": solver";
  d.hardware_id = nodeName;
  std::vector<std::string> warnings;
  auto number = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return std::string(b);
  };
  if (h.state == "running" && h.publishRate < kRateWarnFraction * h.publishRateAsked)
    warnings.push_back("publishing at " + number(h.publishRate) + " Hz of " + number(h.publishRateAsked) + " asked");
  if (h.densityDeviation > kDensityWarn)
    warnings.push_back("density deviation " + number(100 * h.densityDeviation) + "% (> " + number(100 * kDensityWarn) + "%)");
  if (std::abs(h.massDrift) > kMassWarn) warnings.push_back("mass drift " + number(h.massDrift));
  if (h.state == "failed" || !h.lastError.empty()) {
    d.level = DiagnosticStatus::ERROR;
    d.message = h.state + ": " + (h.lastError.empty() ? "failed" : h.lastError);
  } else if (!warnings.empty()) {
    d.level = DiagnosticStatus::WARN;
    d.message = h.state;
    for (const std::string& w : warnings) d.message += "; " + w;
  } else {
    d.level = DiagnosticStatus::OK;
    d.message = h.state;
  }
  auto add = [&](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key, kv.value = value;
    d.values.push_back(kv);
  };
  add("state", h.state);
  add("sim_time", number(h.simTime));
  add("step", std::to_string(h.step));
  add("publish_rate_hz", number(h.publishRate));
  add("publish_rate_asked_hz", number(h.publishRateAsked));
  add("real_time_factor", number(h.realTimeFactor));
  add("steps_per_s", number(h.stepsPerS));
  add("mass_drift_rel", number(h.massDrift));
  add("density_deviation", number(h.densityDeviation));
  add("last_error", h.lastError);
  return d;
}

}  // namespace droplet_sph
