# A drop on micro-pillars: a row of solid pillars (width 0.05, gap 0.05, height 0.1,
# so the solid fraction of the base f = width / (width + gap) = 0.5) on the floor, the
# pillar material at theta = 120 degrees (line-force closure), a block of liquid (0.4 x 0.45,
# area 0.18) laid on their tops over 3-4 pillars, no gravity: a round drop would touch one
# pillar and be held on it (each top edge pins a line). In the Cassie state (gas in the gaps)
# the apparent angle is Cassie-Baxter's cos theta* = f (cos theta + 1) - 1: 138.6 degrees
# here; in the Wenzel state the liquid fills the gaps. bench/pillars.sh runs f = 1/3, 1/2, 2/3.
name: pillars
domain: {xmin: 0, xmax: 1.4, ymin: 0, ymax: 1.0}
resolution: {dx: 0.5/30, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: free_slip, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: pillars, phase: solid, width: 0.05, gap: 0.05, height: 0.1, from: 0.1, to: 1.3, theta_deg: 120}
  - {shape: box, phase: liquid, min: [0.5, 0.1], max: [0.9, 0.55]}
surface_tension: {alpha: 1}
wetting: {model: corrected, closure: line_force, theta_deg: 120}
time: {dt: adaptive, end: 6}
output: {interval: 0.01, frame_interval: 0.5}
