#!/usr/bin/python3
"""Table of the hard cases (bench/hard_cases.sh): hard_cases.py OUT_DIR [CASE ...]

Per case, from summary.json and run.h5's timeseries: the run's status; the largest relative
change of each phase's mass over the run; the largest count of fluid particles found inside
a wall at any output time; whether every recorded value is finite; the final contact angle
(circle fit, mean over the last 20%) and D/D0 against the exact cap of summary.json (for the
drift of the long run: the means over the first and last tenth of the run after t = 5)."""
import json
import os
import sys

import h5py
import numpy as np

out = sys.argv[1]
cases = sys.argv[2:] or ["theta15", "theta175", "ratio1000", "sessile90_long", "coarse25", "corner60",
                         "merge60", "glycerin"]

print("| case | fluid particles | steps | wall s | status | max mass drift liquid / gas | wall reflections | all finite | angle fit (exact) | D/D0 (exact) | note |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for name in cases:
    d = os.path.join(out, name)
    if not os.path.exists(os.path.join(d, "summary.json")):
        print("| %s | missing | | | | | | | | | |" % name)
        continue
    s = json.load(open(os.path.join(d, "summary.json")))
    with h5py.File(os.path.join(d, "run.h5"), "r") as f:
        ts = {k: f["timeseries"][k][:] for k in f["timeseries"].keys()}
    t = ts["time"]
    drift = [np.max(np.abs(ts[k] / ts[k][0] - 1)) if ts[k][0] > 0 else 0.0 for k in ("mass_liquid", "mass_gas")]
    core = ["kinetic_energy", "kinetic_energy_gas", "max_speed", "max_density_dev", "mass_liquid", "mass_gas"]
    finite = all(np.all(np.isfinite(ts[k])) for k in core)
    note = ""
    angle = "%.2f (%.0f)" % (s["contact_angle_fit_deg"], s["contact_angle_fit_deg_exact"]) \
        if s.get("contact_angle_fit_deg") is not None and "contact_angle_fit_deg_exact" in s else ""
    spread = ""
    if "spread_factor_exact" in s:  # a run whose line was lost at the end has no base
        measured = "no base" if s.get("spread_factor") is None else "%.4f" % s["spread_factor"]
        spread = "%s (%.4f)" % (measured, s["spread_factor_exact"])
    if name == "sessile90_long":
        span = t[-1] - 5.0
        early, late = (t >= 5) & (t < 5 + span / 10), t >= t[-1] - span / 10
        a, sp = ts["contact_angle_fit_deg"], ts["spread_factor"]
        note = "angle %.2f -> %.2f, D/D0 %.4f -> %.4f (t 5-%.0f vs %.0f-%.0f)" % (
            np.nanmean(a[early]), np.nanmean(a[late]), np.nanmean(sp[early]), np.nanmean(sp[late]),
            5 + span / 10, t[-1] - span / 10, t[-1])
    if name == "glycerin" and "max_spread_factor" in s:
        note = "max D/D0 %.3f at t U/D0 = %.2f after impact; eq. 15 %.2f / %.2f" % (
            s["max_spread_factor"], (s["time_of_max_spread"] - s["time_of_impact"]) * 1.41 / 2.45e-3,
            s["max_spread_factor_eq15_thin_film"], s["max_spread_factor_eq15_thick_film"])
        angle = spread = ""
    if s["status"] != "finished":
        note = (note + " " if note else "") + str(s.get("error", ""))[:120]
    print("| %s | %d | %d | %.0f | %s | %.1e / %.1e | %d | %s | %s | %s | %s |" % (
        name, s["particles"], s["steps"], s["wall_time_s"], s["status"], drift[0], drift[1],
        int(np.max(ts["wall_reflections"])), "yes" if finite else "NO", angle, spread, note))
