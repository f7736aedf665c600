# A drop on a cylinder: a solid circle (radius 0.2, phase: solid) with the relax60
# drop's area (pi 0.25^2 / 2, D0 = 0.5) standing on its top (s = 0.2 pi / 2 from the circle's
# +x point, counter-clockwise) as the exact 90-degree drop there (Analysis exactCylinderCap),
# relaxing to theta_D with the line-force closure, no gravity. The exact shape at theta_D is
# a circular arc meeting the cylinder at theta_D with the drop's area: summary.json's
# drop_height_exact and spread_factor_exact (the wetted arc / D0). bench/cylinder.sh runs
# 60, 90 and 120.
name: cylinder
domain: {xmin: 0, xmax: 1.4, ymin: 0, ymax: 1.4}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: free_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: solid, center: [0.7, 0.55], radius: 0.2}
  - {shape: cap, phase: liquid, wall: bodies.0, at: 0.31415927, area: 0.09817477, theta_deg: 90}
surface_tension: {alpha: 1}
wetting: {model: corrected, closure: line_force, theta_deg: 60}
time: {dt: adaptive, end: 10}
output: {interval: 0.01, frame_interval: 0.5}
