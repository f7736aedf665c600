#!/usr/bin/python3
"""Table of bench/incline.sh: incline.py OUT_DIR BETA ...

Per tilt beta: the liquid's centre-of-mass speed along the wall (least-squares slope of
liquid_com_x over the last third of the run), its displacement over the run, and whether
the exact 2D onset, (rho_l - rho_g) g0 A sin(beta_c) = alpha (cos theta_r - cos theta_a),
says it should slide."""
import json
import math
import os
import sys

import h5py
import numpy as np

out, betas = sys.argv[1], [float(b) for b in sys.argv[2:]]
print("| beta | slides by the formula | COM speed, last third | COM displacement | mean theta_D | wall s |")
print("|---|---|---|---|---|---|")
for beta in betas:
    run = os.path.join(out, "beta%g" % beta)
    if not os.path.exists(os.path.join(run, "summary.json")):
        print("| %g | missing | | | | |" % beta)
        continue
    s = json.load(open(os.path.join(run, "summary.json")))
    ts = h5py.File(os.path.join(run, "run.h5"))["timeseries"]
    t, x = ts["time"][:], ts["liquid_com_x"][:]
    last = t >= t[-1] * 2 / 3
    speed = np.polyfit(t[last], x[last], 1)[0]
    # The scene's numbers: rho_l - rho_g = 0.9, g0 = 11.66, alpha = 1, theta_r 80, theta_a 110.
    area = ts["mass_liquid"][0]  # rho_l = 1: the mass is the area (the whole drop is in the domain)
    sin_c = (math.cos(math.radians(80)) - math.cos(math.radians(110))) / (0.9 * 11.66 * area)
    beta_c = math.degrees(math.asin(min(1.0, sin_c)))
    print("| %g | %s (beta_c %.1f) | %.4f | %.4f | %.1f | %.0f |" % (
        beta, "yes" if beta > beta_c else "no", beta_c, speed, x[-1] - x[0],
        float(np.nanmean(ts["theta_d_deg"][:][last])), s["wall_time_s"]))
