// resolution.background_force: transport (Adami, Hu & Adams 2013): the background pressure b
// leaves the momentum equation and moves the particles instead, by dt/2 a_b in the drift,
//   a_b,i = -(b / m_i) sum_j (1/sigma_i^2 + 1/sigma_j^2) F_ij e_ij,
// which is exactly the part of the momentum-form acceleration that b contributes.
#include <gtest/gtest.h>

#include <random>

#include "TestUtil.hpp"

using namespace droplet_sph;

namespace {

const char* kBox = R"(
name: disordered_box
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/20, kernel: quintic, h_over_dx: 1.3}
boundaries: {left: periodic, right: periodic, bottom: no_slip, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 0.1, c0: 20, background: 100}
  gas: {rho0: 1, mu: 0.1, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies: [{shape: circle, phase: liquid, center: [0.25, 0.25], radius: 0.12}]
time: {dt: 1e-4, end: 1}
)";

// The lattice jittered by up to 0.1 dx (the same jitter each time), at rest, with no
// starting acceleration.
SolverState jittered(const Solver& s) {
  SolverState st = s.state();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1 * s.scene().dx, 0.1 * s.scene().dx);
  for (size_t i = 0; i < s.particles().nFluid; ++i) st.r[i] += Vec2(jitter(rng), jitter(rng));
  for (auto& v : st.v) v.setZero();
  for (auto& a : st.a) a.setZero();
  return st;
}

// One step from the jittered start: the drift moves only the transport part, and the closing
// half kick gives v = dt/2 a at the step's end positions.
SolverState oneStep(const Overrides& o) {
  Solver s(loadSceneText(kBox, o));
  s.restore(jittered(s));
  s.step();
  return s.state();
}

TEST(TransportVelocity, TheBackgroundMovesTheParticlesAndLeavesTheMomentum) {
  const SolverState start = jittered(Solver(loadSceneText(kBox)));
  const double dt = 1e-4;
  const SolverState withB = oneStep({});                                    // b in the momentum
  const SolverState noB = oneStep({{"phases.liquid.background", "0"}, {"phases.gas.background", "0"}});
  const SolverState transport = oneStep({{"resolution.background_force", "transport"}});
  const size_t n = start.r.size();
  ASSERT_EQ(withB.r.size(), n);
  double maxAb = 0.0, maxDriftErr = 0.0, maxMomentumErr = 0.0, maxBInMomentum = 0.0, maxV = 0.0;
  for (size_t i = 0; i < n; ++i) {
    // The momentum form does not move a particle from rest in the drift; b's acceleration is
    // the difference of the two momentum runs' closing kicks, 2 (v_b - v_0) / dt.
    ASSERT_EQ(withB.r[i], start.r[i]);
    const Vec2 ab = 2.0 * (withB.v[i] - noB.v[i]) / dt;
    maxAb = std::max(maxAb, ab.norm());
    // The transport run drifts by dt * (dt/2) a_b.
    maxDriftErr = std::max(maxDriftErr, (transport.r[i] - start.r[i] - 0.5 * dt * dt * ab).norm());
    // ... and its momentum has no b: its kick is the b = 0 run's (at positions moved by that drift).
    maxMomentumErr = std::max(maxMomentumErr, (transport.v[i] - noB.v[i]).norm());
    maxBInMomentum = std::max(maxBInMomentum, (withB.v[i] - noB.v[i]).norm());
    maxV = std::max(maxV, noB.v[i].norm());
  }
  std::cout << "max |a_b| " << maxAb << ", drift error " << maxDriftErr << " (drift scale " << 0.5 * dt * dt * maxAb
            << "); |v_transport - v_(b=0)| " << maxMomentumErr << " against b's own kick " << maxBInMomentum
            << " (|v_(b=0)| up to " << maxV << ")\n";
  ASSERT_GT(maxAb, 1.0);  // the jitter gives b a force: not vacuous
  // The drift is the same sum as b's part of the momentum form, summed apart: round-off of the
  // difference of two accelerations of order b / (rho dx) = 4e3, times dt^2 / 2.
  EXPECT_LT(maxDriftErr, 1e-9 * 0.5 * dt * dt * maxAb + 1e-15);
  // The kick differs from the b = 0 run's only through the drift of 1e-4 dx or less: within 1%
  // of b's own kick, which a momentum-form b would add in full.
  EXPECT_LT(maxMomentumErr, 0.01 * maxBInMomentum);
}

}  // namespace
