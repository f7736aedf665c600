// Contact lines and the paper's corrected wetting model (method.md 2):
//  - contact lines located every step on every wall from the first fluid layer;
//  - eq. 13: wall particles take a temporary colour (liquid or gas) from the drop profile
//    extended into the wall as a straight line through the triple point (half-plane test);
//  - eq. 12: contact-line particles get the normal n = n_wall cos(theta_D) + t_wall sin(theta_D).
#pragma once
#include <vector>

#include "droplet_sph/core/ParticleSet.hpp"
#include "droplet_sph/core/Scene.hpp"

namespace droplet_sph {

// One wall side: its surface line, the normal into the fluid, and the tangent along it.
struct WallSide {
  int side = kBottom;
  Vec2 normal = Vec2::UnitY();   // into the fluid
  Vec2 tangent = Vec2::UnitX();  // s grows along it
  double surface = 0.0;          // coordinate of the wall surface along its axis
  double height(const Vec2& p) const { return normal.dot(p) - normal.dot(origin()); }  // above the surface
  double s(const Vec2& p) const { return tangent.dot(p); }
  Vec2 origin() const { return side == kLeft || side == kRight ? Vec2(surface, 0) : Vec2(0, surface); }
  Vec2 at(double s) const { return origin() + s * tangent; }
};
std::vector<WallSide> wallSides(const Scene& scene);

struct ContactLine {
  int wall = 0;                       // index into the wall sides
  double s = 0.0;                     // position along the wall
  Vec2 point = Vec2::Zero();          // the triple point, on the wall surface
  Vec2 towardGas = Vec2::UnitX();     // wall tangent pointing from the liquid to the gas
  Vec2 normal(const WallSide& w, double theta) const {  // eq. 12: liquid-to-gas interface normal
    return w.normal * std::cos(theta) + towardGas * std::sin(theta);
  }
};

// Contact lines on every wall side: where the phase changes between neighbours of the
// first fluid layer (height < dx; ghosts included, so mirrored lines appear too), midway
// between the outermost liquid particle and its gas neighbour, on the wall surface. Runs of
// a single particle are treated as noise; a gap of more than 2 dx breaks a run.
// `majority[w]` gets the dominant phase of wall w's first layer (kGas if empty).
std::vector<ContactLine> findContactLines(const ParticleSet& ps, const std::vector<WallSide>& walls,
                                          double dx, std::vector<int>* majority = nullptr);

class Wetting {
public:
  explicit Wetting(const Scene& scene);

  // Locates the contact lines and, for the corrected model with the gradC correction,
  // gives every wall particle its temporary colour (ps.colour). Call after the positions
  // (and ghosts) are final for the step.
  void update(ParticleSet& ps);
  // Eq. 12 at the contact-line particles (liquid n, gas -n), keeping |gradC|; call after
  // the surface stress is computed.
  void correctNormals(ParticleSet& ps) const;

  const std::vector<WallSide>& walls() const { return walls_; }
  const std::vector<ContactLine>& contactLines() const { return lines_; }
  double thetaD() const { return theta_; }  // radians
  void setThetaD(double theta) { theta_ = theta; }

private:
  const Scene& scene_;
  std::vector<WallSide> walls_;
  std::vector<ContactLine> lines_;
  std::vector<int> majority_;
  double theta_;
};

}  // namespace droplet_sph
