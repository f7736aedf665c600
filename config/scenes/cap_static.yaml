# A static cap relaxing to theta_D from a start angle (the convergence study's caps,
# bench/cap_convergence.sh): the relax60 drop's area (pi 0.25^2 / 2, D0 = 0.5) as a cap on a
# no-slip floor at bodies.0.theta_deg, the wall at wetting.theta_deg. Approached from above and
# from below, a pinned line shows as two rests instead of one. Exact equilibrium: the cap of
# the drop's simulated area at theta_D (summary.json *_exact; method: A = R^2 (t - sin t cos t)).
# The domain must hold the base at the smaller of the two angles plus a kernel support
# (half-width 0.521 at 30, 0.747 at 15 degrees): widen domain.xmax below 45 degrees.
# h = 1.6 dx and the background 1.5 alpha / h (`auto`): at h = dx the line pins on the lattice
# and the two starts stop on either side of theta_D (docs/convergence.md).
name: cap_static
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.6}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: auto}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: auto}
fill: gas
bodies:
  - {shape: cap, phase: liquid, wall: bottom, at: 0, area: 0.09817477, theta_deg: 45}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 60}
time: {dt: adaptive, end: 16.0, rest: {kinetic_energy: 2.0e-8, hold: 1.0}}
output: {interval: 0.02, frame_interval: 4.0}
