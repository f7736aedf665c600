# A run that must blow up: the sound speed is far too low for the impact speed, so the
# walls cannot hold the drop and particles leave the domain through the bottom.
name: blowup
domain: {xmin: 0, xmax: 0.5, ymin: 0, ymax: 1}
resolution: {dx: 1/40}
boundaries: {left: symmetry, right: no_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 2, mu: 0.01, c0: 0.01}
  gas: {rho0: 1, mu: 0.01, gamma: 1.4, c0: 0.01}
fill: gas
bodies: [{shape: circle, phase: liquid, center: [0, 0.3], radius: 0.2, velocity: [0, -400]}]
time: {dt: adaptive, end: 1}
output: {interval: 1e-5, frame_interval: 1e-5}
