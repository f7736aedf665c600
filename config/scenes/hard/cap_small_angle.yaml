# Small contact angles: the relax60 drop's area (pi 0.25^2 / 2, D0 = 0.5) as a
# half cap at x = 0 (symmetry) on a no-slip floor, starting at theta_deg of the body and
# relaxing to wetting.theta_deg. A small-angle wedge spreads slowly (the viscous resistance of
# a wedge grows as 1/theta: Cox-Voinov), so bench/angle_range.sh starts each angle below 60
# from a cap 15 degrees above it. The 1.0 x 0.4 domain holds the 10-degree base (half-width
# 0.917) with a kernel support to spare. The closure is the default (eq12) unless set.
name: cap_small_angle
domain: {xmin: 0, xmax: 1.0, ymin: 0, ymax: 0.4}
resolution: {dx: 0.5/45, kernel: quintic, h_over_dx: 1.0}
boundaries: {left: symmetry, right: free_slip, bottom: no_slip, top: free_slip}
phases:
  liquid: {rho0: 1, mu: 0.15, gamma: 7, c0: 20, background: 100}
  gas:    {rho0: 1, mu: 0.15, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies:
  - {shape: cap, phase: liquid, wall: bottom, at: 0, area: 0.09817477, theta_deg: 35}
surface_tension: {alpha: 1}
wetting: {model: corrected, theta_deg: 20}
time: {dt: adaptive, end: 12.0}
output: {interval: 0.02, frame_interval: 1.0}
