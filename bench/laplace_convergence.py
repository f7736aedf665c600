"""Tables and plot of bench/laplace_convergence.sh: the Laplace jump's error against N
particles per radius, for each drop and each reference radius (the body's, the lattice
area's, the compressed area's), with the observed order (least-squares slope of log |error|
on log dx over the resolutions after the first) and whether the error falls at each step.
    /usr/bin/python3 bench/laplace_convergence.py OUT N ...
FROM=T averages each run's time series (run.h5) over t >= T instead of summary.json's window
(the last 20% of the run), the compressed area's radius taken at each sample; sample the
series finer than the box's acoustic period L / c0 (output.interval), or the mean aliases.
"""
import json
import math
import os
import sys

from observed_order import slope

RADIUS = {"large": 0.25, "small": 0.05}  # the scenes' drops
REFS = [("pressure_jump_exact", "R of the body"), ("pressure_jump_exact_lattice", "R of the lattice area"),
        ("pressure_jump_exact_area", "R of the compressed area")]


def window(s, h5, t_from, radius):
    """summary.json's jump and compressed-area reference replaced by their means over t >= t_from."""
    import h5py
    with h5py.File(h5, "r") as f:
        ts = f["timeseries"]
        t, jump, area = ts["time"][:], ts["pressure_jump"][:], ts["liquid_area"][:]
    keep = t >= t_from
    alpha = s["pressure_jump_exact"] * radius
    ratio = [j / (alpha * math.sqrt(math.pi / a)) for j, a in zip(jump[keep], area[keep])]
    s = dict(s, pressure_jump=float(jump[keep].mean()))
    s["pressure_jump_exact_area"] = s["pressure_jump"] / (sum(ratio) / len(ratio))
    return s


def main(out, ns):
    ns = sorted(int(n) for n in ns)
    curves = {}
    for drop in ("large", "small"):
        rows = []
        for n in ns:
            p = os.path.join(out, "%s_n%d" % (drop, n), "summary.json")
            if os.path.exists(p):
                s = json.load(open(p))
                if "FROM" in os.environ:
                    s = window(s, os.path.join(out, "%s_n%d" % (drop, n), "run.h5"), float(os.environ["FROM"]),
                               RADIUS[drop])
                rows.append((n, s))
        if not rows:
            continue
        print("\n%s drop: jump and its error against alpha / R" % drop)
        print("| per radius | particles | jump | vs " + " | vs ".join(r[1] for r in REFS) + " | max rho/rho0 - 1 | wall s |")
        print("|---" * (5 + len(REFS)) + "|")
        for n, s in rows:
            errs = ["%+.3f%%" % (100 * (s["pressure_jump"] / s[k] - 1)) for k, _ in REFS]
            print("| %d | %d | %.4f | %s | %.4f | %.0f |" % (n, s["particles"], s["pressure_jump"], " | ".join(errs),
                                                             s["final"]["max_density_dev"], s["wall_time_s"]))
        for k, name in REFS:
            xs = [1.0 / n for n, _ in rows]
            es = [s["pressure_jump"] / s[k] - 1 for _, s in rows]
            curves[(drop, name)] = (xs, es)
            if len(rows) < 3:
                continue
            tail = es[1:]
            falls = all(abs(b) < abs(a) and a * b > 0 for a, b in zip(tail, tail[1:]))
            print("%s vs %s: observed order %.2f over N >= %d, finest %+.3f%%, %s" % (
                drop, name, slope(xs[1:], tail), rows[1][0], 100 * es[-1],
                "falls at each step" if falls else "does not fall at each step (or changes sign)"))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, drop in zip(axes, ("large", "small")):
        for (d, name), (xs, es) in curves.items():
            if d == drop:
                ax.loglog(xs, [abs(e) * 100 for e in es], "o-", label="vs " + name)
        ax.set_title("%s drop" % drop)
        ax.set_xlabel("dx / R")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("|jump error| %")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "convergence.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
