// A scene: everything a run needs, loaded from YAML and validated on load.
#pragma once
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "droplet_sph/core/DropModes.hpp"
#include "droplet_sph/core/Kernels.hpp"
#include "droplet_sph/core/Surface.hpp"
#include "droplet_sph/core/Types.hpp"

namespace droplet_sph {

// `text` on one line: control characters (a newline inside a quoted YAML value, a raw byte
// quoted back by the YAML parser) written as \n, \t or \xNN.
std::string oneLine(const std::string& text);

// Bad scene input. what() is one line naming the key, the value and what is allowed.
struct SceneError : std::runtime_error {
  explicit SceneError(const std::string& message) : std::runtime_error(oneLine(message)) {}
};

// One fluid phase (paper eq. 7 closes the equations per phase).
struct PhaseProps {
  bool present = false;
  double rho0 = 1.0;        // reference density
  double mu = 0.0;          // dynamic viscosity
  double gamma = 7.0;       // Tait exponent: 7 liquid, 1.4 gas
  double P0 = 0.0;          // reference pressure, = rho0 c0^2 / gamma
  double c0 = 0.0;          // artificial sound speed
  double background = 0.0;  // background pressure b >= 0 (`auto`: kAutoBackground alpha / h)
};

// A region of the initial lattice given to one phase. Later bodies overwrite earlier
// ones; the fill phase takes what no body claims. A circle centred on a symmetry plane
// is a half drop, centred on two of them a quarter drop.
struct Body {
  enum class Shape { Circle, Box, Cap } shape = Shape::Circle;
  int phase = kLiquid;
  Vec2 center = Vec2::Zero();  // circle: its centre; cap: the middle of its base on the wall
  double radius = 0.0;         // circle: its radius; cap: R0 = sqrt(2 A / pi), the radius of
                               // the half disc (90-degree cap) of the same area, so that D0 = 2 R0
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // box corners
  Vec2 velocity = Vec2::Zero();
  // Cap: a circular segment of area `area` on a wall side or a solid's flat face, meeting it
  // at thetaDeg inside the liquid (method.md 7): R = sqrt(A / (t - sin t cos t)), its circle's
  // centre R cos t below the wall surface (above it for t > 90 degrees).
  int wall = kBottom;   // a domain side, or -1: on solids[solid]
  int solid = -1;
  // On a circular solid the liquid is the drop's disc outside it (exactCylinderCap), not cut
  // by the tangent at the base's middle; in a wedge (a solid's reflex vertex, `center` its
  // apex, `wallNormal` its bisector) the wedge's part under the arc (exactWedgeCap).
  enum class CapOn { Face, Circle, Wedge } capOn = CapOn::Face;
  double area = 0.0, thetaDeg = 90.0;
  Vec2 capCentre = Vec2::Zero(), wallNormal = Vec2::UnitY();  // normal into the fluid
  double capRadius = 0.0;
  double wedgeHalf = 0.0, wedgeChord = 0.0, capBulge = 1.0;  // a wedge's half-opening, the chord's
                                                            // distance from the apex, Cap::bulge

  bool contains(const Vec2& p) const {
    switch (shape) {
      case Shape::Circle: return (p - center).squaredNorm() < radius * radius;
      case Shape::Cap: {
        const bool inDisc = (p - capCentre).squaredNorm() < capRadius * capRadius;
        if (capOn == CapOn::Circle) return inDisc;
        if (capOn == CapOn::Face) return inDisc && wallNormal.dot(p - center) > 0.0;
        const Vec2 q = p - center;
        const double along = wallNormal.dot(q), across = std::abs(wallNormal.x() * q.y() - wallNormal.y() * q.x());
        if (!(across < along * std::tan(wedgeHalf))) return false;  // outside the wedge
        return capBulge > 0 ? along < wedgeChord || inDisc : along < wedgeChord && !inDisc;  // straight: no disc
      }
      case Shape::Box: break;
    }
    return p.x() >= lo.x() && p.x() < hi.x() && p.y() >= lo.y() && p.y() < hi.y();
  }
};

// A solid body in the domain (`phase: solid`): a wall beside the domain's sides,
// filled with wall particles in layers that follow its surface (SurfacePiece::wallParticles).
struct Solid {
  std::string key;  // "bodies.N": its place in the scene file, for messages
  SurfacePiece surface;
  bool noSlip = true;
  // Its wettability (with the static angle law): theta_deg for the whole
  // body, segments [from, to) of its surface coordinate for parts of it (a stripe); where
  // neither says, wetting.theta_deg.
  struct Segment {
    double from, to, thetaDeg;
  };
  double thetaDeg = std::nan("");
  std::vector<Segment> segments;
  // Or its own hysteresis pair (with angle_law hysteresis): theta_r_deg <= theta_a_deg.
  double thetaADeg = std::nan(""), thetaRDeg = std::nan("");
  bool ownWettability() const { return !std::isnan(thetaDeg) || !segments.empty(); }
  bool ownHysteresis() const { return !std::isnan(thetaADeg); }
  double thetaAtDeg(double s, double fallbackDeg) const {
    for (const Segment& g : segments)
      if (s >= g.from && s < g.to) return g.thetaDeg;
    return std::isnan(thetaDeg) ? fallbackDeg : thetaDeg;
  }
};

// Liquid-gas surface tension (paper eqs. 9-10); off when the scene has no
// surface_tension section.
struct SurfaceTensionProps {
  bool on = false;
  double alpha = 0.0;  // alpha^lg
  // The surface stress tensor's isotropic part (SurfaceTension.hpp, surfaceStress):
  //  Lafaurie: alpha |gradC| (I - n n) (Lafaurie et al. 1994): tension along the interface and
  //            no normal stress, so the pressure is continuous through the interface's band.
  //  HuAdams:  alpha |gradC| (I/d - n n) (Hu & Adams 2006, the paper's eqs. 9-10): the same
  //            force on a closed interface, but a normal stress -alpha |gradC| / 2 that the
  //            pressure must match inside the band (a density dip there).
  enum class Tensor { Lafaurie, HuAdams } tensor = Tensor::Lafaurie;
  // The isotropic coefficient c of alpha |gradC| (c I - n n).
  double isotropic() const { return tensor == Tensor::Lafaurie ? 1.0 : 0.5; }
  // How the interface's force enters the momentum equation:
  //  Stress:    the divergence of the tensor above (eqs. 9-11), pairwise, momentum-conserving;
  //             its tension alpha |gradC| along the interface pulls the band's particles
  //             together, and the background pressure must hold them apart.
  //  Curvature: the continuum surface force alpha kappa gradC_l (Brackbill, Kothe & Zemach
  //             1992), kappa = -div n from the normals of both phases (SurfaceTension.hpp,
  //             curvatureForces): a force normal to the interface only, no tension in the band.
  // A free surface (gas: none) always takes the curvature form.
  enum class Form { Stress, Curvature } form = Form::Stress;
};

// How the contact angle is imposed at walls (method.md 2). Needs surface tension.
struct WettingProps {
  enum class Model { None, ThreePhase, Corrected } model = Model::None;
  // three_phase (Hu & Adams): the walls are a third phase; Young: alpha_lg cos(theta) = alpha_sg - alpha_sl.
  double alphaSL = 0.0, alphaSG = 0.0;
  // corrected (the paper): theta_D, and its two corrections, each switchable.
  double thetaDeg = 90.0;  // the fixed theta_D (static law), the start value (kistler)
  // theta_D fixed, or Kistler's law (eq. 16) around theta_e from the contact-line speed
  // (method.md 3), measured as the least-squares slope of the base half-width over the last
  // speedWindow of time (default 2% of the end time).
  // Hysteresis (needs closure LineForce): each line's force is a static friction held
  // between alpha cos(theta_a) and alpha cos(theta_r) (Wetting::lineThetas), so a line
  // advances only at theta_a, recedes only at theta_r and stays pinned in between;
  // KistlerHysteresis moves the two ends by eq. 16 with the line speed (advancing from
  // theta_a, receding from theta_r by the mirrored form).
  enum class AngleLaw { Static, Kistler, Hysteresis, KistlerHysteresis } law = AngleLaw::Static;
  double thetaEDeg = 90.0;
  double thetaADeg = 90.0, thetaRDeg = 90.0;  // advancing, receding (hysteresis laws)
  double pinningStiffness = 0.25;  // hysteresis laws: the line's holding force per displacement, alpha/dx
  bool hysteresis() const { return law == AngleLaw::Hysteresis || law == AngleLaw::KistlerHysteresis; }
  // How the wall imposes the angle at a contact line (method.md 2, 7):
  //  Eq12:      the paper: eq. 12 normals at the contact-line particles (with eq. 13). The
  //             line rests at theta_D only for 45-135 degrees (bench/RESULTS.md).
  //  LineForce: Young's force, after the contact-line force of Huber et al. (2016): at each
  //             contact line the interface's wall-parallel traction on the wall is taken back
  //             and the solid's own line force alpha cos(theta_D) along the wall toward the gas
  //             put in its place, spread over the fluid near the triple point (reaction on the
  //             wall; Wetting::applyLineForces). With the interface's own pull,
  //             -alpha cos(theta_act), the net force at the line is alpha (cos theta_D -
  //             cos theta_act): zero at theta_D and restoring on both sides at every angle.
  //             Eq. 12 and band scaling are unused; wall_stress defaults to colour.
  enum class Closure { Eq12, LineForce } closure = Closure::Eq12;
  // Which particles take the line force (closure line_force): Young's force and the traction
  // it replaces act on the particles within line_force_reach kernel supports of the triple
  // point, with W(r / reach). Fluid: both phases, one support. Liquid: the liquid only (two
  // supports by default, where the liquid wedge of a small angle holds enough particles). At
  // rest the two differ by the share of the gas: a force on the gas beside a no-slip wall is
  // carried into the wall by a current along it (Wetting::lineWallShear), not to the line.
  enum class LineForceOn { Fluid, Liquid } lineForceOn = LineForceOn::Fluid;
  double lineForceReach = 1.0;
  double speedWindow = 0.0;
  bool normalCorrection = true;  // eq. 12 at contact-line particles
  bool gradCCorrection = true;   // eq. 13: wall particles take the colour of the extended profile
  int contactLayers = 2;         // fluid layers above the wall that count as "at the contact line"
  double contactWidth = 1.0;     // ... within this many dx of the triple point along the wall
                                 // (1: the particles on either side of it; 2 and more over-spread)
  // What a wall particle contributes to the surface-stress pair sum of a fluid neighbour:
  //  Mirror: the fluid particle's own Pi (Pi_j = Pi_i per pair). With it the wall transmits
  //          the full contact-line traction alpha cos(theta_D) (method.md 2's f_cl).
  //  Zero:   Pi_wall = 0 literally; the pair sum then transmits only half of it (the missing
  //          wall half of the kernel sum), so the drop settles where cos(theta) = cos(theta_D)/2.
  //  Colour: walls carry Pi from their temporary colour: the part of the interface's stress
  //          band that lies inside the wall is there, so an interface that runs along the wall
  //          within a kernel support of it (a small-angle wedge) keeps its full tension. The
  //          default of closure line_force (with mirror, which repeats the fluid particle's
  //          own tensor all the way into the wall, the drop over-spreads at small angles and
  //          over-lifts at large ones: docs/validation.md, bench/RESULTS.md).
  enum class WallStress { Mirror, Zero, Colour } wallStress = WallStress::Mirror;
  // Band scaling (ours, not the paper's; bench/RESULTS.md "Contact-angle range"): the
  // corrected particles' stress is scaled by sin(theta_act) / sin(theta_D), with sin(theta_act)
  // the |gradC|-weighted mean of |n_raw . t_wall| over the line's liquid particles. The wall
  // then pushes with about alpha cos(theta_D) whatever angle the drop makes, which is what
  // keeps theta_D a stable rest outside 45-135 degrees. For drops near rest: on a fast line
  // (impacts) it brakes too hard. Off: eq. 12 as written.
  bool bandScaling = false;
  // Young's angle of the three-phase coefficients, radians (NaN outside [-1, 1]).
  double youngAngle(double alphaLG) const { return std::acos((alphaSG - alphaSL) / alphaLG); }
};

// A velocity field given to the fluids at a time (at_time), for the oscillating drop:
//  Eq14:       the divergence-free mode-2 field of paper eq. 14 (with the sign of V_y fixed, see
//              method.md 5, case rod) in the liquid, the gas set to rest: it excites mode 2 and
//              others (6, 10, ...), and its vorticity and the gas's shear layer decay beside it.
//  Mode2Exact: the exact linear normal mode 2 of the two viscous fluids (DropModes.hpp,
//              dropModeField) in both, its interface r = R + eta(t) cos(2 theta) with eta(0) = 0
//              and eta's amplitude `amplitude` R: nothing but the mode is excited, to linear order.
struct VelocityField {
  bool on = false;
  enum class Type { Eq14, Mode2Exact } type = Type::Eq14;
  double V0 = 0.0, r0 = 0.0;          // Eq14
  double amplitude = 0.0;             // Mode2Exact: the interface's amplitude over R
  DropModeField mode;                 // Mode2Exact, for the drop's radius and both fluids
  Vec2 center = Vec2::Zero();
  double atTime = 0.0;
  Vec2 operator()(const Vec2& p, int phase) const;
};

// The most particles (fluid lattice sites, walls not counted) a scene may ask for: a guard
// against a mistyped dx running the machine out of memory (the bytes per particle are in
// docs/performance.md, from bench/memory_1m.sh), not a limit of the method.
constexpr double kMaxLatticeSites = 1.5e7;

// `background: auto` sets b = kAutoBackground alpha / h: the background pressure's pair force
// holds the lattice against the surface stress, whose scale is alpha / h, so a fixed beta =
// b h / alpha keeps the same balance at every resolution (below beta ~ 1 the interface opens,
// and the pinning band of a contact line grows with beta: bench/RESULTS.md, convergence).
constexpr double kAutoBackground = 1.5;

struct Scene {
  std::string name;
  std::string text;  // the YAML after --set overrides (stored with the output)

  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  double dx = 0.025;
  KernelType kernel = KernelType::QuinticSpline;
  double hOverDx = 1.0;
  int sortInterval = 100;  // steps between cell re-sorts of the particles
  // Neighbour-list skin as a fraction of the kernel support: the list (radius support + skin)
  // is rebuilt when a particle has moved half the skin since the last build, or after a
  // re-sort. 0: rebuilt every step. Results are the same to the bit for any skin.
  double skin = 0.05;
  // Where the phases' background pressure b acts (`resolution.background_force`):
  //  Momentum:  in the pressure of the momentum equation (p = p_EOS + b, paper eq. 7): its pair
  //             force vanishes on a lattice and holds the particles there, but wherever they
  //             disorder it does work, as a stiffness and a dissipation.
  //  Transport: in the particles' transport velocity only (Adami, Hu & Adams 2013): the
  //             momentum takes p - b, and the particles drift with v + dt/2 a_b,
  //             a_b,i = -(b / m_i) sum_j (1/sigma_i^2 + 1/sigma_j^2) F_ij e_ij, so that b orders
  //             them without a force on the flow (the A term, rho v (v_transport - v), of
  //             second order in the drift, is left out).
  enum class BackgroundForce { Momentum, Transport } backgroundForce = BackgroundForce::Momentum;

  std::array<BoundaryType, 4> boundary{BoundaryType::NoSlip, BoundaryType::NoSlip,
                                       BoundaryType::NoSlip, BoundaryType::NoSlip};
  std::array<PhaseProps, 2> phases;  // [kLiquid], [kGas]
  // gas: none (Solver.hpp): a free-surface liquid, no gas particles; the gas's region (fill,
  // gas bodies) is left empty and phases[kGas] is not present. The liquid's background
  // pressure is set to 0 (the value given is kept here for the run's note).
  bool freeSurface = false;
  double liquidBackgroundDropped = 0.0;
  int fillPhase = -1;                // -1: no fill
  std::vector<Body> bodies;
  Vec2 gravity = Vec2::Zero();
  SurfaceTensionProps surfaceTension;
  WettingProps wetting;
  VelocityField velocityField;
  std::vector<Solid> solids;  // the bodies with phase: solid, in file order

  std::optional<double> fixedDt;  // empty: adaptive
  double endTime = 1.0;
  // time.rest: the run ends before endTime once the liquid's kinetic energy, averaged over the
  // last restHold of simulated time (the output rows), is below restKineticEnergy and the
  // spread factor's drift over it is below restSpreadDrift (RestWatch; each NaN when not
  // asked for), and the summary's metrics average over that hold. Neither: off, the run goes
  // to endTime.
  double restKineticEnergy = std::nan("");
  double restSpreadDrift = std::nan("");
  double restHold = 0.0;
  bool stopsAtRest() const { return !std::isnan(restKineticEnergy) || !std::isnan(restSpreadDrift); }
  double outputInterval = 0.01;  // timeseries rows
  double frameInterval = 0.1;    // particle frames in run.h5
  bool writeFrames = true;

  double h() const { return hOverDx * dx; }
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
  // The first liquid circle or cap: the drop the diagnostics refer to (nullptr if none).
  const Body* drop() const {
    for (const Body& b : bodies)
      if (b.phase == kLiquid && b.shape != Body::Shape::Box) return &b;
    return nullptr;
  }
  // Coordinate of a side's line: x for left/right, y for bottom/top.
  double sideCoordinate(int side) const {
    return side == kLeft ? xmin : side == kRight ? xmax : side == kBottom ? ymin : ymax;
  }
  bool isWall(int side) const {
    return boundary[side] == BoundaryType::NoSlip || boundary[side] == BoundaryType::FreeSlip;
  }
};

// key=value overrides, key a dotted path ("phases.liquid.mu", "bodies.0.radius"),
// value parsed as YAML.
using Overrides = std::vector<std::pair<std::string, std::string>>;

// Parse "key=value"; throws SceneError on a malformed item.
std::pair<std::string, std::string> parseOverride(const std::string& item);

Scene loadSceneText(const std::string& yamlText, const Overrides& overrides = {});
Scene loadSceneFile(const std::string& path, const Overrides& overrides = {});

// "" or a one-line note: with gas: none, that the free surface is experimental (and the
// liquid's background pressure unused); otherwise a fluid's background pressure below the surface-stress scale
// alpha / h. There the interface opens (liquid interface particles fall to rho/rho0 ~ 0.86,
// spurious currents grow tenfold, the Laplace jump weakens: bench/RESULTS.md, the rod study),
// worse with every refinement at a fixed background; 1.5 alpha / h or more closes it.
std::string backgroundNote(const Scene& scene);

// "" or a one-line note: the quintic spline wider than h = 1.32 dx, where the lattice's
// neighbours sit inside its gradient's peak and particles pair (Scene.cpp).
std::string kernelNote(const Scene& scene);

}  // namespace droplet_sph
