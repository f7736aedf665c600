#!/usr/bin/env python3
"""An independent solution of the mode-n normal-mode problem of a 2D drop in another viscous
fluid (the cross-check of DropModes.hpp dropModeExact and of the reference values in
test/core/test_drop_modes.cpp), with SciPy's complex Bessel functions and mpmath's root finder.

Unknowns (A, B, C, D, eta): phi = A r^n, psi = B I_n(q r) inside; phi = C r^-n, psi = D K_n(q r)
outside (q^2 = s rho / mu), u_r = phi' + (i n / r) psi, u_theta = (i n / r) phi - psi',
p = -rho s phi. At r = R: u_r and u_theta continuous, tau_r_theta continuous, the normal
stress -p + 2 mu du_r/dr jumps by -alpha (n^2 - 1) eta / R^2, and s eta = u_r.

    /usr/bin/python3 bench/rod_theory.py [R] [MU ...]     (default the rod: 0.1875, 0.05 0.02 0.01)
"""
import sys

import mpmath
import numpy as np
import scipy.special as sp


def system(s, n, R, alpha, rho1, mu1, rho2, mu2):
    m = np.zeros((5, 5), complex)
    for inner, rho, mu, sign in ((True, rho1, mu1, 1.0), (False, rho2, mu2, -1.0)):
        q = np.sqrt(s * rho / mu)
        if inner:
            phi = (R**n, n * R**(n - 1), n * (n - 1) * R**(n - 2))
            psi = (sp.iv(n, q * R), q * sp.ivp(n, q * R, 1), q * q * sp.ivp(n, q * R, 2))
        else:
            phi = (R**-n, -n * R**(-n - 1), n * (n + 1) * R**(-n - 2))
            psi = (sp.kv(n, q * R), q * sp.kvp(n, q * R, 1), q * q * sp.kvp(n, q * R, 2))
        cols = (0, 1) if inner else (2, 3)
        ur = (phi[1], 1j * n / R * psi[0])
        ut = (1j * n / R * phi[0], -psi[1])
        durdr = (phi[2], 1j * n * (psi[1] / R - psi[0] / R**2))
        tau = (mu * 2j * n * (phi[1] / R - phi[0] / R**2), mu * (-psi[2] + psi[1] / R - n * n / R**2 * psi[0]))
        srr = (rho * s * phi[0] + 2 * mu * durdr[0], 2 * mu * durdr[1])
        for k, c in enumerate(cols):
            m[0, c], m[1, c], m[2, c], m[3, c] = sign * ur[k], sign * ut[k], sign * tau[k], sign * srr[k]
            if inner:
                m[4, c] = ur[k]
    m[3, 4] = alpha * (n * n - 1) / R**2
    m[4, 4] = -s
    return m


def mode(n, R, alpha, rho1, mu1, rho2, mu2):
    w0 = np.sqrt(n * (n * n - 1) * alpha / ((rho1 + rho2) * R**3))
    g = 2 * n * ((n - 1) * mu1 + (n + 1) * mu2) / ((rho1 + rho2) * R * R)

    def det(s):
        m = system(complex(s), n, R, alpha, rho1, mu1, rho2, mu2)
        return complex(np.linalg.det(m / np.abs(m).max(axis=0)))  # column scaling keeps the zeros

    return complex(mpmath.findroot(det, mpmath.mpc(-g, w0))), w0, g


def main():
    R = float(sys.argv[1]) if len(sys.argv) > 1 else 0.1875
    mus = [float(m) for m in sys.argv[2:]] or [0.05, 0.02, 0.01]
    print("| mu | exact period | exact damping | irrotational period | irrotational damping |")
    print("|---|---|---|---|---|")
    for mu in mus:
        s, w0, g = mode(2, R, 1.0, 1.0, mu, 1.0, mu)
        print("| %g | %.4f | %.3f | %.4f | %.3f |" % (mu, 2 * np.pi / s.imag, -s.real, 2 * np.pi / np.sqrt(w0 * w0 - g * g), g))


if __name__ == "__main__":
    main()
