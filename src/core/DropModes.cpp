// The normal modes of a 2D drop in another fluid: inviscid frequency, irrotational damping,
// and the exact linear theory of two viscous fluids (its growth rate and its velocity field).
#include "droplet_sph/core/DropModes.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace droplet_sph {

double dropModeOmega0(int n, double alpha, double rhoIn, double rhoOut, double R) {
  return std::sqrt(n * (n * n - 1.0) * alpha / ((rhoIn + rhoOut) * R * R * R));
}

double dropModeDamping(int n, double muIn, double muOut, double rhoIn, double rhoOut, double R) {
  return 2.0 * n * ((n - 1) * muIn + (n + 1) * muOut) / ((rhoIn + rhoOut) * R * R);
}

double dampedPeriod(double omega0, double gamma) {
  if (gamma >= omega0) return std::numeric_limits<double>::infinity();
  return 2 * kPi / std::sqrt(omega0 * omega0 - gamma * gamma);
}

namespace {

using Complex = std::complex<double>;

// Modified Bessel functions of integer order n and complex z (Re z > 0), scaled by exp(-z)
// (I) and exp(z) (K) so that a large |z| cannot overflow (only ratios of them are used), by the
// trapezoidal rule on their integral forms, which converges geometrically for these periodic
// or rapidly decaying analytic integrands:
//   I_n(z) exp(-z) = (1/pi) int_0^pi exp(z (cos t - 1)) cos(n t) dt,
//   K_n(z) exp(z) = int_0^inf exp(-z (cosh t - 1)) cosh(n t) dt.
Complex scaledBesselI(int n, Complex z) {
  const int m = 64 + 2 * static_cast<int>(std::abs(z));
  Complex sum = 0.5 * (1.0 + std::exp(-2.0 * z) * std::cos(n * kPi));
  for (int k = 1; k < m; ++k) {
    const double t = kPi * k / m;
    sum += std::exp(z * (std::cos(t) - 1.0)) * std::cos(n * t);
  }
  return sum / static_cast<double>(m);
}

Complex scaledBesselK(int n, Complex z) {
  // Needs Re z > 0 (q off the cut: s not on the negative real axis).
  if (!(z.real() > 1e-8 * std::abs(z))) return {std::nan(""), std::nan("")};
  // Up to where the integrand is below about exp(-50) of its start; the step shrinks with
  // |z|, for which the integrand is a Gaussian of width 1 / sqrt(|z|) near t = 0.
  const double step = std::min(0.02, 0.5 / std::sqrt(std::abs(z)));
  const double end = std::acosh(1.0 + (50.0 + n * 10.0) / z.real());
  Complex sum = 0.5;
  for (double t = step; t < end + step; t += step) sum += std::exp(-z * (std::cosh(t) - 1.0)) * std::cosh(n * t);
  return sum * step;
}

// A function and its first two derivatives at z, all with the same scale (the second from
// Bessel's modified equation z^2 w'' + z w' - (z^2 + n^2) w = 0).
struct Bessel3 {
  Complex w, d1, d2;
};
Bessel3 withDerivatives(int n, Complex z, bool inner) {
  Bessel3 b;
  if (inner) {
    b.w = scaledBesselI(n, z);
    b.d1 = 0.5 * (scaledBesselI(n - 1, z) + scaledBesselI(n + 1, z));
  } else {
    b.w = scaledBesselK(n, z);
    b.d1 = -0.5 * (scaledBesselK(n - 1, z) + scaledBesselK(n + 1, z));
  }
  b.d2 = ((z * z + double(n * n)) * b.w - z * b.d1) / (z * z);
  return b;
}

// The 5 x 5 system of dropModeExact (its determinant) and dropModeField (its null vector) for (A, B, C, D, eta): phi = A r^n, psi = B I_n(q_in r)
// inside, phi = C r^-n, psi = D K_n(q_out r) outside, each column scaled by its function's
// value at R so that the entries stay of order one (the scale is analytic in s: the
// determinant keeps its zeros and stays smooth for the secant iteration).
using ModeMatrix = Eigen::Matrix<Complex, 5, 5>;
ModeMatrix modeMatrix(Complex s, int n, double alpha, double rhoIn, double muIn, double rhoOut, double muOut,
                      double R) {
  ModeMatrix M = ModeMatrix::Zero();
  const Complex I(0.0, 1.0);
  const double nn = n;
  for (int side = 0; side < 2; ++side) {
    const bool inner = side == 0;
    const double rho = inner ? rhoIn : rhoOut, mu = inner ? muIn : muOut, sign = inner ? 1.0 : -1.0;
    // phi and its r-derivatives at R over phi(R); psi likewise.
    const double p1 = inner ? nn / R : -nn / R, p2 = inner ? nn * (nn - 1) / (R * R) : nn * (nn + 1) / (R * R);
    const Complex q = std::sqrt(s * rho / mu);
    const Bessel3 b = withDerivatives(n, q * R, inner);
    const Complex f1 = q * b.d1 / b.w, f2 = q * q * b.d2 / b.w;
    // Rows: u_r, u_theta, tau_r_theta, sigma_rr (each inner minus outer), then kinematics.
    const Complex ur[2] = {p1, I * nn / R}, ut[2] = {I * nn / R, -f1};
    const Complex durdr[2] = {p2, I * nn * (f1 / R - 1.0 / (R * R))};
    const Complex tau[2] = {mu * 2.0 * I * nn * (p1 / R - 1.0 / (R * R)), mu * (-f2 + f1 / R - nn * nn / (R * R))};
    const Complex srr[2] = {rho * s + 2.0 * mu * durdr[0], 2.0 * mu * durdr[1]};  // -p = rho s phi
    for (int k = 0; k < 2; ++k) {
      const int c = 2 * side + k;
      M(0, c) = sign * ur[k];
      M(1, c) = sign * ut[k];
      M(2, c) = sign * tau[k];
      M(3, c) = sign * srr[k];
      if (inner) M(4, c) = ur[k];  // the interface moves with the inner fluid: s eta = u_r
    }
  }
  M(3, 4) = alpha * (nn * nn - 1) / (R * R);
  M(4, 4) = -s;
  return M;
}

}  // namespace

std::complex<double> dropModeExact(int n, double alpha, double rhoIn, double muIn, double rhoOut, double muOut,
                                   double R) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (n < 2 || !(alpha > 0.0) || !(muIn > 0.0) || !(muOut > 0.0)) return {nan, nan};  // no oscillating mode
  const double w0 = dropModeOmega0(n, alpha, rhoIn, rhoOut, R);
  auto f = [&](Complex s) { return modeMatrix(s, n, alpha, rhoIn, muIn, rhoOut, muOut, R).determinant(); };
  Complex s0(-dropModeDamping(n, muIn, muOut, rhoIn, rhoOut, R), w0), s1 = s0 * 0.98;
  Complex f0 = f(s0), f1 = f(s1);
  for (int it = 0; it < 60; ++it) {  // secant iteration
    if (f1 == f0 || !std::isfinite(std::abs(f1))) break;
    const Complex s2 = s1 - f1 * (s1 - s0) / (f1 - f0);
    s0 = s1, f0 = f1, s1 = s2, f1 = f(s1);
    // Converged to a damped oscillation (an overdamped root on the real axis is not one).
    if (std::abs(s1 - s0) < 1e-10 * w0) return s1.imag() > 1e-6 * w0 ? s1 : Complex(nan, nan);
  }
  return {nan, nan};
}

DropModeField dropModeField(int n, double alpha, double rhoIn, double muIn, double rhoOut, double muOut, double R) {
  DropModeField f;
  f.n = n;
  f.R = R;
  f.s = dropModeExact(n, alpha, rhoIn, muIn, rhoOut, muOut, R);
  if (!std::isfinite(f.s.real())) return f;
  f.q[0] = std::sqrt(f.s * rhoIn / muIn);
  f.q[1] = std::sqrt(f.s * rhoOut / muOut);
  // The null vector with eta = 1: the four interface conditions solved for the four scaled
  // coefficients (the kinematic row then holds, as the determinant vanishes at s).
  const ModeMatrix M = modeMatrix(f.s, n, alpha, rhoIn, muIn, rhoOut, muOut, R);
  const Eigen::Matrix<Complex, 4, 1> x = M.topLeftCorner<4, 4>().fullPivLu().solve(Eigen::Matrix<Complex, 4, 1>(-M.topRightCorner<4, 1>()));
  for (int k = 0; k < 4; ++k) f.c[k] = x(k);
  return f;
}

Vec2 DropModeField::velocity(const Vec2& d, bool inner, Complex eta0) const {
  const Complex I(0.0, 1.0);
  const double r = std::max(d.norm(), 1e-12 * R), theta = std::atan2(d.y(), d.x()), nn = n;
  const int side = inner ? 0 : 1;
  // phi = c0 (r / R)^(+-n), psi = c1 I_n(q r) / I_n(q R) or K_n(q r) / K_n(q R): the scaled
  // Bessel functions' ratio times exp(+-q (r - R)).
  const double ratio = inner ? std::pow(r / R, nn) : std::pow(R / r, nn);
  const Complex phi = c[2 * side] * ratio, dphi = phi * (inner ? nn : -nn) / r;
  const Bessel3 at = withDerivatives(n, q[side] * r, inner), atR = withDerivatives(n, q[side] * R, inner);
  const Complex scale = c[2 * side + 1] * std::exp((inner ? 1.0 : -1.0) * q[side] * (r - R)) / atR.w;
  const Complex psi = scale * at.w, dpsi = scale * q[side] * at.d1;
  // The e^(i n theta) amplitudes, then the real cos / sin form (see the header).
  const Complex ur = dphi + I * nn / r * psi, ut = I * nn / r * phi - dpsi;
  const double vr = (eta0 * ur).real() * std::cos(nn * theta), vt = (I * eta0 * ut).real() * std::sin(nn * theta);
  return {vr * std::cos(theta) - vt * std::sin(theta), vr * std::sin(theta) + vt * std::cos(theta)};
}

}  // namespace droplet_sph
