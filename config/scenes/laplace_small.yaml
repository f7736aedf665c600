# A small static drop: laplace.yaml scaled down five times (R = 0.05 in a 0.2 periodic box, the
# same particles per radius at dx = 1/200), so alpha / R = 20. The sound speed is raised with
# the jump, c0^2 ~ alpha / R, to keep the drop's compression at the large drop's ~1%
# (p / (rho c0^2)). The background follows alpha / h (`auto`): a fixed 100 is below alpha / h
# at every resolution here and opens the interface from 30 particles per radius. The end,
# 0.06, is 4.8 viscous times R^2 rho / mu (the large drop's 1.0: 3.2).
name: laplace_small
domain: {xmin: 0, xmax: 0.2, ymin: 0, ymax: 0.2}
resolution: {dx: 1/200, kernel: quintic, h_over_dx: 1.3}
boundaries: {left: periodic, right: periodic, bottom: periodic, top: periodic}
phases:
  liquid: {rho0: 1, mu: 0.2, gamma: 7, c0: 45, background: auto}
  gas:    {rho0: 1, mu: 0.2, gamma: 1.4, c0: 45, background: auto}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0.1, 0.1], radius: 0.05}
surface_tension: {alpha: 1}
time: {dt: adaptive, end: 0.06}
output: {interval: 0.0004, frame_interval: 0.004}
