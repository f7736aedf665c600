// The theory of a 2D drop's mode-n oscillation the rod is compared with (DropModes.hpp):
// the inviscid frequency, the irrotational damping, and the exact linear theory of two
// viscous fluids (dropModeExact).
#include <gtest/gtest.h>

#include <cmath>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/DropModes.hpp"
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

TEST(DropModes, TheExactModesFieldMeetsTheInterfaceConditions) {
  // The rod at mu 0.01 (both fluids), its mode 2 started with eta(0) = 0, eta0 = i 0.03 R.
  const double R = 0.1875, A = 0.03;
  const DropModeField f = dropModeField(2, 1.0, 1.0, 0.01, 1.0, 0.01, R);
  ASSERT_TRUE(std::isfinite(f.s.real()));
  // The same root as dropModeExact's (to its secant iteration's stop, 1e-10 of omega).
  EXPECT_LT(std::abs(f.s - dropModeExact(2, 1.0, 1.0, 0.01, 1.0, 0.01, R)), 1e-9 * std::abs(f.s));
  const std::complex<double> eta0(0.0, A * R);
  // Kinematics: the interface moves with the fluid, u_r(R, 0) = Re(eta0 s) = -A R omega.
  const Vec2 at0 = f.velocity({R, 0.0}, true, eta0);
  EXPECT_NEAR(at0.x(), -A * R * f.s.imag(), 1e-9);
  EXPECT_NEAR(at0.y(), 0.0, 1e-12);
  // Both components continuous across r = R, at any angle (the no-slip condition between the
  // fluids); a wrong sign of the stream function's part or a wrong Bessel ratio breaks it by
  // the vortical part's size, a tenth of |u| and more here. 1e-9: the null vector's round-off.
  const double scale = A * R * std::abs(f.s);
  for (double theta : {0.1, 0.5, 0.9, 1.3}) {
    const Vec2 d(R * std::cos(theta), R * std::sin(theta));
    EXPECT_LT((f.velocity(d, true, eta0) - f.velocity(d, false, eta0)).norm(), 1e-9 * scale) << theta;
  }
  // Divergence-free on both sides (central differences, step 1e-5 R: their error ~1e-10 of
  // |u| / R, against 1 for a field that is not).
  const double e = 1e-5 * R;
  for (const Vec2& d : {Vec2(0.3 * R, 0.5 * R), Vec2(0.9 * R, 0.2 * R), Vec2(1.2 * R, 0.7 * R), Vec2(2.5 * R, 1.0 * R)}) {
    const bool inner = d.norm() < R;
    const double div = (f.velocity(d + Vec2(e, 0), inner, eta0).x() - f.velocity(d - Vec2(e, 0), inner, eta0).x() +
                        f.velocity(d + Vec2(0, e), inner, eta0).y() - f.velocity(d - Vec2(0, e), inner, eta0).y()) /
                       (2 * e);
    EXPECT_LT(std::abs(div), 1e-6 * scale / R) << d.transpose();
  }
  // Nearly inviscid (mu 1e-6), the field away from the interface's boundary layer (its
  // thickness sqrt(nu / omega) = 1e-4 R) is Lamb's potential flow: inside phi ~ r^2 cos 2 theta,
  // u = U (x, -y) / R, outside phi ~ r^-2 cos 2 theta, u falls as (R / r)^3. 1e-3: the layer's
  // O(sqrt(nu)) correction to the mode.
  const DropModeField g = dropModeField(2, 1.0, 1.0, 1e-6, 1.0, 1e-6, R);
  const double U = g.velocity({R, 0.0}, true, eta0).x();
  const Vec2 in = g.velocity({0.3 * R, 0.4 * R}, true, eta0);
  EXPECT_NEAR(in.x() / U, 0.3, 1e-3);
  EXPECT_NEAR(in.y() / U, -0.4, 1e-3);
  EXPECT_NEAR(g.velocity({2 * R, 0.0}, false, eta0).x() / U, 1.0 / 8, 1e-3);
  // Overdamped or inviscid: no mode, NaN.
  EXPECT_TRUE(std::isnan(dropModeField(2, 1.0, 1.0, 0.0, 1.0, 0.01, R).s.real()));
}

TEST(DropModes, TheDampedCosineFitRecoversPeriodAndDamping) {
  // A damped cosine with an offset, sampled as the recorder does (every 0.002), started from
  // guesses 5% off: the fit returns the exact period and rate (1e-8: the iteration's stop).
  std::vector<double> t, x;
  const double T = 0.3208, gamma = 2.028, w = 2 * kPi / T;
  for (double s = 0.0; s <= 1.5; s += 0.002) {
    t.push_back(s);
    x.push_back(0.01 + 0.05 * std::exp(-gamma * s) * std::cos(w * s + 0.7));
  }
  const DampedCosine exact = fitDampedCosine(t, x, 0.4, 1.4, 1.05 * w, 0.95 * gamma);
  EXPECT_NEAR(exact.period / T, 1.0, 1e-8);
  EXPECT_NEAR(exact.dampingRate / gamma, 1.0, 1e-8);
  // With a second, faster mode of a tenth of the amplitude (mode 6 of the kick, say) the fit
  // still reads mode 2 to within 1% in period and 10% in rate; a fit that does not iterate
  // (the starting guesses) would be 5% off in both.
  for (size_t k = 0; k < t.size(); ++k) x[k] += 0.005 * std::exp(-4 * gamma * t[k]) * std::cos(3.2 * w * t[k]);
  const DampedCosine two = fitDampedCosine(t, x, 0.4, 1.4, 1.05 * w, 0.95 * gamma);
  EXPECT_NEAR(two.period / T, 1.0, 0.01);
  EXPECT_NEAR(two.dampingRate / gamma, 1.0, 0.1);
  // Too few samples: NaN.
  EXPECT_TRUE(std::isnan(fitDampedCosine(t, x, 0.4, 0.41, w, gamma).period));
}
