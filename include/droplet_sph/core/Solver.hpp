// The Hu & Adams (2006) multiphase weakly compressible SPH solver in 2D.
// One step (kick-drift-kick velocity Verlet) reads as method.md section 1:
//   kick, drift, boundaries, neighbours, number density, EOS, walls, forces, kick.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "droplet_sph/core/CellGrid.hpp"
#include "droplet_sph/core/Kernels.hpp"
#include "droplet_sph/core/ParticleSet.hpp"
#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/SurfaceTension.hpp"
#include "droplet_sph/core/Wetting.hpp"

namespace droplet_sph {

// A blown-up run: NaN/Inf in a field, a particle that left the domain, or a time step
// collapsed below kDtCollapse of the first one (the velocities or forces ran away).
constexpr double kDtCollapse = 1e-6;
// Thrown by Solver::step for any of them.
struct BlowUpError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Which limit set the current time step (method.md 1, adaptive step).
enum class DtLimit { Fixed, Acoustic, Viscous, BodyForce, Capillary };
const char* dtLimitName(DtLimit l);

// Wall-clock seconds spent in each part of the step, summed over the run.
struct StepTimings {
  double integrate = 0, ghosts = 0, neighbours = 0, density = 0, wetting = 0, surfaceStress = 0,
         walls = 0, forces = 0, dt = 0;
  double total() const {
    return integrate + ghosts + neighbours + density + wetting + surfaceStress + walls + forces + dt;
  }
};

// Everything a bit-identical restart needs: the fluid particles in their current order,
// the clock, and the wetting state. Walls, ghosts, neighbours, densities, pressures and
// surface stresses are rebuilt from these.
struct SolverState {
  double time = 0, dt = 0;
  long steps = 0;
  DtLimit dtLimit = DtLimit::Fixed;
  bool velocityFieldApplied = false;
  std::vector<Vec2> r, v, a;
  std::vector<double> m;
  std::vector<double> sigma;  // number densities: a free surface's continuity state
  std::vector<int32_t> phase, colour, id;
  WettingState wetting;
};

// gas: none - the free-surface liquid (docs/validation.md "Free-surface liquid"; bench/RESULTS.md). What
// changes against two phases, each in one place:
//  - the number density by the continuity equation with delta-SPH's diffusion
//    (advanceNumberDensity); the summation only measures how full each support is (fill);
//  - surface tension in the CSF form at the liquid's surface (SurfaceTension.hpp,
//    freeSurfaceNormals / curvatureForces) on the particles whose support is less than
//    kFreeSurfaceFillCut full: the outermost one or two layers;
//  - the pressure: no background (the outside is at p = 0); where p < 0 inside the liquid the
//    tensile-instability control of Sun et al. (2018) and Monaghan's (2000) artificial stress
//    (computeAccelerations);
//  - the contact line at the end of the liquid's first layer (findContactLines), Young's force
//    with the interface's missing end pull (Wetting::applyLineForces), and the capillary time
//    step from half the liquid's density (chooseTimeStep).
constexpr double kFreeSurfaceFillCut = 0.97;
// A particle whose support is less full than this lies in the outermost layer (the
// diagnostics' interface points: dx / 2 out along its normal; a flat lattice's is 0.78 full at
// h = dx, 0.72 at 1.3 dx, its second layer 0.99 / 0.96).
constexpr double kOuterLayerFill = 0.88;
// delta-SPH's density diffusion coefficient and Monaghan's artificial stress factor, the
// values of those papers.
constexpr double kDensityDiffusion = 0.1, kArtificialStress = 0.2;

class Solver {
public:
  explicit Solver(const Scene& scene);
  // The wetting state refers to this solver's scene: no copies.
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Advances one time step. Throws BlowUpError if the state became invalid.
  void step();

  // Sets the velocity of every fluid particle to f(position, phase) and re-evaluates
  // the forces (initial velocity fields, tests).
  template <class F>
  void setVelocity(F&& f) {
    for (size_t i = 0; i < ps_.nFluid; ++i) ps_.v[i] = f(ps_.r[i], ps_.phase[i]);
    evaluateForces();
    dt_ = chooseTimeStep(maxSpeed2());
  }

  const Scene& scene() const { return scene_; }
  const ParticleSet& particles() const { return ps_; }
  const Kernel& kernel() const { return kernel_; }
  const PairList& pairs() const { return pairs_; }
  double time() const { return time_; }
  long stepCount() const { return steps_; }
  double dt() const { return dt_; }
  DtLimit dtLimit() const { return dtLimit_; }
  // Number density of the full initial lattice, sum_j W(r_ij) (walls use it).
  double latticeNumberDensity() const { return sigma0_; }
  // gas: none - how full each fluid particle's kernel support is, sum_j W_ij / sigma0 (1 inside
  // the liquid, about 0.6 in its outermost layer); empty for two phases.
  const std::vector<double>& supportFill() const { return fill_; }
  // Fluid particles that lie beyond a wall surface (should stay 0).
  size_t wallPenetrations() const;
  // How far the deepest of them is past the surface, in dx (0 if none). The wall's first
  // particle layer sits 0.5 dx past it.
  double maxWallPenetrationDepth() const;
  // Fluid particles a drift carried to a wall's first particle layer (half a dx behind its
  // surface) that the integrator put back in front of it (move), counted since the solver was
  // made or restored; a wall the flow does not press into keeps it at 0.
  size_t wallReflections() const { return wallReflections_; }
  const StepTimings& timings() const { return timings_; }
  // Pair-list (and ghost-set) builds so far; the steps in between only refresh the list.
  long pairListBuilds() const { return pairListBuilds_; }
  // Fluid particles that carry a surface stress this step (0 without surface tension).
  size_t interfaceParticles() const { return interfaceParticles_; }
  // The wetting state: wall sides, contact lines (corrected model: every step), theta_D.
  const Wetting& wetting() const { return wetting_; }
  // theta_D of the corrected model, radians in (0, pi); takes effect on the next step.
  // Throws std::invalid_argument outside (0, pi) or when the scene's model is not corrected.
  void setContactAngle(double theta);
  // Switches the corrected model to Kistler's law (eq. 16) around theta_e (radians, (0, pi))
  // from the next step; setContactAngle switches back to a fixed angle. Throws as above.
  void setDynamicContactAngle(double thetaE);
  // Switches the corrected model to contact-angle hysteresis from the next step: receding
  // theta_r, advancing theta_a (radians, 0 < theta_r <= theta_a < pi), static or with Kistler's
  // law on both ends. Throws std::invalid_argument outside that, or when the scene's closure
  // is not line_force.
  void setHysteresis(double thetaR, double thetaA, bool kistler);

  // The state after the last step, and its restoration into a solver built from the same
  // scene: the next step() then continues exactly as the original run's did. Throws
  // std::invalid_argument if the fluid particle count differs.
  SolverState state() const;
  void restore(const SolverState& s);

private:
  // -- set-up
  void fillLattice();
  // -- one step, in order
  struct Moved {
    size_t firstInvalid;       // nFluid: every drifted particle valid (always so without a drift)
    double vmax2;              // max |v|^2 after the kick
  };
  // A half step: v += kick a; if drift != 0, r += drift v (the transport velocity with
  // background_force: transport), periodic wrap, symmetry planes, check.
  Moved move(double kick, double drift);
  void advanceNumberDensity(double dt);  // gas: none - the continuity equation
  const char* invalidReason(const Vec2& r, const Vec2& v) const;  // non-finite or out: why; else nullptr
  [[noreturn]] void throwInvalid(size_t i) const;  // BlowUpError naming particle i and why
  void sortFluidByCell();      // periodic re-sort for memory locality
  double wallDepth(const Vec2& r) const;  // distance past the nearest wall surface (0: inside)
  bool movedPastSkin() const;  // some fluid particle moved half the skin since the last build
  void selectGhosts();         // which fluid particles have mirror / periodic images
  void updateGhosts();         // the images' positions, velocities, masses, phases
  void findNeighbours();       // cell grid + pair list (radius support + skin)
  // sigma_i = sum_j W_ij, rho = m sigma (discrete eq. 5); p by the Tait EOS (paper eq. 7, with
  // the "-1": method.md)
  void computeDensityPressure();
  void copyToGhosts();         // sigma, rho, p of each ghost from its source
  void computeSurfaceTension(); // stress tensor (eqs. 9-11), contact-line normals (eq. 12)
  void extrapolateWalls();     // Adami et al. 2012 wall pressure and velocity
  void computeAccelerations(); // momentum, paper eq. 6: pressure + viscous + body force
  double chooseTimeStep(double vmax2);  // fixed, capped by the adaptive limits (vmax2 = max |v|^2)
  double maxSpeed2() const;   // max |v|^2 over the fluid particles

  void evaluateForces();       // neighbours .. accelerations (used by step and set-up)

  Scene scene_;
  Kernel kernel_;
  ParticleSet ps_;
  CellGrid grid_;
  // The re-sort's cells: the kernel support (not the search grid's, which grows with the
  // skin), so that the order, and with it every sum, is the same for any skin.
  CellGrid sortCells_;
  PairListBuilder pairBuilder_;
  PairList pairs_;
  double skin_ = 0.0;                // absolute, scene.skin x the kernel support
  bool rebuildPairs_ = true;         // before the next force evaluation
  long pairListBuilds_ = 0;
  std::vector<Vec2> rAtBuild_;       // fluid positions at the last pair-list build
  std::vector<double> fill_;           // gas: none - per fluid particle sum_j W_ij / sigma0
  // gas: none - per fluid particle the CSF force, and per particle grad sigma and d sigma / dt
  // (advanceNumberDensity)
  std::vector<Vec2> surfaceForce_, gradSigma_;
  std::vector<double> sigmaRate_;
  // Force pass scratch, per particle: 1/sigma^2, p/sigma^2 and Monaghan's R (gas: none).
  std::vector<double> invS2_, pTerm_, tensile_;
  // Per wall particle (index - nFluid): the tangent of the wall side it lies deepest behind.
  std::vector<Vec2> wallTangent_;
  // Closure line_force, per fluid particle: the wall-parallel part of the surface-stress force
  // its wall neighbours exert (Wetting::applyLineForces takes its sum back at each line).
  std::vector<Vec2> wallTangentialStress_;
  // ... and of the viscous force they exert (the wall's shear; Wetting::lineWallShear).
  std::vector<Vec2> wallTangentialShear_;
  // resolution.background_force: transport - per fluid particle the background's
  // acceleration a_b (computeAccelerations), which the drift adds as dt/2 a_b (move).
  std::vector<Vec2> transportAcc_;
  double sigma0_ = 0.0;
  double freeSurfaceBand_ = 0.5;  // gas: none - freeSurfaceBand on this lattice
  double eta_[kNumPhases] = {0, 0, 0};
  double time_ = 0.0;
  long steps_ = 0;
  size_t wallReflections_ = 0;
  double dt_ = 0.0;
  double dtInitial_ = 0.0;  // the first step's (before any velocity field): step() stops below kDtCollapse of it
  DtLimit dtLimit_ = DtLimit::Fixed;
  int wallLayers_ = 0;
  Vec2 gridLo_, gridHi_;
  StepTimings timings_;
  Wetting wetting_;
  PairCoefficients alpha_{};
  size_t interfaceParticles_ = 0;
  bool velocityFieldApplied_ = false;
};

}  // namespace droplet_sph
