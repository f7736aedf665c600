# Hard case: relax60 (corrected, 60 degrees, no-slip, the paper's dt = 7e-5) at
# dx = 0.5/25: 12.5 particles per drop radius, 491 in the half drop. Exact cap as relax60.
name: hard_coarse25
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/25, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 60}
time: {dt: 7e-5, end: 4.4}
output: {interval: 0.01, frame_interval: 0.5}
