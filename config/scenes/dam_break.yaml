# A liquid column collapses under gravity into a
# box of lighter gas (two-phase dam break, density ratio 10), no surface tension,
# no-slip walls all round.
name: dam_break_two_phase
domain: {xmin: 0, xmax: 2, ymin: 0, ymax: 1}
resolution: {dx: 1/40, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: no_slip, right: no_slip, bottom: no_slip, top: no_slip}
phases:
  liquid: {rho0: 1.0, mu: 0.005, gamma: 7, c0: 30, background: 0.5}
  gas:    {rho0: 0.1, mu: 0.0005, gamma: 1.4, c0: 30, background: 0.5}
fill: gas
bodies:
  - {shape: box, phase: liquid, min: [0, 0], max: [0.6, 0.6]}
gravity: [0, -9.81]
time: {dt: adaptive, end: 1.0}
output: {interval: 0.01, frame_interval: 0.05}
