# Hard case: a drop in the corner of two no-slip walls (bottom and right), 60
# degrees on both, no symmetry plane: the quarter disc R0 = 0.25 centred on the corner
# (0.5, 0). Its exact equilibrium is the arc meeting both walls at 60 degrees: a circle of
# radius 0.7893 centred on the corner's diagonal 0.3947 outside each wall, wetting
# L = R (sin 60 - cos 60) = 0.2889 of each wall (D/D0 = L / 2 R0 = 0.5778).
name: hard_corner60
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/45, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: no_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0.5, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 60}
time: {dt: adaptive, end: 4.4}
output: {interval: 0.01, frame_interval: 0.5}
