#include "droplet_sph/core/Scene.hpp"

#include <algorithm>

#include "droplet_sph/core/CapGeometry.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace droplet_sph {

std::string oneLine(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

namespace {

std::string show(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(none)";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& key, const YAML::Node& value, const std::string& allowed) {
  throw SceneError("scene: " + key + " = " + show(value) + ": " + allowed);
}

// Walks a YAML map, reading typed values and rejecting keys nobody asked for.
class MapReader {
public:
  MapReader(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
    if (!node_.IsDefined()) fail(path_, node_, "required section is missing");
    if (!node_.IsMap()) fail(path_.empty() ? "(root)" : path_, node_, "must be a mapping");
  }

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  bool has(const std::string& k) { return seen(k).IsDefined() && !node_[k].IsNull(); }
  YAML::Node child(const std::string& k) { return seen(k); }

  // A number in [lo, hi] (open ends where `openLo`/`openHi`). Also accepts "a/b".
  double number(const std::string& k, std::optional<double> def, double lo, double hi,
                bool openLo = false, bool openHi = false) {
    const YAML::Node n = seen(k);
    if (!n.IsDefined() || n.IsNull()) {
      if (def) return *def;
      fail(key(k), n, "required key is missing");
    }
    const double v = toNumber(n, key(k));
    const bool bad = !std::isfinite(v) || (openLo ? v <= lo : v < lo) || (openHi ? v >= hi : v > hi);
    if (bad) fail(key(k), n, "allowed range " + range(lo, hi, openLo, openHi));
    return v;
  }

  std::string text(const std::string& k, std::optional<std::string> def,
                   const std::vector<std::string>& allowed) {
    const YAML::Node n = seen(k);
    if (!n.IsDefined() || n.IsNull()) {
      if (def) return *def;
      fail(key(k), n, "required key is missing (one of " + list(allowed) + ")");
    }
    if (!n.IsScalar()) fail(key(k), n, "must be one of " + list(allowed));
    for (const auto& a : allowed)
      if (n.Scalar() == a) return a;
    fail(key(k), n, "must be one of " + list(allowed));
  }

  bool flag(const std::string& k, bool def) {
    const YAML::Node n = seen(k);
    if (!n.IsDefined() || n.IsNull()) return def;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key(k), n, "must be true or false");
    }
  }

  Vec2 vec2(const std::string& k, std::optional<Vec2> def) {
    const YAML::Node n = seen(k);
    if (!n.IsDefined() || n.IsNull()) {
      if (def) return *def;
      fail(key(k), n, "required key is missing ([x, y])");
    }
    if (!n.IsSequence() || n.size() != 2) fail(key(k), n, "must be a list of two numbers [x, y]");
    Vec2 v(toNumber(n[0], key(k)), toNumber(n[1], key(k)));
    if (!v.allFinite()) fail(key(k), n, "must be finite");
    return v;
  }

  // Call last: every key of the map must have been read.
  void rejectUnknown() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!read_.count(k)) {
        std::string allowed;
        for (const auto& r : read_) allowed += (allowed.empty() ? "" : ", ") + r;
        throw SceneError("scene: unknown key '" + key(k) + "' (allowed here: " + allowed + ")");
      }
    }
  }

  static double toNumber(const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) fail(key, n, "must be a number");
    const std::string s = n.Scalar();
    const auto slash = s.find('/');
    try {
      size_t used = 0;
      if (slash != std::string::npos) {  // "L/N", e.g. dx: 0.5/65
        const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
        size_t ua = 0, ub = 0;
        const double num = std::stod(a, &ua), den = std::stod(b, &ub);
        if (ua != a.size() || ub != b.size() || den == 0.0) fail(key, n, "must be a number or L/N");
        return num / den;
      }
      const double v = std::stod(s, &used);
      if (used != s.size()) fail(key, n, "must be a number");
      return v;
    } catch (const std::logic_error&) {
      fail(key, n, "must be a number");
    }
  }

private:
  YAML::Node seen(const std::string& k) {
    read_.insert(k);
    return node_[k];
  }
  static std::string list(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& a : v) s += (s.empty() ? "" : ", ") + a;
    return s;
  }
  static std::string range(double lo, double hi, bool openLo, bool openHi) {
    auto end = [](double v) {
      return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : num(v);
    };
    return std::string(openLo ? "(" : "[") + end(lo) + ", " + end(hi) + (openHi ? ")" : "]");
  }

  const YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

int phaseFromName(const std::string& s) { return s == "liquid" ? kLiquid : s == "gas" ? kGas : -1; }

BoundaryType boundaryFromName(const std::string& s) {
  if (s == "no_slip") return BoundaryType::NoSlip;
  if (s == "free_slip") return BoundaryType::FreeSlip;
  if (s == "symmetry") return BoundaryType::Symmetry;
  return BoundaryType::Periodic;
}

void applyOverride(YAML::Node& root, const std::string& path, const std::string& value) {
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw SceneError("--set " + path + "=" + value + ": value is not valid YAML");
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (parts.empty() || path.empty()) throw SceneError("--set: empty key");
  // Walk with reset() so we never assign through a node reference by accident.
  YAML::Node cur;
  cur.reset(root);
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (cur.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(parts[i].c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || idx >= static_cast<long>(cur.size()))
        throw SceneError("--set " + path + ": '" + parts[i] + "' is not an index of a list of " +
                         std::to_string(cur.size()));
      next.reset(cur[idx]);
    } else {
      if (!cur[parts[i]].IsDefined()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[parts[i]]);
    }
    cur.reset(next);
  }
  const std::string& last = parts.back();
  if (cur.IsSequence()) {
    char* end = nullptr;
    const long idx = std::strtol(last.c_str(), &end, 10);
    if (*end != '\0' || idx < 0 || idx >= static_cast<long>(cur.size()))
      throw SceneError("--set " + path + ": '" + last + "' is not an index of a list of " +
                       std::to_string(cur.size()));
    cur[idx] = parsed;
  } else if (cur.IsMap() || cur.IsNull()) {
    cur[last] = parsed;
  } else {
    throw SceneError("--set " + path + ": the parent of '" + last + "' is not a mapping");
  }
}

PhaseProps readPhase(MapReader& r, int phase) {
  PhaseProps p;
  p.present = true;
  p.rho0 = r.number("rho0", std::nullopt, 0, kInf, true);
  p.mu = r.number("mu", std::nullopt, 0, kInf);
  p.gamma = r.number("gamma", phase == kLiquid ? 7.0 : 1.4, 1, 10);
  // `auto`: kAutoBackground alpha / h, set once surface_tension is read (NaN until then).
  const YAML::Node bg = r.child("background");
  p.background = bg.IsDefined() && bg.IsScalar() && bg.Scalar() == "auto" ? NAN : r.number("background", 0.0, 0, kInf);
  const bool hasC = r.has("c0"), hasP = r.has("P0");
  if (hasC == hasP)
    fail(r.key(hasC ? "P0" : "c0"), r.child(hasC ? "P0" : "c0"), "give exactly one of c0 or P0");
  if (hasC) {
    p.c0 = r.number("c0", std::nullopt, 0, kInf, true);
    p.P0 = p.rho0 * p.c0 * p.c0 / p.gamma;
  } else {
    p.P0 = r.number("P0", std::nullopt, 0, kInf, true);
    p.c0 = std::sqrt(p.gamma * p.P0 / p.rho0);
  }
  r.rejectUnknown();
  return p;
}

// A cap in a wedge: `at` on a vertex of a solid polygon where the fluid's side is
// narrower than 180 degrees; the exact drop there (exactWedgeCap). False if `at` is no vertex.
bool readWedgeCap(const Scene& s, MapReader& r, Body& b, const SurfacePiece& piece, double at) {
  const std::vector<Vec2>& v = piece.vertices();
  const Vec2 apex = piece.at(at);
  size_t k = 0;
  while (k < v.size() && (v[k] - apex).norm() > 1e-9 * (1 + piece.length())) ++k;
  if (k == v.size()) return false;
  const Vec2 back = v[(k + v.size() - 1) % v.size()] - apex, ahead = v[(k + 1) % v.size()] - apex;
  if (back.x() * ahead.y() - back.y() * ahead.x() < 0)  // a left turn along the surface: the solid's convex corner
    fail(r.key("at"), r.child("at"), "vertex " + std::to_string(k) + " is a convex corner of the solid; a cap sits on a flat face or in a wedge (a corner opening into the fluid)");
  const double phi = std::acos(std::clamp(back.normalized().dot(ahead.normalized()), -1.0, 1.0));
  const double t = b.thetaDeg * kPi / 180.0;
  const Cap cap = exactWedgeCap(b.area, phi, t);
  const double L = 0.5 * cap.wetted, a = 0.5 * phi;
  if (!(L <= std::min(back.norm(), ahead.norm())))
    fail(r.key("area"), r.child("area"), "the cap wets " + num(L) + " of each face of the wedge at vertex " + std::to_string(k) +
                                               ", longer than its faces (" + num(back.norm()) + ", " + num(ahead.norm()) + ")");
  if (L < 4 * s.dx) fail(r.key("area"), r.child("area"), "the cap wets " + num(L) + " of each face; at least 4 dx = " + num(4 * s.dx));
  b.capOn = Body::CapOn::Wedge;
  b.center = apex;
  b.wallNormal = (back.normalized() + ahead.normalized()).normalized();
  b.wedgeHalf = a, b.wedgeChord = L * std::cos(a), b.capBulge = cap.bulge;
  if (cap.bulge != 0.0) {  // the arc's centre on the bisector, its signed radius bulge * R
    const double psi = t + a - 0.5 * kPi;
    b.capRadius = cap.radius;
    b.capCentre = apex + (b.wedgeChord - cap.bulge * cap.radius * std::cos(psi)) * b.wallNormal;
  }
  b.radius = std::sqrt(2.0 * b.area / kPi);
  return true;
}

// A cap body (method.md 7): on a wall side, its base centred at `at` along that wall.
void readCap(const Scene& s, MapReader& r, Body& b) {
  std::vector<std::string> walls{sideName(kLeft), sideName(kRight), sideName(kBottom), sideName(kTop)};
  for (const Solid& solid : s.solids) walls.push_back(solid.key);
  const std::string wall = r.text("wall", std::string(sideName(kBottom)), walls);
  b.wall = -1;
  for (int side = 0; side < 4; ++side)
    if (wall == sideName(side)) b.wall = side;
  for (size_t k = 0; k < s.solids.size(); ++k)
    if (wall == s.solids[k].key) b.solid = static_cast<int>(k);
  if (b.wall >= 0 && !s.isWall(b.wall))
    fail(r.key("wall"), r.child("wall"), "the " + wall + " side is not a wall (no_slip or free_slip) in this scene");
  b.area = r.number("area", std::nullopt, 0, kInf, true);
  b.thetaDeg = r.number("theta_deg", std::nullopt, 0, 180, true, true);
  const double t = b.thetaDeg * kPi / 180.0;
  const double R = std::sqrt(b.area / (t - std::sin(t) * std::cos(t)));
  double across;  // room above the wall for the cap's height
  if (b.wall >= 0) {
    const bool alongX = b.wall == kBottom || b.wall == kTop;
    const double lo = alongX ? s.xmin : s.ymin, hi = alongX ? s.xmax : s.ymax;
    const double at = r.number("at", 0.5 * (lo + hi), lo, hi);
    b.wallNormal = b.wall == kLeft ? Vec2(1, 0) : b.wall == kRight ? Vec2(-1, 0) : b.wall == kBottom ? Vec2(0, 1) : Vec2(0, -1);
    const double surface = s.sideCoordinate(b.wall);
    b.center = alongX ? Vec2(at, surface) : Vec2(surface, at);
    across = alongX ? s.height() : s.width();
  } else if (s.solids[b.solid].surface.isCircle()) {  // on a cylinder: the exact drop there
    const SurfacePiece& piece = s.solids[b.solid].surface;
    const double at = r.number("at", std::nullopt, 0, piece.length());
    const SurfacePoint q = piece.closest(piece.at(at));
    const Cap cap = exactCylinderCap(b.area, piece.radius(), t);
    b.center = q.point, b.wallNormal = q.normal, b.capOn = Body::CapOn::Circle;
    b.capRadius = cap.radius;
    b.capCentre = piece.centre() + cylinderCapDistance(cap.radius, piece.radius(), t) * q.normal;
    b.radius = std::sqrt(2.0 * b.area / kPi);
    if (cap.wetted < 4 * s.dx)
      fail(r.key("area"), r.child("area"), "the cap's wetted arc " + num(cap.wetted) + " must be at least 4 dx = " + num(4 * s.dx));
    return;
  } else {  // on a solid: `at` is the surface coordinate (arc length) of the base's middle
    const SurfacePiece& piece = s.solids[b.solid].surface;
    const double at = r.number("at", std::nullopt, 0, piece.length());
    if (readWedgeCap(s, r, b, piece, at)) return;
    const SurfacePoint q = piece.closest(piece.at(at));
    b.center = q.point, b.wallNormal = q.normal;
    // Its base must lie on one flat face: the surface at both ends of the base is the line
    // through the middle.
    const double half = R * std::sin(t);
    for (double end : {at - half, at + half}) {
      const Vec2 e = piece.at(end);
      if (std::abs(q.normal.dot(e - q.point)) > 1e-9 * (1 + half) || std::abs((e - q.point).norm() - half) > 1e-9 * (1 + half))
        fail(r.key("at"), r.child("at"),
             "the cap's base (half-width " + num(half) + ") must lie on one flat face of " + wall);
    }
    across = kInf;
  }
  b.capRadius = R;
  b.capCentre = b.center - R * std::cos(t) * b.wallNormal;
  b.radius = std::sqrt(2.0 * b.area / kPi);
  const double height = R * (1 - std::cos(t));
  if (height > across)
    fail(r.key("area"), r.child("area"),
         "the cap is " + num(height) + " high at theta_deg = " + num(b.thetaDeg) + ": more than the domain's " + num(across));
  if (R * std::sin(t) < 2 * s.dx)
    fail(r.key("area"), r.child("area"),
         "the cap's base half-width " + num(R * std::sin(t)) + " must be at least 2 dx = " + num(2 * s.dx));
}

// A body with `phase: solid`: a polygon (vertices counter-clockwise), a box or a
// circle, inside the domain and a kernel support away from its periodic and symmetry sides
// (their images carry no wall particles), no feature under 2 dx.
std::vector<Solid> readSolid(const Scene& s, MapReader& r, const std::string& shape, const std::string& key) {
  Solid solid;
  solid.key = key;
  solid.noSlip = r.text("wall", std::string("no_slip"), {"no_slip", "free_slip"}) == "no_slip";
  std::vector<SurfacePiece> pillars;  // a pillars row: one box each, standing on the floor
  try {
    if (shape == "pillars") {
      if (!s.isWall(kBottom)) fail(r.key("shape"), r.child("shape"), "pillars stand on the bottom side, which is not a wall here");
      const double width = r.number("width", std::nullopt, 2 * s.dx, kInf);
      const double gap = r.number("gap", std::nullopt, 2 * s.dx, kInf);
      const double height = r.number("height", std::nullopt, 2 * s.dx, kInf);
      const double from = r.number("from", std::nullopt, s.xmin, s.xmax);
      const double to = r.number("to", std::nullopt, from + width, s.xmax);
      for (double x = from; x + width <= to * (1 + 1e-12); x += width + gap)
        pillars.push_back(SurfacePiece::polygon(
            {Vec2(x, s.ymin), Vec2(x + width, s.ymin), Vec2(x + width, s.ymin + height), Vec2(x, s.ymin + height)}));
      solid.surface = pillars.front();
    } else if (shape == "circle") {
      const Vec2 c = r.vec2("center", std::nullopt);
      const double radius = r.number("radius", std::nullopt, 0, kInf, true);
      if (radius < 2 * s.dx) fail(r.key("radius"), r.child("radius"), "must be at least 2 dx = " + num(2 * s.dx));
      solid.surface = SurfacePiece::circle(c, radius);
    } else {
      std::vector<Vec2> v;
      if (shape == "box") {
        const Vec2 a = r.vec2("min", std::nullopt), b = r.vec2("max", std::nullopt);
        if (b.x() - a.x() < 2 * s.dx || b.y() - a.y() < 2 * s.dx)
          fail(r.key("max"), r.child("max"), "must be at least 2 dx = " + num(2 * s.dx) + " above min in x and y");
        v = {a, Vec2(b.x(), a.y()), b, Vec2(a.x(), b.y())};
      } else {
        const YAML::Node n = r.child("vertices");
        if (!n.IsDefined() || n.IsNull()) fail(r.key("vertices"), n, "required key is missing ([[x, y], ...], counter-clockwise)");
        if (!n.IsSequence()) fail(r.key("vertices"), n, "must be a list of [x, y] points, counter-clockwise");
        for (size_t i = 0; i < n.size(); ++i) {
          const YAML::Node p = n[i];
          const std::string k = r.key("vertices") + "." + std::to_string(i);
          if (!p.IsSequence() || p.size() != 2) fail(k, p, "must be a list of two numbers [x, y]");
          v.emplace_back(MapReader::toNumber(p[0], k), MapReader::toNumber(p[1], k));
          if (!v.back().allFinite()) fail(k, p, "must be finite");
        }
      }
      // Turned by rotate_deg (counter-clockwise) about `about` (default: the vertices' mean).
      Vec2 mean = Vec2::Zero();
      for (const Vec2& p : v) mean += p / double(v.size());
      const double turn = r.number("rotate_deg", 0.0, -360, 360) * kPi / 180.0;
      const Vec2 about = r.vec2("about", mean);
      const Eigen::Rotation2Dd rot(turn);
      for (Vec2& p : v) p = about + rot * (p - about);
      for (size_t i = 0; i < v.size(); ++i)
        if ((v[(i + 1) % v.size()] - v[i]).norm() < s.dx)
          fail(r.key(shape == "box" ? "max" : "vertices"), r.child(shape == "box" ? "max" : "vertices"),
               "edge " + std::to_string(i) + " is " + num((v[(i + 1) % v.size()] - v[i]).norm()) +
                   " long, under dx = " + num(s.dx));
      solid.surface = SurfacePiece::polygon(std::move(v));
    }
  } catch (const std::invalid_argument& e) {
    fail(r.key(shape == "polygon" ? "vertices" : "shape"), r.child(shape == "polygon" ? "vertices" : "shape"), e.what());
  }
  // The body's bounding box (a pillars row: all its pillars').
  Vec2 lo = solid.surface.lo(), hi = solid.surface.hi();
  for (const SurfacePiece& p : pillars) lo = lo.cwiseMin(p.lo()), hi = hi.cwiseMax(p.hi());
  if (lo.x() < s.xmin || hi.x() > s.xmax || lo.y() < s.ymin || hi.y() > s.ymax)
    fail(solid.key, r.child("shape"),
         "the body [" + num(lo.x()) + ", " + num(hi.x()) + "] x [" + num(lo.y()) + ", " + num(hi.y()) +
             "] must lie inside the domain [" + num(s.xmin) + ", " + num(s.xmax) + "] x [" + num(s.ymin) + ", " +
             num(s.ymax) + "]");
  solid.thetaDeg = r.number("theta_deg", std::nan(""), 0, 180, true, true);
  if (r.has("theta_a_deg") != r.has("theta_r_deg")) {
    const std::string missing = r.has("theta_a_deg") ? "theta_r_deg" : "theta_a_deg";
    fail(r.key(missing), r.child(missing), "required key is missing: a body's hysteresis pair is theta_a_deg and theta_r_deg together");
  }
  solid.thetaADeg = r.number("theta_a_deg", std::nan(""), 0, 180, true, true);
  solid.thetaRDeg = r.number("theta_r_deg", std::nan(""), 0, 180, true, true);
  if (solid.thetaRDeg > solid.thetaADeg)
    fail(r.key("theta_r_deg"), r.child("theta_r_deg"), "must not exceed theta_a_deg = " + num(solid.thetaADeg));
  if (solid.ownHysteresis() && (!std::isnan(solid.thetaDeg) || r.has("segments")))
    fail(r.key("theta_a_deg"), r.child("theta_a_deg"), "a body takes theta_deg / segments (static law) or theta_a_deg / theta_r_deg (hysteresis), not both");
  if (r.has("segments") && !pillars.empty())
    fail(r.key("segments"), r.child("segments"), "a pillars row takes one theta_deg (each pillar has its own surface coordinate)");
  if (r.has("segments")) {
    const YAML::Node list = r.child("segments");
    if (!list.IsSequence()) fail(r.key("segments"), list, "must be a list of {from, to, theta_deg}");
    for (size_t i = 0; i < list.size(); ++i) {
      MapReader g(list[i], r.key("segments") + "." + std::to_string(i));
      const double L = solid.surface.length();
      Solid::Segment seg;
      seg.from = g.number("from", std::nullopt, 0, L);
      seg.to = g.number("to", std::nullopt, 0, L);
      if (seg.to <= seg.from)
        fail(g.key("to"), g.child("to"), "must exceed from = " + num(seg.from) + " (the surface coordinate runs 0 to " + num(L) + ")");
      seg.thetaDeg = g.number("theta_deg", std::nullopt, 0, 180, true, true);
      g.rejectUnknown();
      solid.segments.push_back(seg);
    }
  }
  const double support = kernelSupportInH(s.kernel) * s.h();
  const double gap[4] = {lo.x() - s.xmin, s.xmax - hi.x(), lo.y() - s.ymin, s.ymax - hi.y()};
  for (int side = 0; side < 4; ++side)
    if (!s.isWall(side) && gap[side] < support)
      fail(solid.key, r.child("shape"),
           "the body comes within " + num(gap[side]) + " of the " + sideName(side) + " side (" +
               (s.boundary[side] == BoundaryType::Periodic ? "periodic" : "symmetry") +
               "): keep it a kernel support (" + num(support) + ") away, or make that side a wall");
  if (pillars.empty()) return {solid};
  std::vector<Solid> row;
  for (const SurfacePiece& p : pillars) {
    row.push_back(solid);
    row.back().surface = p;
  }
  return row;
}

Scene buildScene(const YAML::Node& root) {
  Scene s;
  MapReader top(root, "");
  s.name = top.has("name") ? top.child("name").Scalar() : "unnamed";

  {
    MapReader d(top.child("domain"), "domain");
    s.xmin = d.number("xmin", 0.0, -kInf, kInf);
    s.xmax = d.number("xmax", std::nullopt, s.xmin, kInf, true);
    s.ymin = d.number("ymin", 0.0, -kInf, kInf);
    s.ymax = d.number("ymax", std::nullopt, s.ymin, kInf, true);
    d.rejectUnknown();
  }
  {
    MapReader r(top.child("resolution"), "resolution");
    const double minSide = std::min(s.width(), s.height());
    s.dx = r.number("dx", std::nullopt, 0, minSide / 4, true);
    s.kernel = kernelTypeFromName(
        r.text("kernel", std::string("quintic"), {"quintic", "wendland_c2", "wendland_c4"}));
    s.hOverDx = r.number("h_over_dx", 1.0, 0.5, 5.0);
    s.sortInterval = static_cast<int>(r.number("sort_interval", 100.0, 1, 1e6));
    s.skin = r.number("skin", 0.05, 0, 1);
    s.backgroundForce = r.text("background_force", std::string("momentum"), {"momentum", "transport"}) == "transport"
                            ? Scene::BackgroundForce::Transport
                            : Scene::BackgroundForce::Momentum;
    r.rejectUnknown();
    // The particles sit on one lattice, walls included: each side must hold whole cells.
    for (const auto& [name, length] : {std::pair<const char*, double>{"width", s.width()}, {"height", s.height()}})
      if (std::abs(length / s.dx - std::round(length / s.dx)) > 1e-6)
        fail(r.key("dx"), r.child("dx"),
             std::string("the domain ") + name + " " + num(length) + " must be a whole multiple of dx");
    const double sites = std::round(s.width() / s.dx) * std::round(s.height() / s.dx);
    if (sites > kMaxLatticeSites)
      fail(r.key("dx"), r.child("dx"),
           "gives " + num(sites) + " particles over the domain, more than the " + num(kMaxLatticeSites) +
               " allowed (memory)");
  }
  {
    MapReader b(top.child("boundaries"), "boundaries");
    const std::vector<std::string> kinds{"no_slip", "free_slip", "symmetry", "periodic"};
    for (int side = 0; side < 4; ++side)
      s.boundary[side] = boundaryFromName(b.text(sideName(side), std::nullopt, kinds));
    b.rejectUnknown();
    for (int axis = 0; axis < 2; ++axis) {
      const bool lo = s.boundary[2 * axis] == BoundaryType::Periodic;
      const bool hi = s.boundary[2 * axis + 1] == BoundaryType::Periodic;
      if (lo != hi)
        fail(b.key(sideName(lo ? 2 * axis + 1 : 2 * axis)), b.child(sideName(lo ? 2 * axis + 1 : 2 * axis)),
             std::string("must be periodic too: ") + sideName(lo ? 2 * axis : 2 * axis + 1) + " is periodic");
      const double length = axis == 0 ? s.width() : s.height();
      const double support = kernelSupportInH(s.kernel) * s.h();
      if (lo && std::abs(length / s.dx - std::round(length / s.dx)) > 1e-6)
        fail(b.key(sideName(2 * axis)), b.child(sideName(2 * axis)),
             "periodic needs the domain length " + num(length) + " to be a multiple of dx " + num(s.dx));
      if (lo && length < 2 * support)
        fail(b.key(sideName(2 * axis)), b.child(sideName(2 * axis)),
             "periodic needs the domain length " + num(length) + " >= twice the kernel support " +
                 num(support));
    }
  }
  // gas: none - a free-surface liquid (Solver.hpp): the gas's region is empty, and phases.gas,
  // if given, is not used, so that `--set gas=none` turns any two-phase scene into one.
  s.freeSurface = top.text("gas", std::string("particles"), {"particles", "none"}) == "none";
  {
    MapReader ph(top.child("phases"), "phases");
    for (int phase : {kLiquid, kGas}) {
      if (!ph.has(phaseName(phase))) continue;
      MapReader r(ph.child(phaseName(phase)), ph.key(phaseName(phase)));
      s.phases[phase] = readPhase(r, phase);
    }
    ph.rejectUnknown();
    if (!s.phases[kLiquid].present && !s.phases[kGas].present)
      fail("phases", top.child("phases"), "define at least one of liquid, gas");
    if (s.freeSurface) {
      if (!s.phases[kLiquid].present) fail("gas", top.child("gas"), "none needs phases.liquid (a free-surface liquid)");
      s.phases[kGas] = PhaseProps{};
      s.phases[kGas].rho0 = 0.0, s.phases[kGas].present = false;
      // The outside is at p = 0: a background pressure would push the surface particles out.
      s.liquidBackgroundDropped = s.phases[kLiquid].background;
      s.phases[kLiquid].background = 0.0;
    }
  }
  auto definedPhase = [&](MapReader& r, const std::string& k, std::optional<std::string> def,
                          bool allowNone) {
    std::vector<std::string> allowed{"liquid", "gas"};
    if (allowNone) allowed.push_back("none");
    const std::string name = r.text(k, def, allowed);
    if (name == "none") return -1;
    if (name == "gas" && s.freeSurface) return -1;  // the gas's region is left empty
    const int phase = phaseFromName(name);
    if (!s.phases[phase].present) fail(r.key(k), r.child(k), "phase is not defined under phases");
    return phase;
  };
  s.fillPhase = definedPhase(top, "fill", std::string("none"), true);
  if (top.has("bodies")) {
    const YAML::Node list = top.child("bodies");
    if (!list.IsSequence()) fail("bodies", list, "must be a list");
    for (size_t i = 0; i < list.size(); ++i) {
      MapReader r(list[i], "bodies." + std::to_string(i));
      Body b;
      const std::string shape = r.text("shape", std::nullopt, {"circle", "box", "cap", "polygon", "pillars"});
      if (r.has("phase") && r.child("phase").IsScalar() && r.child("phase").Scalar() == "solid") {
        r.text("phase", std::nullopt, {"solid"});
        if (shape == "cap") fail(r.key("shape"), r.child("shape"), "a solid is a circle, box, polygon or pillars row");
        for (Solid& solid : readSolid(s, r, shape, "bodies." + std::to_string(i))) s.solids.push_back(std::move(solid));
        r.rejectUnknown();
        continue;
      }
      if (shape == "polygon" || shape == "pillars") fail(r.key("shape"), r.child("shape"), "a " + shape + " body must be phase: solid");
      b.shape = shape == "circle" ? Body::Shape::Circle : shape == "cap" ? Body::Shape::Cap : Body::Shape::Box;
      b.phase = definedPhase(r, "phase", std::nullopt, false);
      b.velocity = r.vec2("velocity", Vec2::Zero());
      if (b.shape == Body::Shape::Circle) {
        b.center = r.vec2("center", std::nullopt);
        b.radius = r.number("radius", std::nullopt, 0, kInf, true);
        const Vec2 c = b.center;
        if (c.x() < s.xmin || c.x() > s.xmax || c.y() < s.ymin || c.y() > s.ymax)
          fail(r.key("center"), r.child("center"),
               "drop centre must lie inside the domain [" + num(s.xmin) + ", " + num(s.xmax) + "] x [" +
                   num(s.ymin) + ", " + num(s.ymax) + "]");
        if (b.radius < 2 * s.dx)
          fail(r.key("radius"), r.child("radius"), "must be at least 2 dx = " + num(2 * s.dx));
      } else if (b.shape == Body::Shape::Cap) {
        readCap(s, r, b);
      } else {
        b.lo = r.vec2("min", std::nullopt);
        b.hi = r.vec2("max", std::nullopt);
        if (b.hi.x() <= b.lo.x() || b.hi.y() <= b.lo.y())
          fail(r.key("max"), r.child("max"), "must be above min in x and y");
        if (b.hi.x() <= s.xmin || b.lo.x() >= s.xmax || b.hi.y() <= s.ymin || b.lo.y() >= s.ymax)
          fail(r.key("min"), r.child("min"), "box does not overlap the domain");
      }
      r.rejectUnknown();
      s.bodies.push_back(b);
    }
  }
  if (s.fillPhase < 0 && s.bodies.empty()) fail("bodies", top.child("bodies"), "no fluid: give bodies or a fill phase");
  if (s.freeSurface && s.fillPhase != kLiquid &&
      std::none_of(s.bodies.begin(), s.bodies.end(), [](const Body& b) { return b.phase == kLiquid; }))
    fail("gas", top.child("gas"), "none leaves no fluid: give a liquid body or fill: liquid");
  // A fluid body may not reach into a solid (the fill may: the solid takes its place). Tested
  // on the lattice the solver fills, with dx / 2 of slack for a cap standing on a face.
  const int nx = static_cast<int>(std::lround(s.width() / s.dx)), ny = static_cast<int>(std::lround(s.height() / s.dx));
  for (size_t b = 0; b < s.bodies.size(); ++b)
    for (size_t k = 0; k < s.solids.size(); ++k) {
      const Solid& solid = s.solids[k];
      if (s.bodies[b].capOn == Body::CapOn::Circle && s.bodies[b].solid == static_cast<int>(k)) continue;  // wraps its cylinder by design
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const Vec2 p(s.xmin + (i + 0.5) * s.dx, s.ymin + (j + 0.5) * s.dx);
          if (solid.surface.near(p, 0.0) && s.bodies[b].contains(p) && solid.surface.distance(p) < -0.5 * s.dx)
            throw SceneError("scene: bodies: a " + std::string(phaseName(s.bodies[b].phase)) +
                             " body overlaps the solid " + solid.key + " at (" + num(p.x()) + ", " + num(p.y()) +
                             "); fluid bodies must lie outside solids");
        }
    }
  s.gravity = top.vec2("gravity", Vec2::Zero());
  if (top.has("surface_tension")) {
    MapReader st(top.child("surface_tension"), "surface_tension");
    s.surfaceTension.on = true;
    s.surfaceTension.alpha = st.number("alpha", std::nullopt, 0, kInf, true);
    s.surfaceTension.tensor = st.text("tensor", std::string("lafaurie"), {"lafaurie", "hu_adams"}) == "hu_adams"
                                  ? SurfaceTensionProps::Tensor::HuAdams
                                  : SurfaceTensionProps::Tensor::Lafaurie;
    const std::string form = st.text("form", std::string(s.freeSurface ? "curvature" : "stress"), {"stress", "curvature"});
    if (form == "stress" && s.freeSurface)
      fail(st.key("form"), st.child("form"), "a free surface (gas: none) has no outer half of the band to carry the stress; use curvature");
    if (form == "curvature" && st.has("tensor"))
      fail(st.key("tensor"), st.child("tensor"), "applies to form: stress only (curvature has no tensor)");
    s.surfaceTension.form = form == "curvature" ? SurfaceTensionProps::Form::Curvature : SurfaceTensionProps::Form::Stress;
    st.rejectUnknown();
    if (!s.phases[kLiquid].present || (!s.phases[kGas].present && !s.freeSurface))
      fail("surface_tension", top.child("surface_tension"), "needs both phases, liquid and gas (or gas: none)");
  }
  // `auto` backgrounds (NaN from readPhase), now that alpha is known; with gas: none the
  // liquid's was set aside (liquidBackgroundDropped) and is resolved there.
  for (const auto& [phase, b] : {std::pair<int, double*>{kLiquid, &s.phases[kLiquid].background},
                                 {kGas, &s.phases[kGas].background},
                                 {kLiquid, &s.liquidBackgroundDropped}}) {
    if (!std::isnan(*b)) continue;
    if (!s.surfaceTension.on)
      throw SceneError("scene: phases." + std::string(phaseName(phase)) + ".background = 'auto': needs surface_tension (auto is " +
                       num(kAutoBackground) + " alpha / h); give a number >= 0 instead");
    *b = kAutoBackground * s.surfaceTension.alpha / s.h();
  }
  if (s.backgroundForce == Scene::BackgroundForce::Transport) {
    const YAML::Node key = top.child("resolution")["background_force"];
    if (s.freeSurface)
      fail("resolution.background_force", key, "needs two phases (gas: none has no background pressure)");
    const double bl = s.phases[kLiquid].background, bg = s.phases[kGas].background;
    if (s.phases[kLiquid].present && s.phases[kGas].present && bl != bg)
      fail("resolution.background_force", key,
           "needs one background pressure for both phases (phases.liquid.background = " + num(bl) +
               ", phases.gas.background = " + num(bg) + ")");
  }
  if (top.has("wetting")) {
    MapReader w(top.child("wetting"), "wetting");
    WettingProps& wp = s.wetting;
    const std::string model = w.text("model", std::nullopt, {"none", "three_phase", "corrected"});
    wp.model = model == "three_phase" ? WettingProps::Model::ThreePhase
               : model == "corrected" ? WettingProps::Model::Corrected
                                      : WettingProps::Model::None;
    if (wp.model != WettingProps::Model::None && !s.surfaceTension.on)
      fail(w.key("model"), w.child("model"), "a wetting model needs the surface_tension section");
    // Both models' keys may stand in one file; `model` picks which apply.
    if (wp.model == WettingProps::Model::ThreePhase && s.freeSurface)
      fail(w.key("model"), w.child("model"), "three_phase needs the gas (alpha_sg); with gas: none use corrected");
    if (wp.model == WettingProps::Model::ThreePhase && s.surfaceTension.form == SurfaceTensionProps::Form::Curvature)
      fail(w.key("model"), w.child("model"), "three_phase needs the walls' stress tensors (surface_tension.form: stress)");
    const bool three = wp.model == WettingProps::Model::ThreePhase;
    const bool corrected = wp.model == WettingProps::Model::Corrected;
    wp.alphaSL = w.number("alpha_sl", three ? std::nullopt : std::optional<double>(0.0), 0, kInf);
    wp.alphaSG = w.number("alpha_sg", three ? std::nullopt : std::optional<double>(0.0), 0, kInf);
    if (three && std::abs(wp.alphaSG - wp.alphaSL) > s.surfaceTension.alpha)
      fail(w.key("alpha_sl"), w.child("alpha_sl"),
           "Young's law needs |alpha_sg - alpha_sl| <= alpha_lg = " + num(s.surfaceTension.alpha));
    const std::string closure = w.text("closure", std::string("line_force"), {"eq12", "line_force"});
    wp.closure = closure == "line_force" ? WettingProps::Closure::LineForce : WettingProps::Closure::Eq12;
    const std::string law =
        w.text("angle_law", std::string("static"), {"static", "kistler", "hysteresis", "kistler_hysteresis"});
    wp.law = law == "kistler"               ? WettingProps::AngleLaw::Kistler
             : law == "hysteresis"         ? WettingProps::AngleLaw::Hysteresis
             : law == "kistler_hysteresis" ? WettingProps::AngleLaw::KistlerHysteresis
                                           : WettingProps::AngleLaw::Static;
    if (wp.law != WettingProps::AngleLaw::Static && !corrected)
      fail(w.key("angle_law"), w.child("angle_law"), "the " + law + " law needs model: corrected");
    if (wp.hysteresis() && wp.closure != WettingProps::Closure::LineForce)
      fail(w.key("angle_law"), w.child("angle_law"),
           "the " + law + " law needs closure: line_force (eq. 12 cannot hold a line between theta_r and theta_a)");
    const bool kistler = wp.law == WettingProps::AngleLaw::Kistler;
    const bool hyst = wp.hysteresis();
    wp.thetaEDeg = w.number("theta_e_deg", kistler ? std::nullopt : std::optional<double>(90.0), 0, 180, true, true);
    wp.thetaADeg = w.number("theta_a_deg", hyst ? std::nullopt : std::optional<double>(90.0), 0, 180, true, true);
    wp.thetaRDeg = w.number("theta_r_deg", hyst ? std::nullopt : std::optional<double>(90.0), 0, 180, true, true);
    wp.pinningStiffness = w.number("pinning_stiffness", 0.25, 0, 10, true);
    if (hyst && wp.thetaRDeg > wp.thetaADeg)
      fail(w.key("theta_r_deg"), w.child("theta_r_deg"),
           "the receding angle must not exceed theta_a_deg = " + num(wp.thetaADeg));
    // Under the dynamic law theta_D starts at theta_e (the line is at rest); under hysteresis
    // theta_deg is unused (each line's angle comes from its pinning force).
    wp.thetaDeg = w.number("theta_deg", corrected && !kistler && !hyst ? std::nullopt
                                                                       : std::optional<double>(kistler ? wp.thetaEDeg : 90.0),
                           0, 180, true, true);
    wp.normalCorrection = w.flag("normal_correction", true);
    wp.gradCCorrection = w.flag("gradc_correction", true);
    wp.contactLayers = static_cast<int>(w.number("contact_layers", 2.0, 1, 4));
    wp.contactWidth = w.number("contact_width", 1.0, 0.5, 10);
    wp.speedWindow = w.number("speed_window", 0.0, 0, kInf);  // 0: 2% of time.end
    // The line force needs the walls' own stress band (WallStress::Colour); eq. 12 the mirror.
    const std::string ws = w.text("wall_stress", std::string(wp.closure == WettingProps::Closure::LineForce ? "colour" : "mirror"),
                                  {"mirror", "zero", "colour"});
    wp.wallStress = ws == "zero" ? WettingProps::WallStress::Zero
                    : ws == "colour" ? WettingProps::WallStress::Colour
                                     : WettingProps::WallStress::Mirror;
    const std::string on = w.text("line_force_on", std::string("fluid"), {"fluid", "liquid"});
    wp.lineForceOn = on == "liquid" ? WettingProps::LineForceOn::Liquid : WettingProps::LineForceOn::Fluid;
    wp.lineForceReach = w.number("line_force_reach", on == "liquid" ? 2.0 : 1.0, 1, 3);
    for (const char* key : {"line_force_on", "line_force_reach"})
      if (w.has(key) && wp.closure != WettingProps::Closure::LineForce)
        fail(w.key(key), w.child(key), "it sets where the line force acts: it needs closure: line_force");
    wp.bandScaling = w.flag("band_scaling", false);
    if (wp.bandScaling && wp.closure == WettingProps::Closure::LineForce)
      fail(w.key("band_scaling"), w.child("band_scaling"), "band scaling acts on eq. 12's normals: it needs closure: eq12");
    w.rejectUnknown();
  }
  for (const Solid& solid : s.solids)
    if (solid.ownWettability() &&
        (s.wetting.model != WettingProps::Model::Corrected || s.wetting.law != WettingProps::AngleLaw::Static))
      throw SceneError("scene: " + solid.key + ": a body's own theta_deg or segments need wetting.model corrected with angle_law static");
  for (const Solid& solid : s.solids)
    if (solid.ownHysteresis() &&
        (s.wetting.model != WettingProps::Model::Corrected || s.wetting.law != WettingProps::AngleLaw::Hysteresis))
      throw SceneError("scene: " + solid.key + ": a body's own theta_a_deg / theta_r_deg need wetting.model corrected with angle_law hysteresis");
  if (top.has("velocity_field")) {
    MapReader vf(top.child("velocity_field"), "velocity_field");
    VelocityField& f = s.velocityField;
    const bool exact = vf.text("type", std::nullopt, {"mode2_eq14", "mode2_exact"}) == "mode2_exact";
    f.on = true;
    f.center = vf.vec2("center", std::nullopt);
    f.atTime = vf.number("at_time", 0.0, 0, kInf);
    if (!exact) {
      f.V0 = vf.number("V0", std::nullopt, -kInf, kInf);
      f.r0 = vf.number("r0", std::nullopt, 0, kInf, true);
    } else {
      f.type = VelocityField::Type::Mode2Exact;
      f.amplitude = vf.number("amplitude", std::nullopt, 0, 0.5, true);
      const Body* drop = s.drop();
      const PhaseProps &in = s.phases[kLiquid], &out = s.phases[kGas];
      if (!drop || drop->shape != Body::Shape::Circle)
        fail(vf.key("type"), vf.child("type"), "mode2_exact needs a circular liquid body (the drop)");
      if (!out.present || !(in.mu > 0.0) || !(out.mu > 0.0) || !s.surfaceTension.on)
        fail(vf.key("type"), vf.child("type"), "mode2_exact needs surface_tension and both phases with mu > 0");
      f.mode = dropModeField(2, s.surfaceTension.alpha, in.rho0, in.mu, out.rho0, out.mu, drop->radius);
      if (!std::isfinite(f.mode.s.real()))
        fail(vf.key("type"), vf.child("type"), "mode2_exact: this drop has no damped oscillation (overdamped)");
    }
    vf.rejectUnknown();
  }
  {
    MapReader t(top.child("time"), "time");
    const YAML::Node dt = t.child("dt");
    if (dt.IsScalar() && dt.Scalar() == "adaptive") {
      s.fixedDt.reset();
    } else {
      s.fixedDt = t.number("dt", std::nullopt, 0, 1, true);
    }
    s.endTime = t.number("end", std::nullopt, 0, kInf, true);
    if (t.has("rest")) {
      MapReader r(t.child("rest"), "time.rest");
      s.restKineticEnergy = r.number("kinetic_energy", NAN, 0, kInf, true);
      s.restSpreadDrift = r.number("spread_drift", NAN, 0, kInf, true);
      s.restHold = r.number("hold", std::nullopt, 0, kInf, true);
      r.rejectUnknown();
      if (!s.stopsAtRest()) fail("time.rest", t.child("rest"), "give kinetic_energy, spread_drift or both");
      if (!std::isnan(s.restSpreadDrift) && !s.drop())
        fail("time.rest.spread_drift", r.child("spread_drift"), "needs a drop (a liquid circle or cap) whose base it follows");
    }
    t.rejectUnknown();
  }
  if (top.has("output")) {
    MapReader o(top.child("output"), "output");
    s.outputInterval = o.number("interval", s.endTime / 100, 0, kInf, true);
    s.frameInterval = o.number("frame_interval", s.outputInterval * 10, 0, kInf, true);
    s.writeFrames = o.flag("frames", true);
    o.rejectUnknown();
  } else {
    s.outputInterval = s.endTime / 100;
    s.frameInterval = s.endTime / 10;
  }
  top.rejectUnknown();
  return s;
}

}  // namespace

// Paper eq. 14, V_y with the minus sign that makes the field divergence-free and mode 2
// (stretch in x, squeeze in y), as method.md 5 explains.
Vec2 VelocityField::operator()(const Vec2& p, int phase) const {
  // eta0 = i amplitude R: eta(t) = Re(eta0 exp(s t)) is 0 at t = 0 (the drop is circular).
  if (type == Type::Mode2Exact) return mode.velocity(p - center, phase == kLiquid, {0.0, amplitude * mode.R});
  if (phase != kLiquid) return Vec2::Zero();
  const double x = p.x() - center.x(), y = p.y() - center.y(), r = std::hypot(x, y);
  if (r == 0.0) return Vec2::Zero();
  const double e = std::exp(-r / r0);
  return {V0 * (x / r0) * (1 - y * y / (r0 * r)) * e, -V0 * (y / r0) * (1 - x * x / (r0 * r)) * e};
}

std::pair<std::string, std::string> parseOverride(const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set '" + item + "': expected key=value, e.g. phases.liquid.mu=0.1");
  return {item.substr(0, eq), item.substr(eq + 1)};
}

Scene loadSceneText(const std::string& yamlText, const Overrides& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yamlText);
  } catch (const YAML::Exception& e) {
    throw SceneError("scene: not valid YAML: " + std::string(e.what()));
  }
  if (!root.IsMap()) throw SceneError("scene: the top level must be a mapping of keys");
  for (const auto& [k, v] : overrides) applyOverride(root, k, v);
  Scene s;
  try {
    s = buildScene(root);
  } catch (const std::invalid_argument& e) {
    throw SceneError(std::string("scene: ") + e.what());
  } catch (const YAML::Exception& e) {
    throw SceneError(std::string("scene: ") + e.what());
  }
  YAML::Emitter out;
  out << root;
  s.text = out.c_str();
  return s;
}

Scene loadSceneFile(const std::string& path, const Overrides& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError("scene: cannot read file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return loadSceneText(ss.str(), overrides);
}

std::string backgroundNote(const Scene& scene) {
  if (scene.freeSurface) {
    std::string note =
        "gas: none (the free-surface liquid) is experimental: it meets the two-phase results for drops at rest or "
        "relaxing on a wall at coarse resolution (relax60 at 0.5/30); finer ones over-spread or blow up, and so do "
        "impacts at h = dx (the water impact finishes at h = 1.3 dx; bench/RESULTS.md, free-surface liquid)";
    if (scene.liquidBackgroundDropped > 0.0)
      note += "; phases.liquid.background = " + num(scene.liquidBackgroundDropped) + " is not used (a free surface is at p = 0)";
    return note;
  }
  if (!scene.surfaceTension.on || scene.freeSurface) return "";
  const double scale = scene.surfaceTension.alpha / scene.h();
  for (int ph : {kLiquid, kGas}) {
    const PhaseProps& p = scene.phases[ph];
    if (!p.present || p.background >= scale) continue;
    return "phases." + std::string(phaseName(ph)) + ".background = " + num(p.background) +
           " is below the surface-stress scale alpha / h = " + num(scale) +
           ": the interface opens at this resolution (spurious currents, a weaker Laplace jump); use at least " +
           num(kAutoBackground * scale) + " (" + num(kAutoBackground) + " alpha / h, `background: auto`)";
  }
  return "";
}

std::string kernelNote(const Scene& scene) {
  // The quintic spline's |dW/dq| is largest at q = 0.759 (the root of d2W/dq2 in [0, 1]).
  // Nearer than that a pair's repulsion weakens as the two close: with the lattice's nearest
  // neighbours at q = dx / h < 0.759 particles fall together in pairs (the pairing
  // instability, Price 2012, J. Comput. Phys. 231; Dehnen & Aly 2012, MNRAS 425). Wendland
  // kernels, whose Fourier transforms are non-negative, do not pair at any width.
  constexpr double kQuinticGradientPeak = 0.759;
  if (scene.kernel != KernelType::QuinticSpline || 1.0 / scene.hOverDx >= kQuinticGradientPeak) return "";
  return "resolution.h_over_dx = " + num(scene.hOverDx) + " with kernel quintic puts the nearest neighbours at q = " +
         num(1.0 / scene.hOverDx) + ", inside the kernel gradient's peak (q = " + num(kQuinticGradientPeak) +
         "): particles fall together in " +
         "pairs over a long run (the pairing instability); use h_over_dx <= " + num(1.0 / kQuinticGradientPeak) +
         " or kernel wendland_c4";
}

}  // namespace droplet_sph
