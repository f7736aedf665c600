# 2D water drop impact at a constant contact angle (paper 4.4; method.md 5, case impact).
# A half drop (symmetry at x = 0), R = 250 um, centre 375 um above a no-slip wall, falling
# at 1 m/s under g = 9.8: We = rho U^2 D0 / alpha = 6.86, Re = rho U D0 / mu = 440.
# A square of 3 x 375 = 1125 um, 100 x 100 particles (dx = 11.25 um, 776 in the half drop).
# Water rho 1000, mu 1.136e-3 (from Re), alpha 0.0729 (from We); air rho 1.2, mu 1.8e-5
# (the paper gives no air values: chosen). Sound speeds: 20 m/s in the water (Mach 0.05 at
# the impact speed), 150 m/s in the air, so that the impact pressure (~rho U^2 = 1 kPa)
# compresses the air by under 5%; background 5 kPa in both phases, above alpha / (2 h).
# The step is adaptive: the capillary limit on the air density sets it (~1.5e-8 s).
# theta_D: --set wetting.theta_deg=<degrees> (the sweep: bench/impact_sweep.sh).
# Without the air (experimental): --set gas=none --set resolution.h_over_dx=1.3 (at h = dx the
# free-surface liquid blows up here; bench/RESULTS.md, free-surface liquid).
name: impact_water
domain: {xmin: 0, xmax: 1125e-6, ymin: 0, ymax: 1125e-6}
resolution: {dx: 1125e-6/100, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1000, mu: 1.136e-3, gamma: 7, c0: 20, background: 5000}
  gas:    {rho0: 1.2, mu: 1.8e-5, gamma: 1.4, c0: 150, background: 5000}
fill: gas
gravity: [0, -9.8]
bodies:
  - {shape: circle, phase: liquid, center: [0, 375e-6], radius: 250e-6, velocity: [0, -1]}
surface_tension: {alpha: 0.0729}
wetting: {model: corrected, theta_deg: 90}
time: {dt: adaptive, end: 1.5e-3}
output: {interval: 5e-6, frame_interval: 5e-5}
