#!/usr/bin/python3
"""Table of bench/incline.sh: incline.py OUT_DIR BETA ...

Per tilt beta: the liquid's centre-of-mass speed along the wall (least-squares slope of
liquid_com_x over the last third of the run), its displacement over the run, and whether
the exact 2D onset, (rho_l - rho_g) g0 A sin(beta_c) = alpha (cos theta_r - cos theta_a),
says it should slide. Then the onset read from the sliding runs: a run slides steadily if its
speed over the last quarter is above 0.002 (the +-0.0015 jitter of a drop at rest, whose lines
move by whole particles) and at least 0.8 of that over the quarter before (a drop coming to
rest slows down); in 2D the steady speed grows linearly with rho g A sin(beta) - alpha
(cos theta_r - cos theta_a), so a least-squares line of those speeds against sin(beta),
extrapolated to zero speed, gives the measured beta_c."""
import json
import math
import os
import sys

import h5py
import numpy as np

out, betas = sys.argv[1], [float(b) for b in sys.argv[2:]]
print("| beta | slides by the formula | COM speed, last third | speed, 3rd / 4th quarter | steady | COM displacement | mean theta_D | wall s |")
print("|---|---|---|---|---|---|---|---|")
steady = []
beta_c = float("nan")
for beta in betas:
    run = os.path.join(out, "beta%g" % beta)
    if not os.path.exists(os.path.join(run, "summary.json")):
        print("| %g | missing | | | | | | |" % beta)
        continue
    s = json.load(open(os.path.join(run, "summary.json")))
    ts = h5py.File(os.path.join(run, "run.h5"))["timeseries"]
    t, x = ts["time"][:], ts["liquid_com_x"][:]
    last = t >= t[-1] * 2 / 3
    speed = np.polyfit(t[last], x[last], 1)[0]
    q3 = (t >= t[-1] / 2) & (t < t[-1] * 3 / 4)
    q4 = t >= t[-1] * 3 / 4
    s3, s4 = np.polyfit(t[q3], x[q3], 1)[0], np.polyfit(t[q4], x[q4], 1)[0]
    sliding = s4 > 0.002 and s4 >= 0.8 * s3
    if sliding:
        steady.append((math.sin(math.radians(beta)), s4))
    # The scene's numbers: rho_l - rho_g = 0.9, g0 = 11.66, alpha = 1, theta_r 80, theta_a 110.
    area = ts["mass_liquid"][0]  # rho_l = 1: the mass is the area (the whole drop is in the domain)
    sin_c = (math.cos(math.radians(80)) - math.cos(math.radians(110))) / (0.9 * 11.66 * area)
    beta_c = math.degrees(math.asin(min(1.0, sin_c)))
    print("| %g | %s (beta_c %.1f) | %.4f | %.4f / %.4f | %s | %.4f | %.1f | %.0f |" % (
        beta, "yes" if beta > beta_c else "no", beta_c, speed, s3, s4, "yes" if sliding else "no", x[-1] - x[0],
        float(np.nanmean(ts["theta_d_deg"][:][last])), s["wall_time_s"]))
if len(steady) >= 2:
    a, b = np.polyfit([p[0] for p in steady], [p[1] for p in steady], 1)
    measured = math.degrees(math.asin(-b / a)) if a > 0 and 0 < -b / a < 1 else float("nan")
    print("\nsteady sliding at %d tilts: speed = %.4f (sin beta - %.4f); zero speed at beta = %.1f degrees "
          "(exact %.1f, %+.1f%%)" % (len(steady), a, -b / a, measured, beta_c, 100 * (measured / beta_c - 1)))
else:
    print("\nfewer than two tilts slide steadily: no onset read")
