# Hard case: the half drop of relax60 switched to a 175-degree wall: the exact cap
# is almost a full circle (R = 0.1768) standing on a base of half-width 0.0154 = 1.4 dx
# (D/D0 = 0.0616, method.md 5). The drop may roll or lift off; the test is that it stays
# finite, inside the domain and conserves mass, and how close it gets to the cap.
name: hard_theta175
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 0.5}
resolution: {dx: 0.5/45, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.25}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 175}
time: {dt: adaptive, end: 4.4}
output: {interval: 0.01, frame_interval: 0.5}
