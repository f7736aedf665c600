# Drop relaxing from 90 to 60 degrees (paper 4.3): the sessile90 set-up (mu 0.15, our
# reading of the paper) with the wetting switched to 60 degrees at t = 0: three_phase
# alpha_lg = alpha_sg = 1, alpha_sl = 0.5, or corrected theta_D = 60. Run to t = 4.4.
# Exact equilibrium cap: D/D0 = 1.3850, height 0.1999, radius 0.3998, jump 2.501.
# Either model / wall: --set wetting.model=three_phase, --set boundaries.bottom=free_slip.
name: relax60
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
  theta_deg: 60
  alpha_sl: 0.5
  alpha_sg: 1.0
time: {dt: 7e-5, end: 4.4}
output: {interval: 0.01, frame_interval: 0.25}
