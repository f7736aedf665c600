# Hard case: the stationary 90-degree half drop (sessile90, corrected model) held
# for t = 50 (25 times sessile90's end, about 1000 viscous times mu R / alpha) at dx = 0.5/35
# with the adaptive step: the angle, the spread and the mass must not drift.
name: hard_sessile90_long
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/35, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 90}
time: {dt: adaptive, end: 50.0}
output: {interval: 0.1, frame_interval: 5.0}
