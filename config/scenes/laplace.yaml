# Static drop: a circular liquid drop at rest in gas, periodic box, no walls, no gravity.
# Laplace: p_in - p_out = alpha / R = 4.0. Density ratio 1 (see laplace1000.yaml for 1000).
name: laplace
domain: {xmin: 0, xmax: 1, ymin: 0, ymax: 1}
resolution: {dx: 1/40, kernel: quintic, h_over_dx: 1.3}
boundaries: {left: periodic, right: periodic, bottom: periodic, top: periodic}
phases:
  liquid: {rho0: 1, mu: 0.2, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.2, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0.5, 0.5], radius: 0.25}
surface_tension: {alpha: 1}
time: {dt: adaptive, end: 1.0}
output: {interval: 0.01, frame_interval: 0.1}
