# 2D glycerin drop impact with Kistler's dynamic contact angle (paper 4.5; method.md 5,
# case dynamic; the experiment is Sikalo et al. 2005): D0 = 2.45 mm, U = 1.41 m/s,
# We = rho U^2 D0 / alpha = 94, Re = rho U D0 / mu = 36.
# Not given in the paper, chosen here: ~85% glycerin in water, rho 1220, mu 0.116,
# alpha 0.063; air rho 1.2, mu 1.8e-5; theta_e = 95 degrees (a wax-like, slightly
# hydrophobic surface; --set wetting.theta_e_deg=... for another). At impact
# Ca = mu U / alpha ~ 2.6, so theta_D starts near 177 degrees.
# Half drop (symmetry at x = 0), R/dx = 20, its bottom 2 dx above the wall; a domain of
# 3 D0 x 2 D0 (120 x 80 particles). Sound speeds 20 m/s (water-like liquid, Mach 0.07)
# and 150 m/s (air, < 10% compression at rho U^2); background 5 kPa in both phases.
# The contact-line speed is the least-squares slope of the base half-width over 0.2 ms
# (about three particle spacings of travel at 1 m/s).
name: impact_glycerin
domain: {xmin: 0, xmax: 7.35e-3, ymin: 0, ymax: 4.9e-3}
# Gas trapped under the advancing line is pressed onto the floor; walls are impermeable (a
# particle that reaches the wall's first particle layer is mirrored back in front of it), so the
# run does not depend on the re-sort interval (until 2026-12-23 a gas particle went through the floor at 0.77 ms
# unless the cells were re-sorted every 25 steps).
resolution: {dx: 1.225e-3/20, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1220, mu: 0.116, gamma: 7, c0: 20, background: 5000}
  gas:    {rho0: 1.2, mu: 1.8e-5, gamma: 1.4, c0: 150, background: 5000}
fill: gas
gravity: [0, -9.8]
bodies:
  - {shape: circle, phase: liquid, center: [0, 1.3475e-3], radius: 1.225e-3, velocity: [0, -1.41]}
surface_tension: {alpha: 0.063}
wetting: {model: corrected, angle_law: kistler, theta_e_deg: 95, speed_window: 2e-4}
time: {dt: adaptive, end: 8e-3}
output: {interval: 2e-5, frame_interval: 2e-4}
