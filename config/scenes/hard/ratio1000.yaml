# Hard case: relax60 (corrected, 60 degrees, no-slip) with a gas 1000 times
# lighter and 100 times less viscous than the liquid (rho 1 / 0.001, mu 0.15 / 0.0015).
# One background pressure for both phases (P0 = 400/7, the liquid's c0 = 20), so the gas
# sound speed is sqrt(1.4 P0 / 0.001) = 283; the capillary limit on the light gas then sets
# dt ~ 7e-6 at dx = 0.5/30, ten times smaller than relax60's. Exact cap as relax60.
name: hard_ratio1000
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, P0: 57.142857, background: 100}
  gas:    {rho0: 0.001, mu: 0.0015, gamma: 1.4, P0: 57.142857, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 60}
time: {dt: adaptive, end: 3.0}
output: {interval: 0.02, frame_interval: 0.5}
