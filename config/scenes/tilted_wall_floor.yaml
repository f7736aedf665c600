# The reference of tilted_wall.yaml: the same drop, domain and closure, standing on
# the domain's floor (a no-slip side) instead of a solid slab.
name: tilted_wall_floor
domain: {xmin: 0, xmax: 1.4, ymin: 0, ymax: 1.4}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: cap, phase: liquid, wall: bottom, at: 0.7, area: 0.09817477, theta_deg: 90}
surface_tension: {alpha: 1}
wetting: {model: corrected, closure: line_force, theta_deg: 60}
time: {dt: adaptive, end: 4.4}
output: {interval: 0.01, frame_interval: 0.4}
