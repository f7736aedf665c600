# Contact-angle hysteresis (method.md 7) on the relax60 half drop's area, started as the exact
# cap of one angle: a line advances only at theta_a, recedes only at theta_r and stays pinned
# in between. Needs the line-force closure (Young's force, zero inside the window).
#   this file: a 90-degree cap with theta_a = 70, theta_r = 40 spreads and stops at 70;
#   --set bodies.0.theta_deg=30 --set wetting.theta_a_deg=80 --set wetting.theta_r_deg=50:
#     recedes to 50;
#   --set bodies.0.theta_deg=60 --set wetting.theta_a_deg=80 --set wetting.theta_r_deg=40:
#     stays (base drift < 0.5 dx).
# Exact caps of the area pi 0.25^2 / 2 (D0 = 0.5): D/D0 1.2412 at 70, 1.5569 at 50, 1.3850 at 60.
name: cap_hysteresis
domain: {xmin: 0, xmax: 0.8, ymin: 0, ymax: 0.4}
resolution: {dx: 0.5/45, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: cap, phase: liquid, wall: bottom, at: 0, area: 0.09817477, theta_deg: 90}
surface_tension: {alpha: 1}
wetting:
  model: corrected
  closure: line_force
  angle_law: hysteresis
  theta_a_deg: 70
  theta_r_deg: 40
time: {dt: adaptive, end: 4.0}
output: {interval: 0.02, frame_interval: 0.5}
