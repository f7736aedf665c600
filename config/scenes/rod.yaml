# Oscillating 2D drop (paper 4.1): R = 0.1875 in a 1 x 1 box, the quarter [0, 0.5]^2
# modelled with two symmetry planes (x = 0, y = 0) and no-slip outer walls; rho 1/1,
# mu 0.05/0.05, alpha 1, 30 x 30 particles in the quarter (dx = 1/60), dt = 1e-4.
# The drop relaxes at rest until t = 0.3, then the liquid takes the mode-2 field of
# eq. 14 (V0 = 10, r0 = 0.05) and the gas is set to rest.
# Inviscid mode-2 period 2 pi / sqrt(6 alpha / ((rho_in + rho_out) R^3)) = 0.2945.
name: rod
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: no_slip, bottom: symmetry, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 0.05, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.05, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.1875}
surface_tension: {alpha: 1}
velocity_field: {type: mode2_eq14, V0: 10, r0: 0.05, center: [0, 0], at_time: 0.3}
time: {dt: 1e-4, end: 1.5}
output: {interval: 0.002, frame_interval: 0.05}
