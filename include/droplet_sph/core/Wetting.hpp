// Contact lines and the paper's corrected wetting model (method.md 2):
//  - contact lines located every step on every wall from the first fluid layer;
//  - eq. 13: wall particles take a temporary colour (liquid or gas) from the drop profile
//    extended into the wall as a straight line through the triple point (half-plane test);
//  - eq. 12: contact-line particles get the normal n = n_wall cos(theta_D) + t_wall sin(theta_D);
//  - theta_D fixed, or Kistler's law (eq. 16) from the contact-line speed every step.
#pragma once
#include <string>
#include <vector>

#include "droplet_sph/core/DynamicAngle.hpp"
#include "droplet_sph/core/Kernels.hpp"

#include "droplet_sph/core/ParticleSet.hpp"
#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Surface.hpp"

namespace droplet_sph {

// One wall the fluid meets: a piece of solid surface (Surface.hpp), today a domain side.
struct Wall {
  SurfacePiece surface = SurfacePiece::halfPlane(Vec2::Zero(), Vec2::UnitY(), Vec2::UnitX());
  int side = -1;   // the domain side it is (kLeft ...), -1 for a body
  int solid = -1;  // the body: index into scene.solids
  double height(const Vec2& p) const { return surface.distance(p); }  // above the surface
  double s(const Vec2& p) const { return surface.coordinate(p); }     // along it
  Vec2 at(double s) const { return surface.at(s); }
  SurfacePoint closest(const Vec2& p) const { return surface.closest(p); }
};
// The scene's walls: its wall sides, s running with the side's axis (+x or +y).
std::vector<Wall> sceneWalls(const Scene& scene);
// The wall p lies nearest to, the least height above it (index into walls), -1 if there is none.
int nearestWall(const std::vector<Wall>& walls, const Vec2& p);
// The wall that p lies deepest behind (index into walls), -1 if it is behind none.
int deepestWall(const std::vector<Wall>& walls, const Vec2& p);

struct ContactLine {
  int wall = 0;                       // index into the wall sides
  double s = 0.0;                     // position along the wall
  Vec2 point = Vec2::Zero();          // the triple point, on the wall surface
  double layerHeight = 0.0;           // mean height above the wall of the two particles it lies between
  Vec2 towardGas = Vec2::UnitX();     // wall tangent pointing from the liquid to the gas
  Vec2 wallNormal = Vec2::UnitY();    // the wall's at the point, into the fluid
  Vec2 wallTangent = Vec2::UnitX();   // the wall's at the point: s grows along it
  Vec2 normal(double theta) const {   // eq. 12: liquid-to-gas interface normal
    return wallNormal * std::cos(theta) + towardGas * std::sin(theta);
  }
  bool gasTowardPlusS() const { return towardGas.dot(wallTangent) > 0; }  // it closes a liquid segment
};

// Contact lines on every wall side: where the phase changes between neighbours of the
// first fluid layer (height < dx; ghosts included, so mirrored lines appear too), midway
// between the outermost liquid particle and its gas neighbour, on the wall surface. Runs of
// a single particle are treated as noise; a gap of more than 2 dx breaks a run. With gas: none
// a run that ends at a particle of the free surface (gradC != 0, from the last surface stress)
// meets the outside one dx on, unless that site lies behind a wall.
// `layers[w]` gets the phase counts of wall w's first layer.
struct FirstLayer {
  size_t liquid = 0, total = 0;
  int majority() const { return 2 * liquid > total ? kLiquid : kGas; }  // kGas if empty
};
// Ghosts count only within the kernel support outside the domain: the solver may keep
// images a little farther out (its neighbour-list skin), and they must not change the result.
std::vector<ContactLine> findContactLines(const ParticleSet& ps, const Scene& scene,
                                          const std::vector<Wall>& walls,
                                          std::vector<FirstLayer>* layers = nullptr);

// The wall with the most liquid in its first layer (-1 if none has any).
int wettedWall(const std::vector<FirstLayer>& layers);

// The wetted base on wall `k` along the wall: the longest liquid segment between its
// contact lines (ghost images included), so that small fragments and droplets thrown off
// the drop do not count. A segment open toward a symmetry plane continues in its mirror
// image (a half drop); open toward a wall, it reaches that wall. False without lines.
bool baseExtent(const Scene& scene, const std::vector<Wall>& walls, int k,
                const std::vector<ContactLine>& lines, double& sMin, double& sMax);

// The theta_D the corrected model reaches within 3 degrees (bench/angle_range.sh at 0.5/30
// and 0.5/45, bench/RESULTS.md "Contact-angle range"). With eq. 12 as written the rest at
// theta_D is unstable outside 45-135 degrees and the drop stalls near the ends of that range
// (15 degrees reaches ~41 at 0.5/30 and ~45 at 0.5/45, 175 ~122); wetting.band_scaling
// extends the low end to 30. The line-force closure reaches 30-160 within 1.3 degrees at
// 0.5/45; below 30 the wedge creeps and stops short (10 -> 20, 20 -> 25 at t = 12), above 160
// the drop stops short or leaves the wall (165 -> 162.4; 170 lifts off and lands again).
constexpr double kReachedThetaMinDeg = 45.0, kReachedThetaMinBandScaledDeg = 30.0, kReachedThetaMaxDeg = 135.0;
constexpr double kReachedLineForceMinDeg = 30.0, kReachedLineForceMaxDeg = 160.0;

// "" unless the corrected model is asked for a theta_D (static), theta_e (Kistler) or a
// hysteresis end (theta_r, theta_a) outside that range; then a one-line note naming the
// value, the range and what to expect.
std::string angleRangeNote(const WettingProps& w);

// A contact line's pinning state under the hysteresis laws, kept to the next step.
struct LineAnchor {
  int wall = 0;
  Vec2 point = Vec2::Zero(), towardGas = Vec2::Zero();
  double u0 = 0;      // where the line was anchored, along towardGas (point . towardGas)
  double force0 = 0;  // the line force there (per unit length, along towardGas)
};

// What a restart needs of the wetting state (the rest is rebuilt every step).
struct WettingState {
  WettingProps::AngleLaw law = WettingProps::AngleLaw::Static;
  double theta = 0, thetaE = 0, lineSpeed = 0;
  std::deque<SlopeFilter::Sample> speedSamples;
  double thetaA = 0, thetaR = 0;  // hysteresis laws (radians)
  std::vector<LineAnchor> anchors;
};

class Wetting {
public:
  explicit Wetting(const Scene& scene);

  // Locates the contact lines, measures the contact-line speed, sets theta_D by the angle
  // law and, for the corrected model with the gradC correction, gives every wall particle
  // its temporary colour (ps.colour). Call after the positions (and ghosts) are final for
  // the step at `time`.
  void update(ParticleSet& ps, double time);
  // Eq. 12 at the contact-line particles (liquid n, gas -n), keeping |gradC| (scaled per
  // line with wetting.band_scaling); call after the surface stress is computed. Closure
  // Eq12 only.
  void correctNormals(ParticleSet& ps);
  // Closure LineForce (Young's force, method.md 7). The walls' surface-stress pairs act in full
  // (they carry the part of the interface's stress band that lies inside the wall, and with it
  // the interface's tension near the wall); wallTangential[i] is the wall-parallel part of
  // fluid particle i's. At each contact line l that part, summed over the fluid nearest to l
  // (S_l: the interface's traction on the wall at l), is taken back and the solid's own line
  // force put in its place, both spread over the fluid near the triple point x_l with the
  // kernel (wetting.line_force_on: liquid - over the liquid alone; line_force_reach R: with
  // W(|r_i - x_l| / R) in place of W(|r_i - x_l|)): Young's force alpha cos(theta_l) t_gas by mass,
  //   a_i += alpha cos(theta_l) t_gas W(|r_i - x_l|) / sum_j m_j W(|r_j - x_l|),
  // and the traction by volume (V = m / rho0 of the phase), as the stress pairs put it there,
  //   f_i -= S_l V_i W(|r_i - x_l|) / sum_j V_j W(|r_j - x_l|),
  // so that at a density ratio of 1000 a gas particle gives back its own share of S_l rather
  // than almost none (with the mass weights it kept its stress-pair force, an acceleration
  // 1000 times the liquid's, and a gas particle trapped at the wall under the glycerin drop
  // was driven into the floor). With equal rho0 the two weights are the same. Ghosts are in
  // the sums, so that a line near a symmetry plane or periodic side shares its force with its
  // image. The walls' net wall-parallel surface force at l is then exactly alpha cos(theta_l)
  // toward the gas when no ghost lies within a kernel support of x_l (a ghost's share goes to
  // no real particle). A fluid particle whose nearest wall has no line loses its wall-parallel
  // part on the spot (no line, no wall-parallel surface force). Call after the accelerations;
  // the walls take the reaction (wallReaction).
  // wallShear: per fluid particle the wall-parallel viscous force of its wall pairs, summed per
  // line as lineWallShear.
  void applyLineForces(ParticleSet& ps, const Kernel& kernel, const std::vector<Vec2>& wallTangential,
                       const std::vector<Vec2>& wallShear);
  // Per contact line (as contactLines()): the theta_D applied there, radians. Under the
  // hysteresis laws the line force is a static friction: F_l = F_0 - k (u_l - u_0) with u the
  // line's position toward the gas, anchored where it last slipped and held inside
  // [alpha cos theta_a, alpha cos theta_r]; at a bound the anchor follows the line (it slips),
  // so a line advances only at theta_a and recedes only at theta_r, and theta_l = acos(F_l / alpha).
  // k = wetting.pinning_stiffness alpha / dx; a new line starts at the middle of the window.
  const std::vector<double>& lineThetas() const { return lineTheta_; }
  // The walls' reaction to the wall-parallel surface forces they exert on the fluid this step
  // (line forces and wall-parallel stress pairs, minus their total): momentum lost by the
  // fluid goes into the fixed walls.
  Vec2 wallReaction() const { return wallReaction_; }
  // Per contact line (as contactLines(), closure line_force), this step: the walls' viscous
  // wall-parallel force on the fluid whose nearest line it is, toward the gas. Young's force
  // alone balances a line at rest only where this is zero: a steady flow along the wall near a
  // line (a spurious current) drags on it, and the line rests where alpha cos(theta_act)
  // balances Young's force plus that drag.
  const std::vector<double>& lineWallShear() const { return lineWallShear_; }
  // The window of the hysteresis laws this step, radians: [receding, advancing] (under
  // kistler_hysteresis moved by the line speed, eq. 16 and its mirror); NaN for other laws.
  double thetaAdvancing() const { return thetaAdv_; }
  double thetaReceding() const { return thetaRec_; }
  // The hysteresis pair (radians, 0 < theta_r <= theta_a < pi) from now on, static or with
  // Kistler's law on both ends; needs closure LineForce.
  void setHysteresis(double thetaR, double thetaA, bool kistler);

  const std::vector<Wall>& walls() const { return walls_; }
  const std::vector<ContactLine>& contactLines() const { return lines_; }
  double thetaD() const { return theta_; }  // radians (hysteresis: the mean of the lines')
  // A fixed theta_D (radians) from now on.
  void setStatic(double theta) { law_ = WettingProps::AngleLaw::Static, theta_ = theta, thetaAdv_ = thetaRec_ = NAN; }
  // Kistler's law around theta_e (radians) from now on.
  void setKistler(double thetaE) {
    law_ = WettingProps::AngleLaw::Kistler, thetaE_ = thetaE, thetaAdv_ = thetaRec_ = NAN;
  }
  WettingProps::AngleLaw law() const { return law_; }
  double thetaE() const { return thetaE_; }  // radians (the law's; NaN while static)
  // Contact-line speed d(base half-width)/dt, positive when advancing, smoothed over
  // wetting.speed_window (SlopeFilter); NaN before the drop touches a wall.
  double lineSpeed() const { return lineSpeed_; }
  // Ca = mu_liquid U / alpha of that speed (eq. 16).
  double lineCapillaryNumber() const;

  WettingState state() const {
    return {law_, theta_, thetaE_, lineSpeed_, speed_.samples(), thetaA_, thetaR_, anchors_};
  }
  void restore(const WettingState& s) {
    law_ = s.law, theta_ = s.theta, thetaE_ = s.thetaE, lineSpeed_ = s.lineSpeed;
    speed_.restore(s.speedSamples);
    thetaA_ = s.thetaA, thetaR_ = s.thetaR, anchors_ = s.anchors;
  }

private:
  const Scene& scene_;
  std::vector<Wall> walls_;
  std::vector<ContactLine> lines_;
  std::vector<FirstLayer> layers_;
  // Per fluid particle: the index of the contact line whose eq. 12 zone holds it, or -1.
  std::vector<int32_t> zoneLine_;
  // Per wall particle (fixed): the wall it lies deepest behind (-1: none) and its coordinate there.
  std::vector<int32_t> wallOf_;
  std::vector<double> wallS_;
  // The window of the hysteresis laws at the current line speed.
  void updateWindow();
  WettingProps::AngleLaw law_;
  double theta_, thetaE_;
  double thetaA_, thetaR_;        // the hysteresis pair (radians)
  double thetaAdv_, thetaRec_;    // this step's window (NaN unless a hysteresis law)
  SlopeFilter speed_;
  double lineSpeed_;
  std::vector<double> lineTheta_;
  std::vector<LineAnchor> anchors_;
  Vec2 wallReaction_ = Vec2::Zero();
  std::vector<double> lineWallShear_;
};

}  // namespace droplet_sph
