# The oscillating rod against the exact linear theory of an unbounded two-fluid drop
# (DropModes.hpp dropModeExact; bench/rod_theory.py): R = 0.1875, rho 1/1, alpha 1, the quarter
# [0, 0.8]^2 with two symmetry planes (x = 0, y = 0). Three changes from rod.yaml (the paper's
# 1 x 1 box, quintic h = dx, background 100):
#  - the box: its walls at 4.3 R instead of 2.7 R. The outer potential flow of mode 2 in a
#    circular box of radius Rb lengthens the period by about (R / Rb)^4 / 2 for equal
#    densities: 0.15% at Rb = 0.8 (docs/convergence.md gives the measured shift);
#  - the start: the exact linear normal mode 2 of the two viscous fluids (velocity_field type
#    mode2_exact, both fluids) instead of eq. 14's field in the liquid alone with the gas at
#    rest, which also excites modes 6, 10, ..., a vortical flow inside and a shear layer at the
#    interface, all of which a damped cosine fitted to mode 2 reads too (docs/convergence.md);
#  - the kernel and background of the convergence study (Wendland C4 at h = 2.4 dx,
#    background 1.5 alpha / h: docs/convergence.md), and mu 0.01, whose damping
#    (gamma / omega ~ 0.1) leaves several periods to read.
# The drop relaxes until t = 0.3, then both fluids take the mode's field, the interface's
# amplitude 0.03 R (the linear regime).
# bench/rod_convergence.sh fits a damped cosine to the liquid's quadrupole moment against the
# theory for the radius of the liquid's lattice area (summary.json *_theory_lattice).
name: rod_free
domain: {xmin: 0, xmax: 0.8, ymin: 0, ymax: 0.8}
resolution: {dx: 0.5/30, kernel: wendland_c4, h_over_dx: 2.4}
boundaries: {left: symmetry, right: no_slip, bottom: symmetry, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 0.01, gamma: 7, c0: 20, background: auto}
  gas:    {rho0: 1, mu: 0.01, gamma: 1.4, c0: 20, background: auto}
fill: gas
bodies:
  - {shape: circle, phase: liquid, center: [0, 0], radius: 0.1875}
surface_tension: {alpha: 1}
velocity_field: {type: mode2_exact, amplitude: 0.03, center: [0, 0], at_time: 0.3}
time: {dt: 1e-4, end: 1.5}
output: {interval: 0.002, frame_interval: 0.5}
