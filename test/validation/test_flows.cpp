// Flows with exact solutions: hydrostatic pressure, Poiseuille flow, and layered
// two-fluid Poiseuille flow with a viscosity ratio (method.md 1).
#include <gtest/gtest.h>

#include <cmath>

#include "../core/TestUtil.hpp"
#include "droplet_sph/core/Diagnostics.hpp"

using namespace droplet_sph;

namespace {

// Starting from uniform density, a liquid-filled closed box settles under gravity;
// then p(y) - p(y_ref) must equal rho g (y_ref - y).
TEST(Flows, HydrostaticColumn) {
  const std::string yaml = R"(
name: hydrostatic
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 1}
resolution: {dx: 1/30}
boundaries: {left: no_slip, right: no_slip, bottom: no_slip, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 0.05, c0: 15, background: 1}
fill: liquid
gravity: [0, -1]
time: {dt: adaptive, end: 1}
)";
  Solver s(loadSceneText(yaml));
  test::runTo(s, 6.0);
  const ParticleSet& ps = s.particles();
  // Mean pressure and density in horizontal bands one dx high, away from the side walls.
  const double dx = s.scene().dx;
  const int bands = 30;
  std::vector<double> p(bands, 0.0), rho(bands, 0.0), n(bands, 0.0);
  for (size_t i = 0; i < ps.nFluid; ++i) {
    if (ps.r[i].x() < 0.1 || ps.r[i].x() > 0.4) continue;
    const int b = std::min(bands - 1, static_cast<int>(ps.r[i].y() / dx));
    p[b] += ps.p[i], rho[b] += ps.rho[i], n[b] += 1;
  }
  for (int b = 0; b < bands; ++b) p[b] /= n[b], rho[b] /= n[b];
  // Reference band 3 cells below the top wall; depths down to 3 cells above the bottom.
  const int ref = bands - 4;
  double maxRelErr = 0.0;
  for (int b = 3; b < ref - 5; ++b) {
    double column = 0.0;  // integral of rho g over the depth (rho varies ~0.5%)
    for (int c = b; c < ref; ++c) column += 0.5 * (rho[c] + rho[c + 1]) * 1.0 * dx;
    const double err = std::abs((p[b] - p[ref]) - column) / column;
    maxRelErr = std::max(maxRelErr, err);
  }
  std::cout << "hydrostatic: max relative error of p(depth) " << maxRelErr
            << ", KE " << measure(s).kineticEnergyLiquid << "\n";
  EXPECT_LT(maxRelErr, 0.02);  // goal: within 2% of rho g d
}

// Relative L2 error of the x velocity of every fluid particle against u_exact(y).
template <class Exact>
double velocityL2Error(const ParticleSet& ps, Exact uExact) {
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const double ue = uExact(ps.r[i].y());
    num += std::pow(ps.v[i].x() - ue, 2);
    den += ue * ue;
  }
  return std::sqrt(num / den);
}

// u(y,t) of plane Poiseuille flow started from rest (Morris et al. 1997, series form).
double poiseuille(double y, double t, double g, double nu, double L) {
  double u = g / (2 * nu) * y * (L - y);
  for (int n = 1; n < 200; n += 2)
    u -= 4 * g * L * L / (nu * std::pow(kPi * n, 3)) * std::sin(n * kPi * y / L) *
         std::exp(-n * n * kPi * kPi * nu * t / (L * L));
  return u;
}

TEST(Flows, PoiseuilleBetweenNoSlipPlates) {
  const std::string yaml = R"(
name: poiseuille
domain: {xmin: 0, xmax: 0.4, ymin: 0, ymax: 1}
resolution: {dx: 1/20}
boundaries: {left: periodic, right: periodic, bottom: no_slip, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 1, c0: 10}
fill: liquid
gravity: [8, 0]
time: {dt: adaptive, end: 1}
)";
  Solver s(loadSceneText(yaml));
  const ParticleSet& ps = s.particles();
  for (double tCheck : {0.1, 0.6}) {
    test::runTo(s, tCheck);
    double maxVy = 0.0;
    for (size_t i = 0; i < ps.nFluid; ++i) maxVy = std::max(maxVy, std::abs(ps.v[i].y()));
    const double l2 = velocityL2Error(ps, [&](double y) { return poiseuille(y, s.time(), 8.0, 1.0, 1.0); });
    std::cout << "poiseuille t = " << s.time() << ": L2 error " << l2 << ", max |v_y| " << maxVy << "\n";
    EXPECT_LT(l2, 0.03);     // goal: L2 error < 3% at a modest resolution (20 across)
    EXPECT_LT(maxVy, 0.01);  // the flow stays parallel: cross flow below 1% of u_max = 1
  }
}

// Two fluids of equal density, viscosities mu1 (liquid, 0 < y < a) and mu2 (gas, a < y < L),
// driven by g: parabolas in each layer matching u and mu du/dy at y = a, u = 0 at the walls.
struct Layered {
  double k1, k2, A, B, a, L;
  double u(double y) const {
    return y < a ? -0.5 * k1 * y * y + A * y : -0.5 * k2 * (y - L) * (y - L) + B * (y - L);
  }
};

Layered layered(double g, double rho, double mu1, double mu2, double a, double L) {
  Layered s{rho * g / mu1, rho * g / mu2, 0, 0, a, L};
  // continuity: -k1 a^2/2 + A a = -k2 (a-L)^2/2 + B (a-L)
  // stress:     mu1 (-k1 a + A) = mu2 (-k2 (a-L) + B)
  const double b = a - L;
  // From the stress equation: A = (mu2 (-k2 b + B))/mu1 + k1 a. Substitute.
  const double c1 = mu2 / mu1;  // A = c1 B + c0
  const double c0 = -c1 * s.k2 * b + s.k1 * a;
  // (c1 B + c0) a - k1 a^2/2 = -k2 b^2/2 + B b  ->  B (c1 a - b) = -k2 b^2/2 + k1 a^2/2 - c0 a
  s.B = (-0.5 * s.k2 * b * b + 0.5 * s.k1 * a * a - c0 * a) / (c1 * a - b);
  s.A = c1 * s.B + c0;
  return s;
}

TEST(Flows, LayeredPoiseuilleWithViscosityRatio) {
  const std::string yaml = R"(
name: layered_poiseuille
domain: {xmin: 0, xmax: 0.4, ymin: 0, ymax: 1}
resolution: {dx: 1/20}
boundaries: {left: periodic, right: periodic, bottom: no_slip, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 1, c0: 10}
  gas: {rho0: 1, mu: 0.1, gamma: 1.4, c0: 10}
fill: gas
bodies: [{shape: box, phase: liquid, min: [0, 0], max: [0.4, 0.5]}]
gravity: [2, 0]
time: {dt: adaptive, end: 1}
)";
  Solver s(loadSceneText(yaml));
  const Layered ex = layered(2.0, 1.0, 1.0, 0.1, 0.5, 1.0);
  test::runTo(s, 4.0);
  const ParticleSet& ps = s.particles();
  double umax = 0.0;
  for (size_t i = 0; i < ps.nFluid; ++i) umax = std::max(umax, ex.u(ps.r[i].y()));
  const double l2 = velocityL2Error(ps, [&](double y) { return ex.u(y); });
  std::cout << "layered poiseuille: u_max " << umax << ", L2 error " << l2 << "\n";
  EXPECT_LT(l2, 0.03);  // same bound as the one-fluid case
}

}  // namespace
