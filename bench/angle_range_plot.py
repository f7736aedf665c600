#!/usr/bin/python3
"""Reached against imposed contact angle for the two closures: angle_range_plot.py OUT.png
LABEL=DIR [LABEL=DIR ...], each DIR an output folder of bench/angle_range.sh. Writes the plot
and, beside it, a CSV (label, theta_D, circle-fit angle, D/D0, exact D/D0) of every run
that finished on the wall."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
series = [a.split("=", 1) for a in sys.argv[2:]]
rows = []
fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.6))
for label, folder in series:
    pts = []
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name, "summary.json")
        if not name.startswith("theta") or not os.path.exists(path):
            continue
        s = json.load(open(path))
        fit = s.get("contact_angle_fit_deg")
        if s["status"] != "finished" or fit is None or not math.isfinite(fit):
            continue
        theta = float(name[len("theta"):])
        pts.append((theta, fit, s["spread_factor"], s["spread_factor_exact"]))
    pts.sort()
    rows += [[label, "%g" % p[0], "%.2f" % p[1], "%.4f" % p[2], "%.4f" % p[3]] for p in pts]
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
    bx.plot([p[0] for p in pts], [100 * (p[2] / p[3] - 1) for p in pts], "o-", label=label)
ax.plot([0, 180], [0, 180], "k:", lw=1, label="reached = imposed")
ax.set_xlabel("imposed theta_D [deg]")
ax.set_ylabel("reached angle, circle fit [deg]")
ax.set_xlim(0, 180), ax.set_ylim(0, 180)
ax.legend()
bx.axhline(0, color="k", lw=0.8)
bx.set_xlabel("imposed theta_D [deg]")
bx.set_ylabel("D/D0 error against the exact cap [%]")
bx.set_ylim(-60, 60)
bx.legend()
fig.suptitle("relax60 half drop (bench/angle_range.sh; each series' start and end time: bench/RESULTS.md)")
fig.tight_layout()
fig.savefig(out, dpi=110)
with open(os.path.splitext(out)[0] + ".csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["closure", "theta_D_deg", "angle_fit_deg", "spread_factor", "spread_factor_exact"])
    w.writerows(rows)
print("wrote", out)
