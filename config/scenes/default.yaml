# The default scene: relax60 (paper 4.3) with the corrected contact-angle model (Young's
# force at the lines, the default closure) at the test resolution dx = 0.5/45 (about 2,000
# fluid particles). A half drop R = 0.25 starts at 90 degrees on a no-slip wall and relaxes to
# theta_D = 60, run to rest (over the last 2 units of time the liquid's kinetic energy
# averages below 5e-9 and D/D0 drifts by less than 0.1%; at most t = 20); the exact
# equilibrium cap has D/D0 = 1.3850 (height 0.1999, radius 0.3998; 1.3786 for the lattice's
# area). The kernel is Wendland C4 at h = 2.4 dx (the quintic's support, 4.8 dx, without its
# pairing) and the background pressure 1.5 alpha / h (`auto`): refine dx and both follow
# (docs/convergence.md). For the paper's settings use config/scenes/relax60.yaml
# (dx = 0.5/65, h = dx, background 100).
name: default_relax60
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/45, kernel: wendland_c4, h_over_dx: 2.4}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: auto}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: auto}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting:
  model: corrected
  theta_deg: 60
  alpha_sl: 0.5
  alpha_sg: 1.0
time: {dt: adaptive, end: 20.0, rest: {kinetic_energy: 5.0e-9, spread_drift: 1.0e-3, hold: 2.0}}
output: {interval: 0.02, frame_interval: 0.2}
