#!/usr/bin/python3
"""Convergence plots (paper figs. 16-19) from bench/convergence.sh's runs:
convergence_plots.py OUT_DIR N [N ...] -> bench/convergence.png

Fit angle and D/D0 vs time per resolution (the exact cap dashed), and the wall shear
profile averaged over the last 20% of each run, from the drop centre (0) to the side (1)."""
import json
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, ns = sys.argv[1], sys.argv[2:]
fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.2))
for n in ns:
    d = os.path.join(out, "n" + n)
    if not os.path.exists(os.path.join(d, "summary.json")):
        continue
    s = json.load(open(os.path.join(d, "summary.json")))
    ts = h5py.File(os.path.join(d, "run.h5"), "r")["timeseries"]
    t = ts["time"][:]
    label = "dx = 0.5/%s" % n
    a1.plot(t, ts["contact_angle_fit_deg"][:], label=label)
    line, = a2.plot(t, ts["spread_factor"][:], label=label)
    a2.axhline(s["spread_factor_exact"], color=line.get_color(), ls="--", lw=0.8)
    late = t >= 0.8 * t[-1]
    shear = [np.nanmean(ts["wall_shear_%02d" % b][:][late]) for b in range(20)]
    a3.plot((np.arange(20) + 0.5) / 20, shear, "o-", ms=3, label=label)
a1.axhline(60, color="k", ls="--", lw=0.8)
a1.set(xlabel="t", ylabel="fit angle [deg]", title="angle (target 60)")
a2.set(xlabel="t", ylabel="D / D0", title="spread factor (dashed: exact cap)")
a3.set(xlabel="distance from the drop centre (0) to the side (1)", ylabel="du/dy",
       title="wall shear at equilibrium (last 20%)")
for a in (a1, a2, a3):
    a.legend(fontsize=8)
fig.tight_layout()
# bench/convergence.png for the plain study, bench/convergence_<variant>.png for a variant folder.
variant = os.path.basename(os.path.normpath(out))[len("convergence"):]
fig.savefig(os.path.join(os.path.dirname(os.path.abspath(__file__)), "convergence%s.png" % variant), dpi=100)
