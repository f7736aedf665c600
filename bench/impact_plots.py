#!/usr/bin/python3
"""Plots and a table for bench/impact_sweep.sh: impact_plots.py OUT_DIR [PLOT_DIR]

Writes bench/impact_spread.png (max spread vs angle with the two branches of paper eq. 15;
D/D0 vs 4 mu t / (rho D0^2) up to the maximum, fig. 14), bench/impact_max_spread.png
(the drops at maximum spread, fig. 13) and bench/impact_glycerin.png (D/D0 and the
dynamic angle vs t U / D0, figs. 11 and 15), or the same names in PLOT_DIR; prints a
markdown table."""
import glob
import json
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
bench = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(__file__))


def load(name):
    d = os.path.join(out, name)
    if not os.path.exists(os.path.join(d, "summary.json")):
        return None
    s = json.load(open(os.path.join(d, "summary.json")))
    f = h5py.File(os.path.join(d, "run.h5"), "r")
    ts = {k: f["timeseries"][k][:] for k in f["timeseries"].keys()}
    return s, ts, f


water = []
for path in glob.glob(os.path.join(out, "water_*")):
    if os.path.isdir(path):
        angle = float(path.rsplit("_", 1)[1])
        r = load(os.path.basename(path))
        if r:
            water.append((angle, *r))
water.sort(key=lambda w: w[0])

print("| theta_D | max D/D0 | t of max after impact [ms] | peak passed | eq. 15 h* < delta | eq. 15 h* > delta | vs band | max detached liquid | particles | steps | wall time s |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for angle, s, ts, f in water:
    lo, hi = s["max_spread_factor_eq15_thin_film"], s["max_spread_factor_eq15_thick_film"]
    m = s["max_spread_factor"]
    band = "yes" if lo <= m <= hi else ("below" if m < lo else "above")
    # A maximum in the last 5% of the run is a lower bound: the drop was still spreading.
    passed = "yes" if s["time_of_max_spread"] < 0.95 * s["sim_time"] else "no (still spreading)"
    print("| %g | %.3f | %.3f | %s | %.3f | %.3f | %s | %d | %d | %d | %.0f |" % (
        angle, m, 1e3 * (s["time_of_max_spread"] - s["time_of_impact"]), passed, lo, hi, band,
        s["max_detached_liquid"], s["particles"], s["steps"], s["wall_time_s"]))

if water:
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    th = np.linspace(40, 179, 200)
    s0 = water[0][1]
    We, Re = s0["weber_number"], s0["reynolds_number"]
    # The eq. 15 curves from the runs' own summary values (one per angle) joined by lines.
    a1.plot([w[0] for w in water], [w[1]["max_spread_factor_eq15_thin_film"] for w in water], "g--",
            label="eq. 15, h* < delta")
    a1.plot([w[0] for w in water], [w[1]["max_spread_factor_eq15_thick_film"] for w in water], "g-",
            label="eq. 15, h* > delta")
    a1.plot([w[0] for w in water], [w[1]["max_spread_factor"] for w in water], "ko", label="SPH, corrected model")
    a1.set_xlabel("theta_D [deg]")
    a1.set_ylabel("D_max / D0")
    a1.set_title("water impact, We = %.2f, Re = %.0f" % (We, Re))
    a1.legend()
    for angle, s, ts, f in water:
        keep = ts["time"] <= s["time_of_max_spread"]
        a2.plot(ts["time_viscous"][keep], ts["spread_factor"][keep], label="%g deg" % angle)
    a2.set_xlabel("4 mu t / (rho D0^2), t from first contact")
    a2.set_ylabel("D / D0")
    a2.set_title("spread up to the maximum (paper fig. 14)")
    a2.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(bench, "impact_spread.png"), dpi=100)

    n = len(water)
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.3 * n), sharex=True)
    for ax, (angle, s, ts, f) in zip(np.atleast_1d(axes), water):
        frames = f["frames"]
        times = {k: frames[k].attrs["time"] for k in frames.keys()}
        key = min(times, key=lambda k: abs(times[k] - s["time_of_max_spread"]))
        g = frames[key]
        x, y, ph = g["x"][:], g["y"][:], g["phase"][:]
        liq = ph == 0
        ax.scatter(np.concatenate([x[liq], -x[liq]]) * 1e3, np.concatenate([y[liq], y[liq]]) * 1e3, s=1, c="tab:blue")
        ax.set_aspect("equal")
        ax.set_ylim(0, 0.6)
        ax.set_ylabel("%g deg" % angle, fontsize=8)
        ax.set_yticks([])
    np.atleast_1d(axes)[-1].set_xlabel("x [mm] (mirrored at the symmetry plane)")
    fig.suptitle("drops near maximum spread (nearest frame; paper fig. 13)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(bench, "impact_max_spread.png"), dpi=100)

g = load("glycerin")
if g:
    s, ts, f = g
    print()
    print("| glycerin | max D/D0 | t of max [ms] | t U/D0 at max | eq. 15 h* < delta | eq. 15 h* > delta | particles | steps | wall time s |")
    print("|---|---|---|---|---|---|---|---|---|")
    tmax = s["time_of_max_spread"] - s["time_of_impact"]
    print("| Kistler, theta_e %g | %.3f | %.3f | %.2f | %.3f | %.3f | %d | %d | %.0f |" % (
        s["contact_angle_fit_deg_exact"], s["max_spread_factor"], 1e3 * tmax,
        ts["time_inertial"][np.argmin(np.abs(ts["time"] - s["time_of_max_spread"]))],
        s["max_spread_factor_eq15_thin_film"], s["max_spread_factor_eq15_thick_film"], s["particles"], s["steps"],
        s["wall_time_s"]))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    a1.plot(ts["time_inertial"], ts["spread_factor"], "k-")
    a1.set_xlabel("t U / D0 (from first contact)")
    a1.set_ylabel("D / D0")
    a1.set_title("glycerin, We = %.0f, Re = %.0f (paper fig. 11)" % (s["weber_number"], s["reynolds_number"]))
    a2.plot(ts["time_inertial"], ts["theta_d_deg"], "r-", label="theta_D applied (eq. 16)")
    a2.plot(ts["time_inertial"], ts["contact_angle_local_deg"], "b.", ms=2, label="measured, local fit")
    a2.set_xlabel("t U / D0 (from first contact)")
    a2.set_ylabel("angle [deg]")
    a2.set_title("dynamic contact angle (paper fig. 15)")
    a2.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(bench, "impact_glycerin.png"), dpi=100)
