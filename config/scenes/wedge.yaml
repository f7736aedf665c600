# A drop in a 60-degree wedge: a solid polygon with a V notch (apex at (0.8, 0.25),
# its faces 30 degrees either side of the vertical), the relax60 drop's area (pi 0.25^2 / 2,
# D0 = 0.5) placed in the notch as the exact 90-degree drop there (Analysis exactWedgeCap,
# `at: 0` is the apex, the polygon's first vertex), relaxing to theta_D with the line-force
# closure, no gravity. The exact shape at theta_D is an arc across the wedge meeting both
# faces at theta_D with the drop's area: straight at 60 degrees (90 - 60 / 2), a concave
# meniscus below, a drop above; summary.json's spread_factor_exact (the wetted length of both
# faces / D0), fit_radius_exact and drop_height_exact (off the nearer face). bench/wedge.sh
# runs 30, 60, 90 and 120.
name: wedge
domain: {xmin: 0, xmax: 1.6, ymin: 0, ymax: 1.4}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: free_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - shape: polygon
    phase: solid
    vertices: [[0.8, 0.25], [0.30925227, 1.1], [0.15, 1.1], [0.15, 0.1], [1.45, 0.1], [1.45, 1.1], [1.29074773, 1.1]]
  - {shape: cap, phase: liquid, wall: bodies.0, at: 0, area: 0.09817477, theta_deg: 90}
surface_tension: {alpha: 1}
wetting: {model: corrected, closure: line_force, theta_deg: 90}
time: {dt: adaptive, end: 10}
output: {interval: 0.01, frame_interval: 0.5}
