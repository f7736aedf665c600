#include "droplet_sph/core/Solver.hpp"

#include "droplet_sph/core/SurfaceTension.hpp"

#include <omp.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace droplet_sph {

const char* dtLimitName(DtLimit l) {
  switch (l) {
    case DtLimit::Fixed: return "fixed";
    case DtLimit::Acoustic: return "acoustic (0.25 h/(c+|v|max))";
    case DtLimit::Viscous: return "viscous (0.125 rho h^2/eta)";
    case DtLimit::BodyForce: return "body force (0.25 sqrt(h/|g|))";
    case DtLimit::Capillary: return "capillary (0.25 sqrt(rho h^3/(2 pi alpha)), rho the gas's, or half the liquid's at a free surface)";
  }
  return "?";
}

namespace {
// x^gamma without std::pow for the integer exponent of the liquid.
inline double powGamma(double x, double gamma) {
  if (gamma == 7.0) {
    const double x2 = x * x, x3 = x2 * x;
    return x3 * x3 * x;
  }
  return gamma == 1.0 ? x : std::pow(x, gamma);
}

// Tait equation of state per phase, paper eq. 7 in the form p = P0((rho/rho0)^gamma - 1) + b
// (the printed form without "-1" gives each phase a different pressure at rest).
inline double taitPressure(const PhaseProps& ph, double rho) {
  return ph.P0 * (powGamma(rho / ph.rho0, ph.gamma) - 1.0) + ph.background;
}
}  // namespace

Solver::Solver(const Scene& scene)
    : scene_(scene), kernel_(scene.kernel, scene.h()), wetting_(scene_) {
  for (int ph : {kLiquid, kGas}) eta_[ph] = scene_.phases[ph].mu;
  if (scene_.surfaceTension.on) {
    alpha_[kLiquid][kGas] = alpha_[kGas][kLiquid] = scene_.surfaceTension.alpha;
    if (scene_.wetting.model == WettingProps::Model::ThreePhase) {
      alpha_[kLiquid][kSolid] = alpha_[kSolid][kLiquid] = scene_.wetting.alphaSL;
      alpha_[kGas][kSolid] = alpha_[kSolid][kGas] = scene_.wetting.alphaSG;
    }
  }
  skin_ = scene_.skin * kernel_.support();
  wallLayers_ = static_cast<int>(std::ceil(kernel_.support() / scene_.dx - 1e-9));
  const double margin = (wallLayers_ + 1) * scene_.dx + kernel_.support();
  gridLo_ = Vec2(scene_.xmin - margin, scene_.ymin - margin);
  gridHi_ = Vec2(scene_.xmax + margin, scene_.ymax + margin);
  sortCells_.setBox(gridLo_, gridHi_, kernel_.support());
  // Number density of a full lattice: what every particle has at rest, walls included.
  sigma0_ = 0.0;
  for (int k = -wallLayers_ - 1; k <= wallLayers_ + 1; ++k)
    for (int l = -wallLayers_ - 1; l <= wallLayers_ + 1; ++l)
      sigma0_ += kernel_.W(scene_.dx * std::sqrt(double(k * k + l * l)));
  if (scene_.freeSurface) freeSurfaceBand_ = freeSurfaceBand(kernel_, scene_.dx, sigma0_, kFreeSurfaceFillCut);
  fillLattice();
  evaluateForces();
  dt_ = dtInitial_ = chooseTimeStep(maxSpeed2());
  if (scene_.velocityField.on && scene_.velocityField.atTime <= 0.0) {
    setVelocity([&](const Vec2& r, int ph) { return scene_.velocityField(r, ph); });
    velocityFieldApplied_ = true;
  }
}

void Solver::fillLattice() {
  const Scene& s = scene_;
  const int nx = static_cast<int>(std::lround(s.width() / s.dx));
  const int ny = static_cast<int>(std::lround(s.height() / s.dx));
  auto centre = [&](int i, int j) { return Vec2(s.xmin + (i + 0.5) * s.dx, s.ymin + (j + 0.5) * s.dx); };

  std::vector<Vec2> r, v;
  std::vector<int32_t> phase;
  // A lattice site in a solid (or on its surface) holds no fluid: the solid's wall particles
  // take its place. One nearer the surface than dx / 2 (the lattice cuts a tilted or shifted
  // face anywhere) moves out along the normal to dx / 2, where a domain side has its first
  // fluid row, so the first layer keeps its distance from the wall's and no particle is lost.
  auto place = [&](Vec2& p) {
    for (const Solid& solid : s.solids) {
      if (!solid.surface.near(p, 0.5 * s.dx)) continue;  // farther than dx / 2: nothing to do
      const SurfacePoint q = solid.surface.closest(p);
      if (q.distance <= 0.0) return false;
      if (q.distance < 0.5 * s.dx) p = q.point + 0.5 * s.dx * q.normal;
    }
    return true;
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Vec2 p = centre(i, j);
      if (!place(p)) continue;
      int ph = s.fillPhase;
      Vec2 vel = Vec2::Zero();
      for (const Body& b : s.bodies)
        if (b.contains(p)) {
          ph = b.phase;
          vel = b.velocity;
        }
      if (ph < 0) continue;
      r.push_back(p);
      v.push_back(vel);
      phase.push_back(ph);
    }
  struct WallSite {
    Vec2 r;
    bool noSlip;
  };
  std::vector<WallSite> walls;
  const int L = wallLayers_;
  for (int j = -L; j < ny + L; ++j)
    for (int i = -L; i < nx + L; ++i) {
      const bool beyond[4] = {i < 0, i >= nx, j < 0, j >= ny};
      bool wall = false, noSlip = false;
      for (int side = 0; side < 4; ++side)
        if (beyond[side] && s.isWall(side)) {
          wall = true;
          noSlip = noSlip || s.boundary[side] == BoundaryType::NoSlip;
        }
      if (wall) walls.push_back({centre(i, j), noSlip});
    }
  // The solids' wall particles, in layers that follow each surface; those beyond a wall side
  // are left to the side's lattice (a pillar standing on the floor).
  auto beyondWallSide = [&](const Vec2& p) {
    return (p.x() < s.xmin && s.isWall(kLeft)) || (p.x() > s.xmax && s.isWall(kRight)) ||
           (p.y() < s.ymin && s.isWall(kBottom)) || (p.y() > s.ymax && s.isWall(kTop));
  };
  for (const Solid& solid : s.solids)
    for (const SurfaceParticle& q : solid.surface.wallParticles(s.dx, L))
      if (!beyondWallSide(q.r)) walls.push_back({q.r, solid.noSlip});

  ps_.nFluid = r.size();
  ps_.nWall = walls.size();
  ps_.nGhost = 0;
  ps_.resize(ps_.nFluid + ps_.nWall);
  for (size_t i = 0; i < ps_.nFluid; ++i) {
    ps_.r[i] = r[i];
    ps_.v[i] = v[i];
    ps_.phase[i] = phase[i];
    ps_.colour[i] = phase[i];
    ps_.m[i] = s.phases[phase[i]].rho0 / sigma0_;
    ps_.sigma[i] = sigma0_;  // the lattice's: a free surface's continuity starts from it
    ps_.id[i] = static_cast<int32_t>(i);
  }
  for (size_t k = 0; k < ps_.nWall; ++k) {
    const size_t w = ps_.nFluid + k;
    ps_.r[w] = walls[k].r;
    ps_.phase[w] = kSolid;
    ps_.colour[w] = kSolid;
    ps_.noSlip[w] = walls[k].noSlip;
    ps_.sigma[w] = sigma0_;  // wall volume = one lattice cell, fixed
    ps_.m[w] = 0.0;          // walls carry no mass: in the number-density form m_j never enters
    ps_.id[w] = static_cast<int32_t>(w);
  }
  wallTangent_.assign(ps_.nWall, Vec2::Zero());
  for (size_t k = 0; k < ps_.nWall; ++k)
    if (const int w = deepestWall(wetting_.walls(), walls[k].r); w >= 0)
      wallTangent_[k] = wetting_.walls()[w].closest(walls[k].r).tangent;
}

namespace {
// The corrected model's angle setters: `what` names the angle in the message.
void checkAngleRequest(const Scene& scene, const char* what, double theta) {
  if (scene.wetting.model != WettingProps::Model::Corrected)
    throw std::invalid_argument(std::string(what) + " needs the corrected wetting model; this scene's is not");
  if (!(theta > 0.0 && theta < kPi))
    throw std::invalid_argument(std::string(what) + " = " + std::to_string(theta * 180 / kPi) +
                                " degrees: allowed range (0, 180)");
}
}  // namespace

void Solver::setContactAngle(double theta) {
  checkAngleRequest(scene_, "theta_D", theta);
  wetting_.setStatic(theta);
}

void Solver::setDynamicContactAngle(double thetaE) {
  checkAngleRequest(scene_, "theta_e", thetaE);
  wetting_.setKistler(thetaE);
}

void Solver::setHysteresis(double thetaR, double thetaA, bool kistler) {
  checkAngleRequest(scene_, "theta_r", thetaR);
  checkAngleRequest(scene_, "theta_a", thetaA);
  if (thetaR > thetaA)
    throw std::invalid_argument("theta_r = " + std::to_string(thetaR * 180 / kPi) + " degrees: must not exceed theta_a = " +
                                std::to_string(thetaA * 180 / kPi));
  if (scene_.wetting.closure != WettingProps::Closure::LineForce)
    throw std::invalid_argument("hysteresis needs the line_force closure; this scene's is eq12");
  wetting_.setHysteresis(thetaR, thetaA, kistler);
}

SolverState Solver::state() const {
  const size_t n = ps_.nFluid;
  SolverState s;
  s.time = time_, s.dt = dt_, s.steps = steps_, s.dtLimit = dtLimit_;
  s.velocityFieldApplied = velocityFieldApplied_;
  s.r.assign(ps_.r.begin(), ps_.r.begin() + n);
  s.v.assign(ps_.v.begin(), ps_.v.begin() + n);
  s.a.assign(ps_.a.begin(), ps_.a.begin() + n);
  s.m.assign(ps_.m.begin(), ps_.m.begin() + n);
  s.sigma.assign(ps_.sigma.begin(), ps_.sigma.begin() + n);
  s.phase.assign(ps_.phase.begin(), ps_.phase.begin() + n);
  s.colour.assign(ps_.colour.begin(), ps_.colour.begin() + n);
  s.id.assign(ps_.id.begin(), ps_.id.begin() + n);
  s.wetting = wetting_.state();
  return s;
}

void Solver::restore(const SolverState& s) {
  const size_t n = ps_.nFluid;
  for (size_t size : {s.r.size(), s.v.size(), s.a.size(), s.m.size(), s.phase.size(), s.colour.size(), s.id.size()})
    if (size != n)
      throw std::invalid_argument("restore: the state has " + std::to_string(size) + " fluid particles, the scene " +
                                  std::to_string(n));
  std::copy(s.r.begin(), s.r.end(), ps_.r.begin());
  std::copy(s.v.begin(), s.v.end(), ps_.v.begin());
  std::copy(s.m.begin(), s.m.end(), ps_.m.begin());
  if (scene_.freeSurface) {  // the continuity's state; a two-phase solver sums it afresh
    if (s.sigma.size() != n)
      throw std::invalid_argument("restore: a free-surface state needs " + std::to_string(n) +
                                  " number densities, it has " + std::to_string(s.sigma.size()));
    std::copy(s.sigma.begin(), s.sigma.end(), ps_.sigma.begin());
  }
  std::copy(s.phase.begin(), s.phase.end(), ps_.phase.begin());
  std::copy(s.colour.begin(), s.colour.end(), ps_.colour.begin());
  std::copy(s.id.begin(), s.id.end(), ps_.id.begin());
  time_ = s.time, steps_ = s.steps;
  velocityFieldApplied_ = s.velocityFieldApplied;
  // The wetting law and angle first, so that the rebuild below uses them; the rebuild makes
  // the derived fields (ghosts, pairs, densities, pressures, stresses) for diagnostics.
  // Then the saved accelerations, step and wetting state again: the rebuild must not
  // replace them (it fed the speed filter a second sample of this time).
  wetting_.restore(s.wetting);
  rebuildPairs_ = true;  // new positions
  evaluateForces();
  std::copy(s.a.begin(), s.a.end(), ps_.a.begin());
  dt_ = s.dt, dtLimit_ = s.dtLimit;
  wetting_.restore(s.wetting);
}

// ------------------------------------------------------------------ integration

namespace {
// Adds the wall-clock time since the last lap to a timing slot.
class Lap {
public:
  Lap() : t_(omp_get_wtime()) {}
  void operator()(double& slot) {
    const double now = omp_get_wtime();
    slot += now - t_;
    t_ = now;
  }

private:
  double t_;
};
}  // namespace

void Solver::step() {
  Lap lap;
  const double dt = dt_;
  size_t bad;
  if (scene_.freeSurface) {
    move(0.5 * dt, 0.0);
    advanceNumberDensity(dt);  // over the step's first positions, with the half-step velocities
    bad = move(0.0, dt).firstInvalid;
  } else {
    bad = move(0.5 * dt, dt).firstInvalid;
  }
  time_ += dt;  // the positions are now those of the new time
  if (bad < ps_.nFluid) throwInvalid(bad);
  lap(timings_.integrate);
  if ((steps_ + 1) % scene_.sortInterval == 0) {
    sortFluidByCell();
    rebuildPairs_ = true;  // the indices changed
  }
  lap(timings_.neighbours);
  evaluateForces();
  lap = Lap();
  const double vmax2 = move(0.5 * dt, 0.0).vmax2;
  ++steps_;
  lap(timings_.integrate);
  dt_ = chooseTimeStep(vmax2);
  if (dt_ < kDtCollapse * dtInitial_) {
    // The adaptive limits follow the fastest particle: a step a million times below the
    // first one means the velocities or forces ran away (positions may still be finite).
    std::ostringstream msg;
    msg << "blow-up at step " << steps_ << ", t = " << time_ << ": the time step fell to " << dt_ << ", below "
        << kDtCollapse << " of the first one (" << dtInitial_ << "; limited by " << dtLimitName(dtLimit_) << ")";
    throw BlowUpError(msg.str());
  }
  lap(timings_.dt);
  const VelocityField& field = scene_.velocityField;
  if (field.on && !velocityFieldApplied_ && time_ >= field.atTime) {
    // After the relaxation, the fluids take the field (VelocityField).
    setVelocity([&](const Vec2& r, int ph) { return field(r, ph); });
    velocityFieldApplied_ = true;
  }
}

void Solver::evaluateForces() {
  Lap lap;
  // The pair list and the set of ghosts are kept while no particle has moved half the skin
  // (PairList says why the result does not depend on when they are rebuilt).
  const bool rebuild = rebuildPairs_ || movedPastSkin();
  if (rebuild) selectGhosts();
  updateGhosts();
  lap(timings_.ghosts);
  if (rebuild) {
    findNeighbours();
    rAtBuild_.assign(ps_.r.begin(), ps_.r.begin() + ps_.nFluid);
    rebuildPairs_ = false;
    ++pairListBuilds_;
  } else {
    pairs_.refresh(ps_.r, kernel_, ps_.nFluid);
  }
  lap(timings_.neighbours);
  computeDensityPressure();
  copyToGhosts();
  lap(timings_.density);
  // Contact lines, the angle law and the wall colours (eq. 13) first: the stress uses them.
  if (scene_.surfaceTension.on && scene_.wetting.model != WettingProps::Model::None) wetting_.update(ps_, time_);
  lap(timings_.wetting);
  computeSurfaceTension();
  lap(timings_.surfaceStress);
  extrapolateWalls();
  lap(timings_.walls);
  computeAccelerations();
  lap(timings_.forces);
  if (scene_.surfaceTension.on && scene_.wetting.model == WettingProps::Model::Corrected)
    wetting_.applyLineForces(ps_, kernel_, wallTangentialStress_, wallTangentialShear_);
  lap(timings_.wetting);
}

// A free surface's number density by the continuity equation in the number-density form
// (the summation's would fall short wherever the support is cut by the surface),
// with the density diffusion of delta-SPH between fluid particles (Molteni & Colagrossi 2009,
// with the correction of Antuono et al. 2010; delta = 0.1), which damps the acoustic noise no
// gas radiates away here:
//   d sigma_i / dt = sum_j F_ij/r_ij [(v_i - v_j) . (r_i - r_j) - delta h c0 psi_ij / sigma_j],
//   psi_ij = 2 (sigma_j - sigma_i) - (<grad sigma>_i + <grad sigma>_j) . (r_j - r_i),
// <grad sigma> the renormalised gradient (exact for a linear field, so that the diffusion
// vanishes for one also where the support is cut by the surface). Over the pairs at the step's
// start, with the half-step velocities; a wall is at rest and takes no part in the diffusion.
void Solver::advanceNumberDensity(double dt) {
  updateGhosts();  // the images' half-step velocities
  copyToGhosts();  // ... and number densities
  const size_t nF = ps_.nFluid;
  const double diffusion = kDensityDiffusion * kernel_.h() * scene_.phases[kLiquid].c0;
  gradSigma_.resize(ps_.size());
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < nF; ++i) {
    Eigen::Matrix2d B = Eigen::Matrix2d::Zero();
    Vec2 d = Vec2::Zero();
    for (uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const int32_t j = pairs_.j[k];
      if (ps_.phase[j] == kSolid) continue;
      const Vec2 rji = ps_.r[j] - ps_.r[i];
      const double w = -pairs_.Fr[k] / ps_.sigma[j];  // V_j |F_ij| / r_ij
      B += w * rji * rji.transpose();
      d += w * (ps_.sigma[j] - ps_.sigma[i]) * rji;
    }
    gradSigma_[i] = std::abs(B.determinant()) > 1e-12 * B.squaredNorm() ? Vec2(B.inverse() * d) : Vec2(Vec2::Zero());
  }
  ps_.mirrorVectorToGhosts(gradSigma_);
  std::vector<double>& rate = sigmaRate_;
  rate.resize(nF);
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < nF; ++i) {
    double sum = 0.0;
    for (uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const int32_t j = pairs_.j[k];
      if (ps_.phase[j] == kSolid) {
        sum += pairs_.Fr[k] * ps_.v[i].dot(ps_.r[i] - ps_.r[j]);
        continue;
      }
      const Vec2 rji = ps_.r[j] - ps_.r[i];
      const double psi = 2.0 * (ps_.sigma[j] - ps_.sigma[i]) - (gradSigma_[i] + gradSigma_[j]).dot(rji);
      sum += pairs_.Fr[k] * (-(ps_.v[i] - ps_.v[j]).dot(rji) - diffusion * psi / ps_.sigma[j]);
    }
    rate[i] = sum;
  }
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < nF; ++i) ps_.sigma[i] += dt * rate[i];
}

// One pass over the fluid particles for a half step of the leapfrog (kick-drift-kick):
// v += kick a (kick 0: none), then, if drift != 0, r += drift v, the periodic wrap, the
// reflection at symmetry planes and the validity check (invalidReason). Returns the first
// invalid particle (nFluid: none, always so without a drift) and max |v|^2 after the kick.
Solver::Moved Solver::move(double kick, double drift) {
  const Scene& s = scene_;
  const double lo[2] = {s.xmin, s.ymin}, hi[2] = {s.xmax, s.ymax};
  const size_t nF = ps_.nFluid;
  const bool transport = s.backgroundForce == Scene::BackgroundForce::Transport;
  size_t bad = nF, reflected = 0;
  double vmax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(min : bad) reduction(max : vmax2) reduction(+ : reflected)
  for (size_t i = 0; i < nF; ++i) {
    Vec2& v = ps_.v[i];
    if (kick != 0.0) v += kick * ps_.a[i];
    vmax2 = std::max(vmax2, v.squaredNorm());
    if (drift == 0.0) continue;
    Vec2& r = ps_.r[i];
    // The transport velocity (Scene::BackgroundForce): v + dt/2 a_b, the drift being dt.
    r += drift * (transport ? Vec2(v + 0.5 * drift * transportAcc_[i]) : v);
    // A symmetry plane mirrors a particle that crossed it (its own image), its normal velocity
    // reversed. A wall is impermeable: its pressure (extrapolateWalls) is a smooth force, not a
    // barrier, and a particle that has reached the wall's first particle layer, half a dx
    // behind the surface (a gas particle at a density ratio of 1000 pressed by the liquid's
    // impact pressure can be driven there and on through the layers), is mirrored back in
    // front of the surface, with no velocity into the wall. Nearer the surface the wall's
    // pressure alone pushes it back.
    const double deep = 0.5 * s.dx;
    for (int axis = 0; axis < 2; ++axis) {
      double& x = r[axis];
      const double length = hi[axis] - lo[axis];
      const BoundaryType below = s.boundary[2 * axis], above = s.boundary[2 * axis + 1];
      if (x < lo[axis]) {
        if (below == BoundaryType::Periodic) {
          x += length;
        } else if (below == BoundaryType::Symmetry) {
          x = 2 * lo[axis] - x;
          v[axis] = -v[axis];
        } else if (x < lo[axis] - deep) {
          x = 2 * lo[axis] - x;
          v[axis] = std::max(v[axis], 0.0);
          ++reflected;
        }
      } else if (x >= hi[axis]) {
        if (above == BoundaryType::Periodic) {
          x -= length;
        } else if (above == BoundaryType::Symmetry) {
          x = 2 * hi[axis] - x;
          v[axis] = -v[axis];
        } else if (x > hi[axis] + deep) {
          x = 2 * hi[axis] - x;
          v[axis] = std::min(v[axis], 0.0);
          ++reflected;
        }
      }
    }
    // The same at a solid body's surface.
    for (const Solid& solid : s.solids) {
      if (!solid.surface.near(r, 0.0)) continue;
      const SurfacePoint q = solid.surface.closest(r);
      if (q.distance >= -deep) continue;
      r -= 2.0 * q.distance * q.normal;
      v -= std::min(v.dot(q.normal), 0.0) * q.normal;
      ++reflected;
    }
    if (invalidReason(r, v)) bad = std::min(bad, i);
  }
  wallReflections_ += reflected;
  return {bad, vmax2};
}

// Why a particle at r with velocity v is a blow-up, or nullptr: a non-finite position or
// velocity, or a position beyond the wall layers (outside the computed region).
const char* Solver::invalidReason(const Vec2& r, const Vec2& v) const {
  const Scene& s = scene_;
  const double out = wallLayers_ * s.dx;
  if (!r.allFinite() || !v.allFinite()) return "has a non-finite position or velocity";
  if (r.x() < s.xmin - out) return "left the domain through the left side";
  if (r.x() > s.xmax + out) return "left the domain through the right side";
  if (r.y() < s.ymin - out) return "left the domain through the bottom";
  if (r.y() > s.ymax + out) return "left the domain through the top";
  return nullptr;
}

void Solver::throwInvalid(size_t i) const {
  const Vec2& r = ps_.r[i];
  const Vec2& v = ps_.v[i];
  std::ostringstream msg;
  msg << "blow-up at step " << steps_ + 1 << ", t = " << time_ << ": particle " << ps_.id[i] << " ("
      << phaseName(ps_.phase[i]) << ") at (" << r.x() << ", " << r.y() << ") v = (" << v.x() << ", "
      << v.y() << ") " << invalidReason(r, v);
  throw BlowUpError(msg.str());
}

size_t Solver::wallPenetrations() const {
  size_t n = 0;
  for (size_t i = 0; i < ps_.nFluid; ++i) n += wallDepth(ps_.r[i]) > 0.0;
  return n;
}

double Solver::maxWallPenetrationDepth() const {
  double worst = 0.0;
  for (size_t i = 0; i < ps_.nFluid; ++i) worst = std::max(worst, wallDepth(ps_.r[i]));
  return worst / scene_.dx;
}

double Solver::wallDepth(const Vec2& r) const {
  double d = 0.0;  // how far r lies behind the wall it is deepest behind (every wall: sides and solids)
  for (const Wall& w : wetting_.walls()) d = std::max(d, -w.height(r));
  return d;
}

// ------------------------------------------------------------------ neighbours

void Solver::sortFluidByCell() {
  const size_t n = ps_.nFluid;
  std::vector<std::pair<int, uint32_t>> key(n);
  for (size_t i = 0; i < n; ++i) key[i] = {sortCells_.cellOf(ps_.r[i]), static_cast<uint32_t>(i)};
  std::stable_sort(key.begin(), key.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  auto permute = [&](auto& field) {
    auto copy = field;
    for (size_t k = 0; k < n; ++k) field[k] = copy[key[k].second];
  };
  permute(ps_.r);
  permute(ps_.v);
  permute(ps_.a);
  permute(ps_.m);
  permute(ps_.sigma);
  permute(ps_.phase);
  permute(ps_.colour);
  permute(ps_.id);
}

bool Solver::movedPastSkin() const {
  if (skin_ <= 0.0) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (size_t i = 0; i < ps_.nFluid; ++i) moved = moved || (ps_.r[i] - rAtBuild_[i]).squaredNorm() > limit2;
  return moved;
}

// Images of the fluid particles near a symmetry or periodic side: within the kernel support
// of the wall particles that lie beyond that side (where it meets a wall), wallLayers_ dx
// deep, plus the skin, so that every particle, wall ones included, has all its neighbours.
void Solver::selectGhosts() {
  const Scene& s = scene_;
  const double band = kernel_.support() + wallLayers_ * s.dx + skin_;
  const size_t base = ps_.nFluid + ps_.nWall;
  ps_.ghosts.clear();
  ps_.resize(base);
  const double lo[2] = {s.xmin, s.ymin}, hi[2] = {s.xmax, s.ymax};
  // Axis by axis, so that corner images (ghosts of ghosts) appear.
  for (int axis = 0; axis < 2; ++axis) {
    const size_t nGhostsBefore = ps_.ghosts.size();
    auto candidate = [&](size_t k, const GhostMap& map) {
      const double x = map.position(ps_.r[map.source])[axis];
      const double length = hi[axis] - lo[axis];
      auto add = [&](double sign, double offset) {
        GhostMap g = map;
        double& sc = axis == 0 ? g.sx : g.sy;
        double& of = axis == 0 ? g.ox : g.oy;
        sc *= sign;
        of = sign * of + offset;
        ps_.ghosts.push_back(g);
      };
      if (x - lo[axis] < band) {
        if (s.boundary[2 * axis] == BoundaryType::Symmetry) add(-1.0, 2 * lo[axis]);
        if (s.boundary[2 * axis] == BoundaryType::Periodic) add(1.0, length);
      }
      if (hi[axis] - x < band) {
        if (s.boundary[2 * axis + 1] == BoundaryType::Symmetry) add(-1.0, 2 * hi[axis]);
        if (s.boundary[2 * axis + 1] == BoundaryType::Periodic) add(1.0, -length);
      }
      (void)k;
    };
    for (size_t i = 0; i < ps_.nFluid; ++i) candidate(i, GhostMap{static_cast<int32_t>(i)});
    for (size_t g = 0; g < nGhostsBefore; ++g) candidate(g, GhostMap(ps_.ghosts[g]));
  }
  ps_.nGhost = ps_.ghosts.size();
  ps_.resize(base + ps_.nGhost);
}

void Solver::updateGhosts() {
  ps_.mapToGhosts(ps_.r, [](const GhostMap& map, const Vec2& r) { return map.position(r); });
  ps_.mirrorVectorToGhosts(ps_.v);
  ps_.copyToGhosts(ps_.m);
  ps_.copyToGhosts(ps_.phase);
  ps_.copyToGhosts(ps_.id);
  // A ghost is an image of a fluid particle, whose colour is its phase.
  std::copy(ps_.phase.begin() + ps_.ghostBegin(), ps_.phase.end(), ps_.colour.begin() + ps_.ghostBegin());
}

void Solver::findNeighbours() {
  grid_.build(ps_.r, gridLo_, gridHi_, kernel_.support() + skin_);
  const size_t nF = ps_.nFluid;
  const ParticleSet& ps = ps_;
  // Fluid rows see everything; wall rows see only fluid (and fluid ghosts), unless walls
  // carry a stress from their temporary colour, which needs their wall neighbours too.
  const bool wallPairs = !scene_.freeSurface && scene_.wetting.model == WettingProps::Model::Corrected &&
                         scene_.wetting.wallStress == WettingProps::WallStress::Colour;
  pairBuilder_.build(ps_.r, nF + ps_.nWall, grid_, kernel_, kernel_.support() + skin_,
                     [&](size_t i, int32_t j) { return i < nF || wallPairs || !ps.isWall(j); }, pairs_, nF);
}

// ------------------------------------------------------------------ physics

// Hu & Adams number density (the summation form of the continuity equation, eq. 5):
// sigma_i = sum_j W_ij over all neighbours of any phase, walls included; rho_i = m_i sigma_i,
// and p_i from rho_i (eq. 7).
// At a free surface sigma comes from the continuity equation (advanceNumberDensity) and the
// sum measures how full each particle's support is: fill_i = sum_j W_ij / sigma0.
void Solver::computeDensityPressure() {
  const double w0 = kernel_.W(0.0);
  const bool freeSurface = scene_.freeSurface;
  if (freeSurface) fill_.resize(ps_.nFluid);
  // Two loops in one team: with the EOS's pow calls in the sums' loop it ran ~20% slower.
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (size_t i = 0; i < ps_.nFluid; ++i) {
      double sum = w0;
      for (uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) sum += pairs_.W[k];
      if (freeSurface) fill_[i] = sum / sigma0_;
      else ps_.sigma[i] = sum;
      ps_.rho[i] = ps_.m[i] * ps_.sigma[i];
    }
#pragma omp for schedule(static)
    for (size_t i = 0; i < ps_.nFluid; ++i) ps_.p[i] = taitPressure(scene_.phases[ps_.phase[i]], ps_.rho[i]);
  }
}

void Solver::copyToGhosts() {
  ps_.copyToGhosts(ps_.sigma);
  ps_.copyToGhosts(ps_.rho);
  ps_.copyToGhosts(ps_.p);
}

void Solver::computeSurfaceTension() {
  if (!scene_.surfaceTension.on) return;
  const WettingProps& wp = scene_.wetting;
  const bool corrected = wp.model == WettingProps::Model::Corrected;
  // Walls carry their own tensor in the three-phase model (Pi^sl + Pi^sg) and, as an
  // option, from their temporary colour in the corrected one; otherwise Pi_wall = 0.
  // At a free surface the walls carry none (their colours only say where the outside is).
  const bool wallRows = wp.model == WettingProps::Model::ThreePhase ||
                        (corrected && wp.wallStress == WettingProps::WallStress::Colour);
  if (scene_.freeSurface) {
    freeSurfaceNormals(pairs_, kernel_.h(), ps_.nFluid, fill_, kFreeSurfaceFillCut, ps_);
    if (corrected) wetting_.correctNormals(ps_);
    ps_.mirrorVectorToGhosts(ps_.gradC);
    interfaceParticles_ = curvatureForces(pairs_, scene_.surfaceTension.alpha / freeSurfaceBand_, scene_.dx, ps_.nFluid, ps_, surfaceForce_);
    return;
  }
  const size_t rows = ps_.nFluid + (wallRows ? ps_.nWall : 0);
  interfaceParticles_ = computeSurfaceStress(pairs_, alpha_, kernel_.h(), scene_.surfaceTension.isotropic(), rows, ps_);
  if (corrected) wetting_.correctNormals(ps_);
  if (scene_.surfaceTension.form == SurfaceTensionProps::Form::Curvature) {
    // The stress pairs are off (computeAccelerations); hasPi still marks the interface's rows.
    ps_.mirrorVectorToGhosts(ps_.gradC);
    curvatureForces(pairs_, scene_.surfaceTension.alpha, scene_.dx, ps_.nFluid, ps_, surfaceForce_);
    return;
  }
  ps_.mapToGhosts(ps_.Pi, [](const GhostMap& map, const Sym2& t) { return map.tensor(t); });
  ps_.copyToGhosts(ps_.hasPi);
}

// Generalized wall boundary condition (Adami, Hu & Adams 2012), fixed walls (a_w = 0):
//   p_w = (sum_f p_f W_wf + g . sum_f rho_f (r_w - r_f) W_wf) / sum_f W_wf,
//   v_w = 2 v_wall - sum_f v_f W_wf / sum_f W_wf   (no-slip, used by the viscous term only).
void Solver::extrapolateWalls() {
  const Vec2 g = scene_.gravity;
  const size_t w0 = ps_.wallBegin(), w1 = w0 + ps_.nWall;
#pragma omp parallel for schedule(static)
  for (size_t w = w0; w < w1; ++w) {
    double sumW = 0.0, sumPW = 0.0;
    Vec2 sumRhoRW = Vec2::Zero(), sumVW = Vec2::Zero();
    for (uint32_t k = pairs_.start[w]; k < pairs_.start[w + 1]; ++k) {
      const int32_t f = pairs_.j[k];
      if (ps_.phase[f] == kSolid) continue;  // wall-wall pairs exist only for the wall stress
      const double W = pairs_.W[k];
      sumW += W;
      sumPW += ps_.p[f] * W;
      sumRhoRW += ps_.rho[f] * W * (ps_.r[w] - ps_.r[f]);
      sumVW += W * ps_.v[f];
    }
    if (sumW > 0.0) {
      ps_.p[w] = (sumPW + g.dot(sumRhoRW)) / sumW;
      ps_.v[w] = -sumVW / sumW;
    } else {
      ps_.p[w] = 0.0;
      ps_.v[w] = Vec2::Zero();
    }
  }
}

// Momentum equation (paper eq. 6) in the Hu-Adams inter-particle form, F = dW/dr:
//   pressure:  -(1/m_i) sum_j (p_i/sigma_i^2 + p_j/sigma_j^2) F_ij e_ij
//   viscosity: (1/m_i) sum_j 2 eta_i eta_j/(eta_i + eta_j) (1/sigma_i^2 + 1/sigma_j^2) F_ij v_ij/r_ij
//   surface tension: (1/m_i) sum_j (Pi_i/sigma_i^2 + Pi_j/sigma_j^2) . e_ij F_ij  (eqs. 9-10)
//   body force g.
// A wall pair uses the wall's extrapolated p and, for no-slip, its mirrored velocity;
// a free-slip wall pair has no viscous part. The harmonic-mean eta of a wall pair is the fluid's.
void Solver::computeAccelerations() {
  const Vec2 g = scene_.gravity;
  const bool surfaceTension = scene_.surfaceTension.on;
  // Corrected model: a wall neighbour takes the fluid particle's own tensor (see WettingProps).
  const bool mirrorWall = scene_.wetting.model == WettingProps::Model::Corrected &&
                          scene_.wetting.wallStress == WettingProps::WallStress::Mirror;
  // The line-force closure: the wall-parallel part of each fluid particle's wall surface-stress
  // pairs is recorded, so that Wetting::applyLineForces can replace its sum at each contact
  // line by Young's force.
  const bool lineForce = scene_.wetting.model == WettingProps::Model::Corrected &&
                         scene_.wetting.closure == WettingProps::Closure::LineForce;
  const size_t nF = ps_.nFluid;
  if (lineForce) wallTangentialStress_.resize(nF), wallTangentialShear_.resize(nF);  // every row writes its own below
  Vec2* __restrict wallTan = lineForce ? wallTangentialStress_.data() : nullptr;
  Vec2* __restrict wallShear = lineForce ? wallTangentialShear_.data() : nullptr;
  const Vec2* __restrict wallT = wallTangent_.data();
  // Per particle once rather than per pair: 1/sigma^2 and p/sigma^2.
  const size_t n = ps_.size();
  invS2_.resize(n);
  pTerm_.resize(n);
  // With the transport-velocity form the momentum takes p - b (one b for both phases, Scene)
  // and b's pair force goes to the particles' drift instead (transportAcc_, used by move).
  const bool transport = scene_.backgroundForce == Scene::BackgroundForce::Transport;
  const double bMomentumOff = transport ? scene_.phases[kLiquid].background : 0.0;
  if (transport) transportAcc_.resize(ps_.nFluid);
  Vec2* __restrict transportAcc = transport ? transportAcc_.data() : nullptr;
#pragma omp parallel for schedule(static)
  for (size_t k = 0; k < n; ++k) {
    invS2_[k] = 1.0 / (ps_.sigma[k] * ps_.sigma[k]);
    pTerm_[k] = (ps_.p[k] - bMomentumOff) * invS2_[k];
  }
  // A free surface has no background pressure to keep the liquid in compression. Against the
  // tensile instability where p < 0: Sun et al.'s (2018) control (below) and Monaghan's (2000)
  // artificial stress on the pairs,
  //   + (R_i + R_j) f_ij^4,  R = eps |p| / sigma^2 where p < 0 (eps = 0.2), f_ij = W_ij / W(dx).
  const bool freeSurface = scene_.freeSurface;
  if (freeSurface) {
    tensile_.resize(n);
#pragma omp parallel for schedule(static)
    for (size_t k = 0; k < n; ++k) tensile_[k] = ps_.p[k] < 0.0 ? -kArtificialStress * pTerm_[k] : 0.0;
  }
  const double invWdx = freeSurface ? 1.0 / kernel_.W(scene_.dx) : 0.0;
  const double* __restrict tensile = freeSurface ? tensile_.data() : nullptr;
  const double* __restrict pairW = freeSurface ? pairs_.W.data() : nullptr;
  // The pair viscosity by phases: the harmonic mean of two fluids; a wall pair the fluid's own.
  double etaPair[kNumPhases][kNumPhases];
  for (int a = 0; a < kNumPhases; ++a)
    for (int b = 0; b < kNumPhases; ++b) {
      const double ea = eta_[a], eb = eta_[b];
      etaPair[a][b] = b == kSolid ? ea : ea + eb > 0.0 ? 2.0 * ea * eb / (ea + eb) : 0.0;
    }
  const uint32_t* __restrict start = pairs_.start.data();
  const int32_t* __restrict nb = pairs_.j.data();
  const double* __restrict fr = pairs_.Fr.data();
  const double* __restrict invS2 = invS2_.data();
  const double* __restrict pTerm = pTerm_.data();
  const Vec2* __restrict r = ps_.r.data();
  const Vec2* __restrict v = ps_.v.data();
  const int32_t* __restrict phase = ps_.phase.data();
  const uint8_t* __restrict noSlip = ps_.noSlip.data();
  const uint8_t* __restrict hasPi = ps_.hasPi.data();
  const Sym2* __restrict Pi = ps_.Pi.data();
  // The curvature form's force (curvatureForces) in place of the stress pairs.
  const bool curvature = surfaceTension && scene_.surfaceTension.form == SurfaceTensionProps::Form::Curvature;
  const bool stressPairs = surfaceTension && !curvature;
  const Vec2* __restrict csf = curvature ? surfaceForce_.data() : nullptr;
  const double* __restrict fillI = fill_.data();
// Static, contiguous rows: each thread reads the pair data PairList::refresh wrote on it (the
// interface rows cost more and sit together, but a dynamic split read the other core's cache
// lines: relax60 1.34x faster on 2 threads this way, the two-phase water impact 3% slower).
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < ps_.nFluid; ++i) {
    const double invS2i = invS2[i];
    // Tensile-instability control (Sun et al. 2018) at a free surface: a particle under
    // tension inside the liquid takes p_j - p_i in place of p_i + p_j.
    const double pTermI = freeSurface && pTerm[i] < 0.0 && fillI[i] >= kFreeSurfaceFillCut ? -pTerm[i] : pTerm[i];
    const double* etaI = etaPair[phase[i]];
    const Vec2 ri = r[i], vi = v[i];
    const bool piI = stressPairs && hasPi[i];
    const Sym2 piTermI = Pi[i] * invS2i;
    Vec2 force = Vec2::Zero(), stWallTan = Vec2::Zero(), shearWallTan = Vec2::Zero(), unitPressure = Vec2::Zero();
    for (uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const int32_t j = nb[k];
      const double Fr = fr[k];
      const Vec2 dr = ri - r[j];
      if (transportAcc) unitPressure += (invS2i + invS2[j]) * Fr * dr;
      double pair = pTermI + pTerm[j];
      if (tensile) {
        const double f = pairW[k] * invWdx, f2 = f * f;
        pair += (tensile[i] + tensile[j]) * f2 * f2;
      }
      force -= pair * Fr * dr;
      if (stressPairs && (piI || hasPi[j])) {
        const Sym2& piJ = mirrorWall && phase[j] == kSolid ? Pi[i] : Pi[j];
        const Vec2 st = Fr * ((piTermI + piJ * invS2[j]) * dr);
        force += st;
        if (wallTan && phase[j] == kSolid) {
          const Vec2 t = wallT[j - nF];
          stWallTan += st.dot(t) * t;
        }
      }
      if (phase[j] == kSolid && !noSlip[j]) continue;  // free-slip wall: no viscous part
      const Vec2 viscous = etaI[phase[j]] * (invS2i + invS2[j]) * Fr * (vi - v[j]);
      force += viscous;
      if (wallShear && phase[j] == kSolid) {
        const Vec2 t = wallT[j - nF];
        shearWallTan += viscous.dot(t) * t;
      }
    }
    if (csf) force += csf[i];
    ps_.a[i] = force / ps_.m[i] + g;
    if (wallTan) wallTan[i] = stWallTan, wallShear[i] = shearWallTan;
    if (transportAcc) transportAcc[i] = -bMomentumOff / ps_.m[i] * unitPressure;
  }
}

double Solver::maxSpeed2() const {
  double vmax2 = 0.0;
  for (size_t i = 0; i < ps_.nFluid; ++i) vmax2 = std::max(vmax2, ps_.v[i].squaredNorm());
  return vmax2;
}

double Solver::chooseTimeStep(double vmax2) {
  const double h = kernel_.h();
  double cmax = 0.0, minNuInv = std::numeric_limits<double>::infinity();
  for (int ph : {kLiquid, kGas}) {
    const PhaseProps& p = scene_.phases[ph];
    if (!p.present) continue;
    cmax = std::max(cmax, p.c0);
    if (p.mu > 0.0) minNuInv = std::min(minNuInv, p.rho0 / p.mu);
  }
  double limit = 0.25 * h / (cmax + std::sqrt(vmax2));
  dtLimit_ = DtLimit::Acoustic;
  const double viscous = 0.125 * minNuInv * h * h;
  if (viscous < limit) {
    limit = viscous;
    dtLimit_ = DtLimit::Viscous;
  }
  const double gNorm = scene_.gravity.norm();
  if (gNorm > 0.0 && 0.25 * std::sqrt(h / gNorm) < limit) {
    limit = 0.25 * std::sqrt(h / gNorm);
    dtLimit_ = DtLimit::BodyForce;
  }
  if (scene_.surfaceTension.on) {
    double rhoMin = std::numeric_limits<double>::infinity();
    for (int ph : {kLiquid, kGas})
      if (scene_.phases[ph].present) rhoMin = std::min(rhoMin, scene_.phases[ph].rho0);
    // Brackbill's limit takes the mean density of the interface's two sides: at a free
    // surface half the liquid's (the capillary waves run sqrt(2) faster without a gas).
    if (scene_.freeSurface) rhoMin *= 0.5;
    const double capillary = 0.25 * std::sqrt(rhoMin * h * h * h / (2 * kPi * scene_.surfaceTension.alpha));
    if (capillary < limit) {
      limit = capillary;
      dtLimit_ = DtLimit::Capillary;
    }
  }
  if (scene_.fixedDt && *scene_.fixedDt <= limit) {
    dtLimit_ = DtLimit::Fixed;
    return *scene_.fixedDt;
  }
  return limit;
}

}  // namespace droplet_sph
