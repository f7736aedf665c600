#!/usr/bin/python3
"""Tables and a log-log plot of bench/cap_convergence.sh's runs: OUT N ...

Per resolution 0.5/N the runs started below (n<N>_below) and above (n<N>_above) theta_D:
the circle-fit angle, the base angle and D/D0 against the exact cap of the run's own area,
their mean over the two sides, and the half-difference (the pinning band's half-width).
The observed order is the least-squares slope of log |error| on log dx over the resolutions
after the first (at least two), printed with the finest error.

With FROM=T in the environment the three measures are the means over t >= T of each run's
timeseries (run.h5) instead of its summary's window: a long window that averages the
base's hops between lattice positions (docs/convergence.md). The base angle is then the
angle of the exact cap of the run's own area whose base is the mean D."""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from observed_order import slope

out, ns = sys.argv[1], [int(n) for n in sys.argv[2:]]


def load(n, side):
    p = os.path.join(out, "n%d_%s" % (n, side), "summary.json")
    if not os.path.exists(p):
        return None
    s = json.load(open(p))
    return s if s.get("status") == "finished" else None


def cap_spread(theta, area, d0):  # D/D0 of the cap of `area` at angle theta (radians)
    return 2 * math.sqrt(area / (theta - math.sin(theta) * math.cos(theta))) * math.sin(theta) / d0


def base_angle(spread, area, d0):  # its inverse by bisection (D/D0 falls with theta)
    lo, hi = 1e-3, math.pi - 1e-3
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if cap_spread(mid, area, d0) < spread else (mid, hi)
    return math.degrees(0.5 * (lo + hi))


def windowed(n, side, s, t_from):
    """The summary's three measures as means over t >= t_from of run.h5's timeseries."""
    import h5py
    import numpy as np
    ts = h5py.File(os.path.join(out, "n%d_%s" % (n, side), "run.h5"), "r")["timeseries"]
    keep = ts["time"][:] >= t_from
    spread = float(np.mean(ts["spread_factor"][:][keep]))
    fits = ts["contact_angle_fit_deg"][:][keep]
    theta = math.radians(s["contact_angle_fit_deg_exact"])
    d0 = 0.5  # the scene's drop: area pi 0.25^2 / 2, as a half disc of diameter 0.5
    # The run's own lattice area, from its exact spread: solve cap_spread(theta, A, d0) = exact.
    area = (s["spread_factor_exact"] * d0 / (2 * math.sin(theta))) ** 2 * (theta - math.sin(theta) * math.cos(theta))
    return dict(s, spread_factor=spread, contact_angle_base_deg=base_angle(spread, area, d0),
                contact_angle_fit_deg=float(np.nanmean(fits)) if np.isfinite(fits).any() else None)


T_FROM = float(os.environ["FROM"]) if os.environ.get("FROM") else None


def diff(v, ref):  # None where the run has no value (a fitted circle that misses the wall)
    return None if v is None else v - ref


def cell(v):
    return "-" if v is None else "%+.3f" % v


rows = []
print("| dx | side | at rest (t) | fit angle err | base angle err | D/D0 err | wall s |")
print("|---|---|---|---|---|---|---|")
for n in ns:
    r = {"n": n, "dx": 0.5 / n}
    for side in ("below", "above"):
        s = load(n, side)
        if s is None:
            print("| 0.5/%d | %s | missing | | | | |" % (n, side))
            continue
        if T_FROM is not None:
            s = windowed(n, side, s, T_FROM)
        theta = s["contact_angle_fit_deg_exact"]
        e = {"fit": diff(s["contact_angle_fit_deg"], theta), "base": diff(s["contact_angle_base_deg"], theta),
             "spread": 100 * (s["spread_factor"] / s["spread_factor_exact"] - 1)}
        r[side] = e
        rest = "yes (%.1f)" % s["rest_time"] if s.get("at_rest") == 1 else "no (t = %.1f)" % s["sim_time"]
        print("| 0.5/%d | %s | %s | %s | %s | %s%% | %.0f |" % (
            n, side, rest, cell(e["fit"]), cell(e["base"]), cell(e["spread"]), s["wall_time_s"]))
    rows.append(r)

print()
print("| dx | fit mean | fit half-band | base mean | base half-band | D/D0 mean | D/D0 half-band |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    if "below" not in r or "above" not in r:
        continue
    cells = []
    for k in ("fit", "base", "spread"):
        lo, hi = r["below"][k], r["above"][k]
        r[k + "_mean"], r[k + "_band"] = (None, None) if lo is None or hi is None else (0.5 * (lo + hi), 0.5 * (hi - lo))
        cells += [cell(r[k + "_mean"]), cell(r[k + "_band"])]
    print("| 0.5/%d | %s |" % (r["n"], " | ".join(cells)))

full = [r for r in rows if "fit_mean" in r]
print()
for k, unit in (("fit", "deg"), ("base", "deg"), ("spread", "%")):
    for part in ("mean", "band"):
        xs = [r["dx"] for r in full[1:]]
        ys = [r[k + "_" + part] for r in full[1:]]
        fin = full[-1][k + "_" + part] if full else None
        print("%-6s %-4s: observed order %.2f over dx after the first, finest %s %s" % (k, part, slope(xs, ys), cell(fin), unit))

if full:
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, (k, label) in zip(axes, (("fit", "circle-fit angle error, deg"), ("base", "base angle error, deg"),
                                     ("spread", "D/D0 error, %"))):
        dx = [r["dx"] for r in full]
        for side, mark in (("below", "v"), ("above", "^")):
            ax.loglog(dx, [max(abs(r[side][k]), 1e-3) if r[side][k] is not None else float("nan") for r in full],
                      mark + "-", label="from " + side)
        ax.loglog(dx, [max(abs(r[k + "_mean"]), 1e-3) if r[k + "_mean"] is not None else float("nan") for r in full],
                  "ko-", label="mean of the two")
        ax.set_xlabel("dx")
        ax.set_title(label, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(os.path.basename(out))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "convergence.png"), dpi=100)
    print("wrote", os.path.join(out, "convergence.png"))
