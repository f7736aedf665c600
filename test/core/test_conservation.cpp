// Conservation: total momentum to round-off in a periodic box (all pair terms are
// antisymmetric), and each phase's particles and mass unchanged by a run with re-sorting.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "TestUtil.hpp"
#include "droplet_sph/core/Diagnostics.hpp"

using namespace droplet_sph;

namespace {

const char* kPeriodicBox = R"(
name: periodic_box
domain: {xmin: 0, xmax: 0.4, ymin: 0, ymax: 0.4}
resolution: {dx: 0.4/24, kernel: quintic, h_over_dx: 1.0, sort_interval: 10}
boundaries: {left: periodic, right: periodic, bottom: periodic, top: periodic}
phases:
  liquid: {rho0: 1.0, mu: 0.02, c0: 10, background: 1}
  gas: {rho0: 0.2, mu: 0.004, gamma: 1.4, c0: 10, background: 1}
fill: gas
bodies: [{shape: circle, phase: liquid, center: [0.2, 0.2], radius: 0.1}]
time: {dt: adaptive, end: 1}
)";

TEST(Conservation, MomentumToRoundOffInPeriodicBox) {
  Solver s(loadSceneText(kPeriodicBox));
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.5);
  s.setVelocity([&](const Vec2&, int) { return Vec2(n(rng), n(rng)); });
  const ParticleSet& ps = s.particles();
  auto scale = [&] {
    double sum = 0.0;
    for (size_t i = 0; i < ps.nFluid; ++i) sum += ps.m[i] * ps.v[i].norm();
    return sum;
  };
  const Vec2 p0 = measure(s).momentum;
  const double scale0 = scale();
  for (int k = 0; k < 300; ++k) s.step();
  const Vec2 p1 = measure(s).momentum;
  // Round-off only: each step adds O(1e-16) relative errors over ~30 pairs per particle.
  EXPECT_LT((p1 - p0).norm(), 1e-12 * scale0) << "p0 " << p0.transpose() << " p1 " << p1.transpose();
  EXPECT_GT(measure(s).kineticEnergyLiquid, 0.0);  // the flow did not simply stop
}

TEST(Conservation, PhaseMassAndIdentityKeptThroughSorting) {
  Solver s(loadSceneText(kPeriodicBox));
  s.setVelocity([](const Vec2& r, int) { return Vec2(std::sin(15 * r.y()), std::cos(15 * r.x())); });
  const ParticleSet& ps = s.particles();
  std::map<int32_t, std::pair<int32_t, double>> before;  // id -> (phase, mass)
  for (size_t i = 0; i < ps.nFluid; ++i) before[ps.id[i]] = {ps.phase[i], ps.m[i]};
  const Diagnostics d0 = measure(s);
  for (int k = 0; k < 200; ++k) s.step();  // 20 re-sorts
  const Diagnostics d1 = measure(s);
  ASSERT_EQ(before.size(), ps.nFluid);
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const auto it = before.find(ps.id[i]);
    ASSERT_NE(it, before.end());
    EXPECT_EQ(it->second.first, ps.phase[i]);
    EXPECT_EQ(it->second.second, ps.m[i]);
  }
  // Sums of the same masses in another order: equal to round-off.
  EXPECT_NEAR(d1.massLiquid, d0.massLiquid, 1e-13 * d0.massLiquid);
  EXPECT_NEAR(d1.massGas, d0.massGas, 1e-13 * d0.massGas);
  EXPECT_GT(d0.massLiquid, 0.0);
  EXPECT_GT(d0.massGas, 0.0);
}

}  // namespace
