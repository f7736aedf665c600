# Stationary half drop at 90 degrees (paper 4.2): R = 0.25 centred on the bottom wall at
# x = 0, domain 0.5 x 0.5, symmetry at x = 0, dx = 0.5/65, rho 1/1, mu 0.15/0.15, alpha 1.
# The paper's fixed dt 7e-5 breaks the viscous limit (4.9e-5 at h = dx), so the step is
# adaptive. Right and top walls free-slip (the paper is silent on them).
# Either model: --set wetting.model=three_phase (alpha_lg = alpha_sg = alpha_sl = 1) or
# corrected (theta_D = 90); --set boundaries.bottom=free_slip for a free-slip wall.
name: sessile90
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/65, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting:
  model: corrected
  theta_deg: 90
  alpha_sl: 1.0
  alpha_sg: 1.0
time: {dt: 7e-5, end: 2.0}
output: {interval: 0.01, frame_interval: 0.25}
