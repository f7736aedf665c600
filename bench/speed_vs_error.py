#!/usr/bin/python3
"""Speed against error (bench/speed_vs_error.sh): speed_vs_error.py OUT_DIR

Reads OUT_DIR/<case>_<kernel>_<N>/summary.json, computes each run's error against its
exact reference (method.md 5; the free surface's rod against the inviscid period without an
outer fluid), writes bench/speed_vs_error.csv and bench/speed_vs_error.png
(log-log error against wall time, one panel per case, the Pareto front drawn), and prints a
markdown table and the best setting per case."""
import csv
import glob
import json
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
bench = os.path.dirname(os.path.abspath(__file__))
CASES = [
    ("rod", "period error vs inviscid 0.2945 (rel.)"),
    ("laplace", "pressure-jump error vs alpha/R (rel.)"),
    ("relax60", "corrected: |final angle - 60| (deg)"),
    ("relax60_3p", "three_phase: |final angle - 60| (deg)"),
    ("impact90", "max D/D0 error vs eq. 15 h*>delta (rel.)"),
]


def error(case, s):
    """(error, note); error None when the run does not measure the case."""
    if case == "rod":
        # At 7.5 particles per radius the interface's own oscillation is not found (semi-axis
        # period 0); the centre-of-mass signal then gives a meaningless "period".
        if not s["period_semi_axis"] > 0:
            return None, "interface oscillation not resolved (semi-axis period not found)"
        return abs(s["period"] / s["period_exact"] - 1), "period %.4f (viscous theory %.4f)" % (
            s["period"], s["period_viscous_theory"])
    if case == "laplace":
        return abs(s["pressure_jump"] / s["pressure_jump_exact"] - 1), "jump %.3f (exact %.3f)" % (
            s["pressure_jump"], s["pressure_jump_exact"])
    if case.startswith("relax60"):
        if s.get("contact_angle_fit_deg") is None:  # the fitted circle did not reach the wall
            return float("nan"), "no circle fit"
        return abs(s["contact_angle_fit_deg"] - 60), "angle %.2f, D/D0 %+.1f%%" % (
            s["contact_angle_fit_deg"], 100 * (s["spread_factor"] / s["spread_factor_exact"] - 1))
    return abs(s["max_spread_factor"] / s["max_spread_factor_eq15_thick_film"] - 1), "max D/D0 %.3f (eq. 15 %.3f)" % (
        s["max_spread_factor"], s["max_spread_factor_eq15_thick_film"])


rows = []
for d in sorted(glob.glob(os.path.join(out, "*", "summary.json"))):
    name = os.path.basename(os.path.dirname(d))
    parts = name.split("_")
    n, kernel = int(parts[-1]), "_".join(parts[-3:-1]) if parts[-2] == "c2" else parts[-2]
    case = name[: name.index("_" + kernel)]
    s = json.load(open(d))
    if s["status"] != "finished":
        rows.append(dict(case=case, kernel=kernel, n=n, status=s["status"], particles=s["particles"]))
        continue
    e, extra = error(case, s)
    rows.append(dict(case=case, kernel=kernel, n=n, status="finished" if e is not None else "unresolved",
                     particles=s["particles"], steps=s["steps"], wall_s=s["wall_time_s"],
                     pss=s["particle_steps_per_s"], error=e if e is not None else "", extra=extra))

order = {c: i for i, (c, _) in enumerate(CASES)}
rows.sort(key=lambda r: (order.get(r["case"], 99), r["kernel"], r["n"]))
fields = ["case", "kernel", "n", "status", "particles", "steps", "wall_s", "pss", "error", "extra"]
with open(os.path.join(bench, "speed_vs_error.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    w.writeheader()
    for r in rows:
        w.writerow({k: r.get(k, "") for k in fields})

print("| case | kernel | N | fluid particles | steps | wall s | particle-steps/s | error | also |")
print("|---|---|---|---|---|---|---|---|---|")
for r in rows:
    if r["status"] != "finished":
        print("| %s | %s | %d | %d | %s | %s | %s | %s | %s |" % (
            r["case"], r["kernel"], r["n"], r["particles"], r.get("steps", ""), "%.1f" % r["wall_s"] if "wall_s" in r else "",
            "%.2e" % r["pss"] if "pss" in r else "", r["status"], r.get("extra", "")))
        continue
    print("| %s | %s | %d | %d | %d | %.1f | %.2e | %.3g | %s |" % (r["case"], r["kernel"], r["n"], r["particles"],
                                                                r["steps"], r["wall_s"], r["pss"], r["error"], r["extra"]))


def pareto(pts):
    """Indices of the runs no other run beats in both wall time and error."""
    return [i for i, (t, e) in enumerate(pts) if not any(t2 <= t and e2 <= e and (t2, e2) != (t, e) for t2, e2 in pts)]


print()
fig, axes = plt.subplots(1, len(CASES), figsize=(4 * len(CASES), 3.6))
for ax, (case, label) in zip(axes, CASES):
    done = [r for r in rows if r["case"] == case and r["status"] == "finished"]
    for kernel, marker in (("quintic", "o"), ("wendland_c2", "s"), ("freesurface", "^")):
        rs = sorted([r for r in done if r["kernel"] == kernel], key=lambda r: r["wall_s"])
        if not rs:
            continue
        series = "free surface (quintic)" if kernel == "freesurface" else kernel
        ax.loglog([r["wall_s"] for r in rs], [max(r["error"], 1e-6) for r in rs], marker + "-", label=series)
        for r in rs:
            ax.annotate(str(r["n"]), (r["wall_s"], max(r["error"], 1e-6)), fontsize=7, xytext=(3, 3),
                        textcoords="offset points")
    if done:
        pts = [(r["wall_s"], r["error"]) for r in done]
        front = sorted((pts[i] for i in pareto(pts)))
        ax.loglog([p[0] for p in front], [max(p[1], 1e-6) for p in front], "k:", lw=1, label="Pareto front")
        best = min(done, key=lambda r: r["error"])
        cheap = min((r for r in done if r["error"] <= 1.5 * best["error"]), key=lambda r: r["wall_s"])
        print("- %s: most accurate %s N = %d (error %.3g, %.0f s); cheapest within 1.5x of that: %s N = %d "
              "(error %.3g, %.0f s)" % (case, best["kernel"], best["n"], best["error"], best["wall_s"],
                                        cheap["kernel"], cheap["n"], cheap["error"], cheap["wall_s"]))
    ax.set_title(case, fontsize=10)
    ax.set_xlabel("wall time, s (1 thread)")
    ax.set_ylabel(label, fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(bench, "speed_vs_error.png"), dpi=110)
