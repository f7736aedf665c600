// Structure-of-arrays particle storage. Layout of every array:
//   [0, nFluid)                    fluid particles (liquid, gas), the only ones that move
//   [nFluid, nFluid + nWall)       fixed dummy wall particles (phase solid)
//   [nFluid + nWall, size())       ghosts: images of fluid particles across symmetry
//                                  planes (mirror) and periodic sides (shift), rebuilt
//                                  every step and copying every per-particle field.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "droplet_sph/core/Types.hpp"

namespace droplet_sph {

// A symmetric 2x2 tensor (the surface stress Pi).
struct Sym2 {
  double xx = 0, xy = 0, yy = 0;
  Vec2 operator*(const Vec2& v) const { return {xx * v.x() + xy * v.y(), xy * v.x() + yy * v.y()}; }
  Sym2 operator*(double s) const { return {xx * s, xy * s, yy * s}; }
  Sym2 operator+(const Sym2& o) const { return {xx + o.xx, xy + o.xy, yy + o.yy}; }
};

// Maps a source particle to its ghost: r' = (sx x + ox, sy y + oy), v' = (sx vx, sy vy).
struct GhostMap {
  int32_t source = 0;
  double sx = 1, sy = 1, ox = 0, oy = 0;
  Vec2 position(const Vec2& r) const { return {sx * r.x() + ox, sy * r.y() + oy}; }
  Vec2 velocity(const Vec2& v) const { return {sx * v.x(), sy * v.y()}; }
  Sym2 tensor(const Sym2& t) const { return {t.xx, sx * sy * t.xy, t.yy}; }
};

struct ParticleSet {
  size_t nFluid = 0, nWall = 0, nGhost = 0;

  std::vector<Vec2> r;           // position
  std::vector<Vec2> v;           // velocity; for walls the velocity seen by the viscous term
  std::vector<Vec2> a;           // acceleration (fluid)
  std::vector<double> m;         // mass
  std::vector<double> sigma;     // number density sum_j W_ij
  std::vector<double> rho;       // density m sigma
  std::vector<double> p;         // pressure
  std::vector<int32_t> phase;    // kLiquid, kGas, kSolid
  std::vector<int32_t> colour;   // phase seen by the colour gradient: the phase, or for walls
                                 // the temporary liquid/gas colour of the corrected model
  std::vector<int32_t> id;       // stable id of a fluid/wall particle (ghosts: source id)
  std::vector<uint8_t> noSlip;   // walls: 1 no-slip, 0 free-slip
  std::vector<Vec2> gradC;       // colour gradient toward the other fluid phase (eq. 10)
  std::vector<Sym2> Pi;          // surface stress tensor (eqs. 9-10); zero away from interfaces
  std::vector<uint8_t> hasPi;    // 1 where Pi != 0
  std::vector<GhostMap> ghosts;  // [nGhost]

  size_t size() const { return r.size(); }
  size_t wallBegin() const { return nFluid; }
  size_t ghostBegin() const { return nFluid + nWall; }
  bool isWall(size_t i) const { return i >= nFluid && i < nFluid + nWall; }

  // Resize every array to n entries (new entries default-initialised).
  void resize(size_t n);

  // A per-particle field on the ghosts: each ghost's entry from its source's, as is (a scalar)
  // or through its map (map(ghost, value): a vector's or a tensor's mirror image).
  template <class T, class Map>
  void mapToGhosts(std::vector<T>& field, Map map) const {
    const size_t base = ghostBegin();
    for (size_t g = 0; g < nGhost; ++g) field[base + g] = map(ghosts[g], field[ghosts[g].source]);
  }
  template <class T>
  void copyToGhosts(std::vector<T>& field) const {
    mapToGhosts(field, [](const GhostMap&, const T& x) { return x; });
  }
  template <class T>
  void mirrorVectorToGhosts(std::vector<T>& field) const {
    mapToGhosts(field, [](const GhostMap& m, const T& x) { return m.velocity(x); });
  }
};

}  // namespace droplet_sph
