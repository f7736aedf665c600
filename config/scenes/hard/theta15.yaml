# Hard case: the half drop of relax60 (R = 0.25 at x = 0, symmetry) switched to a
# 15-degree wall. The exact cap spreads to a base half-width of 0.747 and a height of 0.098
# (D/D0 = 2.9863, method.md 5), so the domain is 1.0 wide (base + more than the kernel
# support) and 0.4 high. dx = 0.5/45: the film is 9 particles thick at equilibrium.
name: hard_theta15
domain: {xmin: 0, xmax: 1.0, ymin: 0, ymax: 0.4}
resolution: {dx: 0.5/45, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 15}
time: {dt: adaptive, end: 8.0}
output: {interval: 0.02, frame_interval: 1.0}
