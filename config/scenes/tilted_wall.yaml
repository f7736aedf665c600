# A drop on a tilted plate: a solid slab (a 1.0 x 0.12 box, phase: solid) turned
# by rotate_deg about the middle of its top face, (0.7, 0.62), with the relax60 drop (area
# pi 0.25^2 / 2, D0 = 0.5) as a 90-degree cap on that face (s = 1.0 + 0.12 + 0.5 = 1.62 from
# the box's min corner, counter-clockwise), relaxing to theta_D = 60 with the line-force
# closure; no gravity, so every tilt has the same exact cap (D/D0 1.3786 at 0.5/45 to
# 1.3939 at 0.5/30 for the simulated area). bench/tilted_wall.sh compares 0, 30 and 45
# degrees with the same drop on the domain floor.
name: tilted_wall
domain: {xmin: 0, xmax: 1.4, ymin: 0, ymax: 1.4}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: free_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: box, phase: solid, min: [0.2, 0.5], max: [1.2, 0.62], rotate_deg: 30, about: [0.7, 0.62]}
  - {shape: cap, phase: liquid, wall: bodies.0, at: 1.62, area: 0.09817477, theta_deg: 90}
surface_tension: {alpha: 1}
wetting: {model: corrected, closure: line_force, theta_deg: 60}
time: {dt: adaptive, end: 4.4}
output: {interval: 0.01, frame_interval: 0.4}
