#include "droplet_sph/core/ParticleSet.hpp"

namespace droplet_sph {

void ParticleSet::resize(size_t n) {
  r.resize(n, Vec2::Zero());
  v.resize(n, Vec2::Zero());
  a.resize(n, Vec2::Zero());
  m.resize(n, 0.0);
  sigma.resize(n, 0.0);
  rho.resize(n, 0.0);
  p.resize(n, 0.0);
  phase.resize(n, kLiquid);
  colour.resize(n, kSolid);
  id.resize(n, -1);
  noSlip.resize(n, 0);
  gradC.resize(n, Vec2::Zero());
  Pi.resize(n, Sym2{});
  hasPi.resize(n, 0);
}

}  // namespace droplet_sph
