# Large contact angles from their own exact cap: the relax60 drop's area
# (pi 0.25^2 / 2, D0 = 0.5) as a half cap at x = 0 (symmetry) on a no-slip floor at theta_deg
# of the body, held at wetting.theta_deg. With both equal the case asks whether the closure
# keeps the exact equilibrium (bench/angle_range.sh START=exact); the 0.5 x 0.5 domain leaves
# 0.15 of gas above a 170-degree cap (height 0.351). The closure is the default (line_force).
name: cap_large_angle
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/45, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: cap, phase: liquid, wall: bottom, at: 0, area: 0.09817477, theta_deg: 160}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 160}
time: {dt: adaptive, end: 10.0}
output: {interval: 0.01, frame_interval: 0.5}
