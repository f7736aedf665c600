#include "droplet_sph/core/Surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace droplet_sph {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 turnLeft(const Vec2& v) { return {-v.y(), v.x()}; }  // +90 degrees

// Whether segments ab and cd cross (touching ends of adjacent edges excluded by the caller).
bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Even-odd rule: p inside the polygon.
bool inside(const std::vector<Vec2>& v, const Vec2& p) {
  bool in = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y()))
      in = !in;
  }
  return in;
}

std::string point(const Vec2& p) { return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")"; }

}  // namespace

SurfacePiece SurfacePiece::polygon(std::vector<Vec2> vertices) {
  const size_t n = vertices.size();
  if (n < 3) throw std::invalid_argument("polygon: " + std::to_string(n) + " vertices, need at least 3");
  double area2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = vertices[i], &b = vertices[(i + 1) % n];
    if ((b - a).norm() == 0.0) throw std::invalid_argument("polygon: vertex " + std::to_string(i) + " " + point(a) + " is repeated");
    area2 += cross(a, b);
  }
  if (area2 <= 0.0) throw std::invalid_argument("polygon: vertices are clockwise (or the area is zero); give them counter-clockwise");
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segmentsCross(vertices[i], vertices[(i + 1) % n], vertices[j], vertices[(j + 1) % n]))
        throw std::invalid_argument("polygon: edges " + std::to_string(i) + " and " + std::to_string(j) + " cross");
    }
  SurfacePiece s;
  s.lo_ = s.hi_ = vertices[0];
  for (const Vec2& v : vertices) s.lo_ = s.lo_.cwiseMin(v), s.hi_ = s.hi_.cwiseMax(v);
  s.vertices_ = std::move(vertices);
  s.start_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    s.start_[i] = s.length_;
    s.length_ += (s.vertices_[(i + 1) % n] - s.vertices_[i]).norm();
  }
  return s;
}

SurfacePiece SurfacePiece::circle(const Vec2& centre, double radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("circle: radius " + std::to_string(radius) + ", must be > 0");
  SurfacePiece s;
  s.kind_ = Kind::Circle;
  s.centre_ = centre;
  s.radius_ = radius;
  s.lo_ = centre - Vec2(radius, radius), s.hi_ = centre + Vec2(radius, radius);
  s.length_ = 2 * kPi * radius;
  return s;
}

SurfacePiece SurfacePiece::halfPlane(const Vec2& origin, const Vec2& normal, const Vec2& tangent) {
  if (std::abs(normal.norm() - 1.0) > 1e-12 || std::abs(tangent.norm() - 1.0) > 1e-12 ||
      std::abs(normal.dot(tangent)) > 1e-12)
    throw std::invalid_argument("half-plane: normal " + point(normal) + " and tangent " + point(tangent) +
                                " must be unit and perpendicular");
  SurfacePiece s;
  s.kind_ = Kind::HalfPlane;
  s.origin_ = origin, s.normal_ = normal, s.tangent_ = tangent;
  s.offset_ = normal.dot(origin);
  s.length_ = std::numeric_limits<double>::infinity();
  return s;
}

SurfacePoint SurfacePiece::closest(const Vec2& p) const {
  SurfacePoint q;
  if (kind_ == Kind::HalfPlane) {
    q.distance = distance(p);
    q.s = coordinate(p);
    q.point = at(q.s);
    q.normal = normal_, q.tangent = tangent_;
    return q;
  }
  if (isCircle()) {
    const Vec2 d = p - centre_;
    const double r = d.norm();
    q.normal = r > 0.0 ? Vec2(d / r) : Vec2(Vec2::UnitX());
    q.point = centre_ + radius_ * q.normal;
    q.tangent = turnLeft(q.normal);
    const double phi = std::atan2(q.normal.y(), q.normal.x());
    q.s = radius_ * (phi < 0.0 ? phi + 2 * kPi : phi);
    q.distance = r - radius_;
    return q;
  }
  const size_t n = vertices_.size();
  double best = std::numeric_limits<double>::infinity();
  size_t edge = 0;
  double along = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = vertices_[i], e = vertices_[(i + 1) % n] - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const double d2 = (p - (a + t * e)).squaredNorm();
    if (d2 < best) best = d2, edge = i, along = t;
  }
  const Vec2 &a = vertices_[edge], e = vertices_[(edge + 1) % n] - a;
  q.point = a + along * e;
  q.s = start_[edge] + along * e.norm();
  if (q.s >= length_) q.s -= length_;
  const double dist = std::sqrt(best);
  const bool in = inside(vertices_, p);
  q.distance = in ? -dist : dist;
  const Vec2 edgeNormal(e.y() / e.norm(), -e.x() / e.norm());  // right of a counter-clockwise edge: out
  if (along > 0.0 && along < 1.0) {
    q.normal = edgeNormal;
  } else if (dist > 1e-12 * std::sqrt(e.squaredNorm())) {
    q.normal = (in ? q.point - p : p - q.point) / dist;  // at a vertex: along the line to it
  } else {  // on the vertex itself: between its two edges' normals
    const size_t k = along > 0.0 ? (edge + 1) % n : edge;
    const Vec2 before = vertices_[k] - vertices_[(k + n - 1) % n], after = vertices_[(k + 1) % n] - vertices_[k];
    const Vec2 sum = Vec2(before.y(), -before.x()).normalized() + Vec2(after.y(), -after.x()).normalized();
    q.normal = sum.norm() > 0.0 ? Vec2(sum.normalized()) : edgeNormal;
  }
  q.tangent = turnLeft(q.normal);
  return q;
}

Vec2 SurfacePiece::at(double s) const {
  if (kind_ == Kind::HalfPlane) return origin_ + s * tangent_;
  s = std::fmod(s, length_);
  if (s < 0.0) s += length_;
  if (isCircle()) {
    const double phi = s / radius_;
    return centre_ + radius_ * Vec2(std::cos(phi), std::sin(phi));
  }
  const size_t n = vertices_.size();
  size_t i = std::upper_bound(start_.begin(), start_.end(), s) - start_.begin() - 1;
  const Vec2 &a = vertices_[i], e = vertices_[(i + 1) % n] - a;
  return a + (s - start_[i]) / e.norm() * e;
}

std::vector<SurfaceParticle> SurfacePiece::wallParticles(double dx, int layers) const {
  if (kind_ == Kind::HalfPlane) throw std::logic_error("wallParticles: a half-plane's are the domain lattice's");
  std::vector<SurfaceParticle> out;
  auto add = [&](const Vec2& r, int layer) { out.push_back({r, closest(r), layer}); };
  if (isCircle()) {
    for (int k = 0; k < layers; ++k) {
      const double rho = radius_ - (k + 0.5) * dx;
      if (rho < 0.25 * dx) {  // the centre is reached: one particle there, then stop
        if (rho > -0.5 * dx) add(centre_, k);
        break;
      }
      const int m = std::max(1, static_cast<int>(std::lround(2 * kPi * rho / dx)));
      for (int j = 0; j < m; ++j) {
        const double phi = (j + 0.5 * (k % 2)) * 2 * kPi / m;  // odd layers staggered
        add(centre_ + rho * Vec2(std::cos(phi), std::sin(phi)), k);
      }
    }
    return out;
  }
  const size_t n = vertices_.size();
  for (int k = 0; k < layers; ++k) {
    const double depth = (k + 0.5) * dx;
    const size_t first = out.size();
    // Keeps a candidate at its layer's depth (within dx/4: not one that the surface's other
    // side or a convex corner brings closer) and at least dx/2 from the layer's others.
    auto offer = [&](const Vec2& r) {
      const SurfacePoint q = closest(r);
      if (std::abs(q.distance + depth) > 0.25 * dx) return;
      for (size_t m = first; m < out.size(); ++m)
        if ((out[m].r - r).squaredNorm() < 0.25 * dx * dx) return;
      out.push_back({r, q, k});
    };
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &a = vertices_[i], &b = vertices_[(i + 1) % n];
      const Vec2 e = b - a, u = e.normalized(), in = Vec2(-u.y(), u.x());  // left of the edge: into the solid
      const Vec2 ePrev = a - vertices_[(i + n - 1) % n], f = vertices_[(i + 2) % n] - b;
      // The layer along this edge: the edge's offset by depth, between the offset lines'
      // meeting points at convex corners (turning left by tau, the offset is shorter by
      // depth tan(tau / 2)) and the perpendicular's foot at reflex ones. A convex corner's
      // meeting point is a particle of the edge ending there (so layers turn a corner of any
      // angle without a gap); at a reflex end the first and last are half a spacing in.
      auto turn = [](const Vec2& p, const Vec2& q) { return std::atan2(cross(p, q), p.dot(q)); };
      const double tauA = turn(ePrev, e), tauB = turn(e, f);
      const bool convexA = tauA > 0, convexB = tauB > 0;
      const Vec2 A = a + depth * in + (convexA ? depth * std::tan(0.5 * tauA) : 0.0) * u;
      const Vec2 B = b + depth * in - (convexB ? depth * std::tan(0.5 * tauB) : 0.0) * u;
      const double length = (B - A).dot(u), sA = convexA ? 1.0 : 0.5, sB = convexB ? 0.0 : 0.5;
      if (length > 0.0) {
        const int m = std::max(1, static_cast<int>(std::lround(length / dx + 1 - sA - sB)));
        const double step = length / (m - 1 + sA + sB);
        for (int j = 0; j < m; ++j) offer(A + (sA + j) * step * u);
      }
      // A reflex vertex of the solid (a left turn of more than 180 degrees inside, i.e. the
      // next edge turns right): the layer follows an arc of radius depth around it.
      if (cross(e, f) < 0.0) {
        const Vec2 inNext = Vec2(-f.y(), f.x()).normalized();
        const double span = std::acos(std::clamp(in.dot(inNext), -1.0, 1.0));
        const int arc = static_cast<int>(std::lround(span * depth / dx));
        const double phi0 = std::atan2(in.y(), in.x());
        for (int j = 1; j <= arc; ++j) {
          const double phi = phi0 - span * (j - 0.5) / arc;  // from `in` toward `inNext` (clockwise)
          offer(b + depth * Vec2(std::cos(phi), std::sin(phi)));
        }
      }
    }
  }
  return out;
}

}  // namespace droplet_sph
