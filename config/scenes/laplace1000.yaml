# Static drop with density ratio 1000 (liquid 1, gas 0.001) and viscosity ratio 100:
# p_in - p_out = alpha / R = 4.0. Both phases share P0 (so the gas is ~14x stiffer in
# sound speed); the capillary time step on the gas density sets dt.
name: laplace1000
domain: {xmin: 0, xmax: 1, ymin: 0, ymax: 1}
resolution: {dx: 1/40, kernel: quintic, h_over_dx: 1.3}
boundaries: {left: periodic, right: periodic, bottom: periodic, top: periodic}
phases:
  liquid: {rho0: 1, mu: 0.2, gamma: 7, P0: 57.14, background: 100}
  gas:    {rho0: 0.001, mu: 0.002, gamma: 1.4, P0: 57.14, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0.5, 0.5], radius: 0.25}
surface_tension: {alpha: 1}
time: {dt: adaptive, end: 1.0}
output: {interval: 0.02, frame_interval: 0.2}
