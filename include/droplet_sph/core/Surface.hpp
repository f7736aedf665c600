// The solid-surface abstraction walls of any shape enter through (design.md, "Walls of any
// shape"): one connected piece of a solid's surface, a closed polygon (a wedge,
// a box, a pillar), a circle (a fibre, a cylinder), with the solid inside, or a half-plane
// (a domain side, the solid behind its line). It answers
// what every wall treatment needs at a point: the signed distance (positive in the fluid),
// the closest surface point, the normal into the fluid, the tangent and the surface
// coordinate (arc length, counter-clockwise from the first vertex or from the circle's
// +x point), and it makes the wall particles: layers that follow the surface, each with
// the surface data of its own closest point.
#pragma once
#include <vector>

#include "droplet_sph/core/Types.hpp"

namespace droplet_sph {

// What a point sees of a surface piece.
struct SurfacePoint {
  Vec2 point = Vec2::Zero();          // the closest point on the surface
  Vec2 normal = Vec2::UnitY();        // unit, out of the solid (into the fluid)
  Vec2 tangent = Vec2::UnitX();       // unit, s grows along it (closed pieces: the normal turned by
                                      // +90 degrees, counter-clockwise around the solid)
  double s = 0.0;                     // surface coordinate of `point`, in [0, length)
  double distance = 0.0;              // signed: > 0 in the fluid, < 0 inside the solid
};

// A wall particle of a piece: its position and what it sees of the surface.
struct SurfaceParticle {
  Vec2 r = Vec2::Zero();
  SurfacePoint surface;
  int layer = 0;  // 0 the layer next to the surface
};

class SurfacePiece {
 public:
  // A closed polygon, vertices in counter-clockwise order (the solid on the left of each
  // edge, i.e. inside). Throws std::invalid_argument for fewer than 3 vertices, a repeated
  // vertex, clockwise order, or crossing edges.
  static SurfacePiece polygon(std::vector<Vec2> vertices);
  // A circle of radius > 0, the solid inside.
  static SurfacePiece circle(const Vec2& centre, double radius);
  // The solid behind the line through `origin` with unit `normal` (into the fluid), s = the
  // distance from origin along the unit `tangent` (perpendicular to the normal, either way):
  // a domain side, s running with its axis. Open: length() is infinite, at(s) not wrapped.
  static SurfacePiece halfPlane(const Vec2& origin, const Vec2& normal, const Vec2& tangent);

  SurfacePoint closest(const Vec2& p) const;
  // closest(p).distance and closest(p).s; a half-plane's without the rest.
  double distance(const Vec2& p) const { return kind_ == Kind::HalfPlane ? normal_.dot(p) - offset_ : closest(p).distance; }
  double coordinate(const Vec2& p) const { return kind_ == Kind::HalfPlane ? tangent_.dot(p - origin_) : closest(p).s; }
  double length() const { return length_; }
  // The surface point at coordinate s (wrapped into [0, length) on a closed piece).
  Vec2 at(double s) const;
  bool isCircle() const { return kind_ == Kind::Circle; }
  bool isHalfPlane() const { return kind_ == Kind::HalfPlane; }
  // Whether p lies within `margin` of the piece's bounding box (always for a half-plane): a
  // point that does not is farther than margin from the surface.
  bool near(const Vec2& p, double margin) const {
    return kind_ == Kind::HalfPlane || (p.x() > lo_.x() - margin && p.x() < hi_.x() + margin &&
                                        p.y() > lo_.y() - margin && p.y() < hi_.y() + margin);
  }
  const Vec2& lo() const { return lo_; }  // bounding box of a closed piece
  const Vec2& hi() const { return hi_; }
  const Vec2& centre() const { return centre_; }  // circle
  double radius() const { return radius_; }       // circle
  const std::vector<Vec2>& vertices() const { return vertices_; }

  // Wall particles filling the solid from its surface to depth layers * dx: layer k lies at
  // depth (k + 1/2) dx, along the surface at a spacing as close to dx as a whole number of
  // particles per edge (or per circle) allows. At a corner where the solid is convex each
  // layer is the edges' offset lines up to where they meet, with a particle there (no gap at
  // a corner of any angle); where the solid is reflex (a groove's bottom) each layer follows
  // a circular arc of its depth around the vertex. A particle closer than dx/2 to another of
  // its layer, or more than dx/4 off its depth (a feature thinner than the layers), is left
  // out. A circle is filled to its centre at most.
  // Closed pieces only (a half-plane's particles are the domain lattice's: Solver).
  std::vector<SurfaceParticle> wallParticles(double dx, int layers) const;

 private:
  enum class Kind { Polygon, Circle, HalfPlane };
  Kind kind_ = Kind::Polygon;
  std::vector<Vec2> vertices_;  // polygon
  std::vector<double> start_;   // surface coordinate of each vertex
  Vec2 centre_ = Vec2::Zero();  // circle
  double radius_ = 0.0;
  Vec2 origin_ = Vec2::Zero(), normal_ = Vec2::UnitY(), tangent_ = Vec2::UnitX();  // half-plane
  double offset_ = 0.0;  // normal . origin
  Vec2 lo_ = Vec2::Zero(), hi_ = Vec2::Zero();  // bounding box of a closed piece
  double length_ = 0.0;
};

}  // namespace droplet_sph
