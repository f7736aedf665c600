#!/usr/bin/python3
"""Plots and a table from bench/wetting_compare.sh's runs: wetting_plots.py OUT_DIR."""
import glob
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

out = sys.argv[1]
runs = {}
for d in sorted(glob.glob(os.path.join(out, "*"))):
    if not os.path.isdir(d) or not os.path.exists(os.path.join(d, "summary.json")):
        continue
    name = os.path.basename(d)
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    with h5py.File(os.path.join(d, "run.h5"), "r") as f:
        ts = {k: f["timeseries"][k][:] for k in f["timeseries"].keys()}
    wall = float(open(d + ".time").read().split()[-1]) if os.path.exists(d + ".time") else float("nan")
    runs[name] = (summary, ts, wall)

def shear_profile(ts, t0, t1):
    m = (ts["time"] >= t0) & (ts["time"] <= t1)
    return np.array([np.nanmean(ts["wall_shear_%02d" % b][m]) for b in range(20)])

fig, axes = plt.subplots(2, 2, figsize=(12, 9))
for name, (s, ts, _) in runs.items():
    target = s.get("contact_angle_fit_deg_exact", s.get("contact_angle_exact", np.nan))
    axes[0, 0].plot(ts["time"], ts["contact_angle_fit_deg"] - target, label=name)
    axes[0, 1].plot(ts["time"], ts["spread_factor"], label=name)
    axes[1, 1].plot(ts["time"], ts["normal_deviation_deg"], label=name)
    if name.endswith("no_slip"):
        x = (np.arange(20) + 0.5) / 20
        axes[1, 0].plot(x, shear_profile(ts, 0.8 * ts["time"][-1], ts["time"][-1]), label=name + " (end)")
        axes[1, 0].plot(x, shear_profile(ts, 0.2, 0.3), "--", label=name + " (t~0.25)")
axes[0, 0].set(xlabel="t", ylabel="fit angle - target [deg]", title="contact angle deviation (paper figs. 1, 2, 6)")
axes[0, 1].set(xlabel="t", ylabel="D/D0", title="spread factor (paper fig. 9)")
axes[1, 0].set(xlabel="wall position, drop centre 0 to side 1", ylabel="du/dy", title="wall shear (paper figs. 3, 4, 7, 8)")
axes[1, 1].set(xlabel="t", ylabel="max normal deviation [deg]", title="normal deviation (paper fig. 5)")
for ax in axes.flat:
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out, "wetting_compare.png"), dpi=100)

rows = ["| run | final fit angle | local angle | target | D/D0 | D/D0 exact | max wall shear (end) | wall time s |",
        "|---|---|---|---|---|---|---|---|"]
for name, (s, ts, wall) in runs.items():
    rows.append("| %s | %.2f | %.2f | %.1f | %.4f | %.4f | %.3g | %.0f |" % (
        name, s["contact_angle_fit_deg"], s["contact_angle_local_deg"], s.get("contact_angle_fit_deg_exact", s.get("contact_angle_exact")),
        s["spread_factor"], s["spread_factor_exact"], s["max_wall_shear"], wall))
table = "\n".join(rows)
open(os.path.join(out, "table.md"), "w").write(table + "\n")
print(table)
