# A run that must blow up: the sound speed is far too low for the impact speed and the
# background pressure, so the liquid cannot hold its particles apart; the walls keep them in
# the domain (they are impermeable) and the run ends with a non-finite particle at t ~ 8.
name: blowup
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 1}
resolution: {dx: 1/40}
boundaries: {left: symmetry, right: no_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 2, mu: 0.01, c0: 0.01, background: 0.5}
  gas: {rho0: 1, mu: 0.01, gamma: 1.4, c0: 0.01, background: 0.5}
fill: gas
gravity: [0, -1]
bodies: [{shape: circle, phase: liquid, center: [0, 0.3], radius: 0.2, velocity: [0, -400]}]
time: {dt: adaptive, end: 20}
output: {interval: 0.01, frame_interval: 0.5}
