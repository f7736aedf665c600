# A drop on a hydrophilic stripe: the slab of tilted_wall.yaml, flat, its material
# at 110 degrees (theta_deg of the body) with a stripe at 30 degrees on its top face
# (segments: s = 1.32 to 1.92 of the box's surface coordinate, x = 0.4 to 1.0, width w = 0.6).
# The relax60 drop (area pi 0.25^2 / 2) starts as a 90-degree cap (base 0.5) inside it,
# spreads at 30 degrees to the stripe's edges and pins there (Gibbs: a line on an edge holds
# any angle between 30 and 110): the cap on base w of that area, 73.1 degrees.
name: stripe
domain: {xmin: 0, xmax: 1.4, ymin: 0, ymax: 1.4}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: free_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: box, phase: solid, min: [0.2, 0.5], max: [1.2, 0.62], theta_deg: 110,
     segments: [{from: 1.32, to: 1.92, theta_deg: 30}]}
  - {shape: cap, phase: liquid, wall: bodies.0, at: 1.62, area: 0.09817477, theta_deg: 90}
surface_tension: {alpha: 1}
wetting: {model: corrected, closure: line_force, theta_deg: 110}
time: {dt: adaptive, end: 10}
output: {interval: 0.01, frame_interval: 0.5}
