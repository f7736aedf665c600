# A static cap relaxing to theta_D from a start angle (the convergence study's caps,
# bench/cap_convergence.sh): the relax60 drop's area (pi 0.25^2 / 2, D0 = 0.5) as a cap on a
# no-slip floor at bodies.0.theta_deg, the wall at wetting.theta_deg. Approached from above and
# from below, a pinned line shows as two rests instead of one. Exact equilibrium: the cap of
# the drop's simulated area at theta_D (summary.json *_exact; method: A = R^2 (t - sin t cos t)).
# The domain must hold the base at the smaller of the two angles plus a kernel support
# (half-width 0.521 at 30, 0.747 at 15 degrees): widen domain.xmax below 45 degrees.
# Wendland C4 at h = 2.4 dx and the background 1.5 alpha / h (`auto`): at the quintic's h = dx
# the line pins on the lattice and the two starts stop on either side of theta_D, and the
# quintic wider than 1.32 dx pairs its particles (docs/convergence.md). Rest: over the last 4
# units of time the kinetic energy averages below 5e-9 and D/D0 drifts by less than 0.1%.
name: cap_static
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/30, kernel: wendland_c4, h_over_dx: 2.4}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: auto}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: auto}
fill: gas
bodies:
  - {shape: cap, phase: liquid, wall: bottom, at: 0, area: 0.09817477, theta_deg: 45}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 60}
time: {dt: adaptive, end: 40.0, rest: {kinetic_energy: 5.0e-9, spread_drift: 1.0e-3, hold: 4.0}}
output: {interval: 0.02, frame_interval: 4.0}
