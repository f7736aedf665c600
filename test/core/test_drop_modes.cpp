// The theory of a 2D drop's mode-n oscillation the rod is compared with (Analysis.hpp):
// the inviscid frequency, the irrotational damping, and the exact linear theory of two
// viscous fluids (dropModeExact).
#include <gtest/gtest.h>

#include <cmath>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/Types.hpp"

using namespace droplet_sph;

TEST(DropModes, ExactTheoryHasTheInviscidAndFreeDropLimits) {
  // Nearly inviscid, both fluids: the frequency tends to omega0 (the boundary-layer shift is
  // O(sqrt(nu / (omega0 R^2))) = 1e-3 here, so 1% is a loose bound that a wrong sign or a wrong
  // coefficient of the normal-stress row would break).
  const double w0 = dropModeOmega0(2, 1.0, 1.0, 1.0, 0.1875);
  const std::complex<double> s = dropModeExact(2, 1.0, 1.0, 1e-6, 1.0, 1e-6, 0.1875);
  EXPECT_NEAR(s.imag() / w0, 1.0, 0.01);
  EXPECT_LT(s.real(), 0.0);  // damped
  // The interface's boundary layer is a Stokes layer: its correction to s is proportional to
  // (1 - i) sqrt(nu), so the frequency falls by as much as the damping grows (the irrotational
  // part, 2.3e-4, is 1.3% of the damping 0.0175 here): 5% allowed.
  EXPECT_NEAR((w0 - s.imag()) / -s.real(), 1.0, 0.05);
  // No oscillating mode: NaN, not a hang.
  EXPECT_TRUE(std::isnan(dropModeExact(1, 1.0, 1.0, 0.01, 1.0, 0.01, 0.1875).real()));
  EXPECT_TRUE(std::isnan(dropModeExact(2, 1.0, 1.0, 0.0, 1.0, 0.01, 0.1875).real()));
  // A free drop (outer fluid 1e6 times lighter, 1e6 times less viscous) with weak viscosity:
  // no interfacial boundary layer, so the damping is Lamb's irrotational 2 n (n - 1) nu / R^2
  // (= 0.004 here) to O(sqrt(nu / (omega R^2))) = 2% (n = 2; measured 1.4% below): 3% allowed.
  for (int n : {2, 3}) {
    const std::complex<double> f = dropModeExact(n, 1.0, 1.0, 1e-3, 1e-6, 1e-9, 1.0);
    EXPECT_NEAR(-f.real() / dropModeDamping(n, 1e-3, 1e-9, 1.0, 1e-6, 1.0), 1.0, 0.03) << n;
    EXPECT_NEAR(f.imag() / dropModeOmega0(n, 1.0, 1.0, 1e-6, 1.0), 1.0, 0.01) << n;
  }
}

TEST(DropModes, ExactTheoryOfTheRodMatchesASecondImplementation) {
  // The rod (R = 0.1875, rho 1 / 1, alpha 1, equal viscosities): reference values from a
  // second implementation of the same normal-mode equations (bench/rod_theory.py, SciPy's
  // complex Bessel functions scipy.special.iv, kv, ivp, kvp and mpmath.findroot, 2026-12-16):
  // it checks the Bessel functions and the root finding; the physics is checked by the limits
  // above. Tolerance 5e-4 relative: the references are given to 4 digits.
  struct Ref {
    double mu, period, damping;
  };
  for (const Ref& r : {Ref{0.05, 0.3680, 5.518}, Ref{0.02, 0.3334, 3.047}, Ref{0.01, 0.3208, 2.028}}) {
    const std::complex<double> s = dropModeExact(2, 1.0, 1.0, r.mu, 1.0, r.mu, 0.1875);
    EXPECT_NEAR(2 * kPi / s.imag() / r.period, 1.0, 5e-4) << r.mu;
    EXPECT_NEAR(-s.real() / r.damping, 1.0, 5e-4) << r.mu;
  }
  // The irrotational weak-damping estimate misses the interface's boundary layer: at mu 0.01
  // it gives a period 7.7% short (0.2962) and a damping 12% high (2.276).
  const double w0 = dropModeOmega0(2, 1.0, 1.0, 1.0, 0.1875), g = dropModeDamping(2, 0.01, 0.01, 1.0, 1.0, 0.1875);
  EXPECT_NEAR(dampedPeriod(w0, g), 0.2962, 5e-5);
}
