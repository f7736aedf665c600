# Hard case: two drops merging on a 60-degree wall. A half drop R = 0.15 at x = 0
# (symmetry plane) and a drop R = 0.15 at x = 0.32, 0.02 apart: alone each would spread to a
# base half-width of 0.208, so they touch while spreading and coalesce. The merged drop holds
# the (mirrored) area 3 pi 0.15^2 / 2 = 0.106: exact cap radius 0.4155, base half-width
# 0.3598, height 0.2078, D/D0 = 2.399 against the first drop's D0 = 0.3.
name: hard_merge60
domain: {xmin: 0, xmax: 0.6, ymin: 0, ymax: 0.4}
resolution: {dx: 0.5/45, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.15}
  - {shape: circle, phase: liquid, center: [0.32, 0], radius: 0.15}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 60}
time: {dt: adaptive, end: 6.0}
output: {interval: 0.01, frame_interval: 0.5}
