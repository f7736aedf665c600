// The normal modes of a 2D (cylindrical) drop in another fluid: the theory the oscillating
// rod is compared with (Analysis) and the exact mode a scene can start from (VelocityField).
#pragma once
#include <complex>
#include <limits>

#include "droplet_sph/core/Types.hpp"

namespace droplet_sph {

// Mode-n oscillation of a 2D (cylindrical) drop of radius R, inner/outer densities and
// viscosities. Inviscid: omega0^2 = n (n^2 - 1) alpha / ((rho_in + rho_out) R^3).
double dropModeOmega0(int n, double alpha, double rhoIn, double rhoOut, double R);
// Amplitude damping rate of that mode from the viscous dissipation of the irrotational
// flow inside (phi ~ r^n) and outside (phi ~ r^-n), for weak damping:
//   gamma = 2 n ((n - 1) mu_in + (n + 1) mu_out) / ((rho_in + rho_out) R^2).
double dropModeDamping(int n, double muIn, double muOut, double rhoIn, double rhoOut, double R);
// Period of the damped oscillator, 2 pi / sqrt(omega0^2 - gamma^2) (infinite if overdamped).
double dampedPeriod(double omega0, double gamma);
// The exact linear theory of the same mode (normal modes of two viscous fluids, unbounded,
// Prosperetti's approach in 2D): the complex growth rate s = -gamma + i omega of a perturbation
// exp(s t + i n theta). Each fluid's velocity is a potential part (r^n inside, r^-n outside)
// plus a vortical one (stream function I_n(q r) inside, K_n(q r) outside, q^2 = s rho / mu);
// at r = R both velocity components and the tangential stress are continuous, the interface
// moves with the fluid, and the normal stress jumps by alpha (n^2 - 1) eta / R^2. With two
// fluids the vortical boundary layer at the interface changes the damping (as mu falls it
// dominates it, O(sqrt(mu)) against O(mu)) and lowers the frequency by O(sqrt(mu)), which the
// irrotational gamma above leaves out: for the rod (R = 0.1875, rho 1 / 1, alpha 1) at
// mu = 0.01 the period is 0.3208, not 0.2962. Needs n >= 2, alpha > 0 and mu > 0 in both
// fluids; starts from -gamma + i omega0 and returns NaN if no damped oscillation is found
// (overdamped, or no convergence). Small |q R| (very viscous fluids, |q R| < 1) loses
// digits: the Bessel integrals cancel there.
std::complex<double> dropModeExact(int n, double alpha, double rhoIn, double muIn, double rhoOut, double muOut,
                                   double R);

// The velocity field of that exact mode, from the null vector of the same system: with the
// interface r = R + eta(t) cos(n theta), eta(t) = Re(eta0 exp(s t)), the velocity is
//   u_r = Re(eta0 U_r(r) exp(s t)) cos(n theta),  u_theta = Re(i eta0 U_theta(r) exp(s t)) sin(n theta),
// with U_r = phi' + (i n / r) psi and U_theta = (i n / r) phi - psi' of the exp(i n theta) form
// above (phi, psi its potential and stream function; the cos / sin form takes psi as i psi).
// c holds phi and psi at R inside (0, 1) and outside (2, 3) for eta = 1 (U_r(R) = s).
struct DropModeField {
  int n = 2;
  double R = 0.0;
  std::complex<double> s{std::numeric_limits<double>::quiet_NaN(), 0.0}, q[2], c[4];
  // The velocity at t = 0 at d from the drop's centre, of the inner fluid's field or the outer's.
  Vec2 velocity(const Vec2& d, bool inner, std::complex<double> eta0) const;
};
// The mode of dropModeExact with its field; s is NaN where dropModeExact finds no mode.
DropModeField dropModeField(int n, double alpha, double rhoIn, double muIn, double rhoOut, double muOut, double R);

}  // namespace droplet_sph
