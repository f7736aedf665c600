# A full 2D drop on an inclined wall (method.md 7): gravity tilted by beta from the wall
# normal, g = g0 (sin beta, -cos beta), closed box (free-slip sides, so that the gas carries
# its hydrostatic gradient along the wall and the drop feels rho_l - rho_g), hysteresis
# theta_r = 80, theta_a = 110 (line-force closure). In 2D the sliding onset is exact:
#   (rho_l - rho_g) g0 A sin(beta_c) = alpha (cos theta_r - cos theta_a)
# with A the drop's area: here 0.9 * 11.66 * 0.0982 sin(beta_c) = 0.5157, beta_c = 30.0
# degrees. Below it the drop stops, above it it slides. bench/incline.sh sweeps beta
# (--set gravity=[...]); this file is beta = 20 degrees.
name: incline
domain: {xmin: -0.8, xmax: 0.8, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 0.1, mu: 0.015, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: cap, phase: liquid, wall: bottom, at: 0, area: 0.09817477, theta_deg: 95}
gravity: [3.98795, -10.95680]
surface_tension: {alpha: 1}
wetting:
  model: corrected
  closure: line_force
  angle_law: hysteresis
  theta_a_deg: 110
  theta_r_deg: 80
time: {dt: adaptive, end: 3.0}
output: {interval: 0.02, frame_interval: 0.5}
