"""Table of bench/rod_convergence.sh: mode 2's period and damping rate against the exact
linear theory for the radius of the liquid's lattice area (summary.json
`period_viscous_theory_lattice`, `damping_rate_theory_lattice`: DropModes.hpp dropModeExact), from a least-squares fit of
    x(t) = c + A exp(-gamma t) cos(omega t + phi)
to the liquid's quadrupole moment (run.h5 timeseries `deformation`) over [t_kick + SKIP,
t_kick + SKIP + SPAN exact periods]; the kick's first response is not the normal mode alone,
so the fit starts a little after it. The spread of the estimates over the windows SKIP = 0.05,
0.1, 0.2 and SPAN = 2, 3 periods is printed beside them. Observed order: the least-squares
slope of log |error| on log dx over the resolutions after the first.
    python3 bench/rod_convergence.py OUT N ...
"""
import json
import math
import os
import sys

import h5py
import numpy as np
import yaml
from scipy.optimize import least_squares

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from observed_order import slope  # noqa: E402

SKIP, SPAN = 0.1, 3.0
WINDOWS = [(s, p) for s in (0.05, 0.1, 0.2) for p in (2.0, 3.0)]


def fit(t, x, t0, period, gamma, skip, span):
    m = (t >= t0 + skip) & (t <= t0 + skip + span * period)
    tt, xx = t[m] - t0, x[m]

    def res(p):
        A, g, w, ph, c = p
        return A * np.exp(-g * tt) * np.cos(w * tt + ph) + c - xx

    _, g, w, _, _ = least_squares(res, [np.abs(xx).max(), gamma, 2 * math.pi / period, 0.0, 0.0]).x
    return 2 * math.pi / w, g


def main():
    out, ns = sys.argv[1], [int(n) for n in sys.argv[2:]]
    rows = []
    for n in ns:
        d = os.path.join(out, "n%d" % n)
        if not os.path.exists(os.path.join(d, "summary.json")):
            print("n%d: no summary" % n)
            continue
        s = json.load(open(os.path.join(d, "summary.json")))
        with h5py.File(os.path.join(d, "run.h5"), "r") as f:
            t, x = f["timeseries/time"][:], f["timeseries/deformation"][:]
            t0 = yaml.safe_load(f.attrs["scene"])["velocity_field"]["at_time"]  # the kick
        T0, g0 = s["period_viscous_theory_lattice"], s["damping_rate_theory_lattice"]
        est = [fit(t, x, t0, T0, g0, sk, sp) for sk, sp in WINDOWS]
        T, g = est[WINDOWS.index((SKIP, SPAN))]
        eT = [100 * (e[0] / T0 - 1) for e in est]
        eg = [100 * (e[1] / g0 - 1) for e in est]
        rows.append((n, 0.5 / n, 100 * (T / T0 - 1), 100 * (g / g0 - 1), min(eT), max(eT), min(eg), max(eg), s))
    print("| 0.5/N | per radius | lattice R / R | period | exact | error | windows | damping rate | exact | error | windows | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n, dx, eT, eg, lo, hi, glo, ghi, s in rows:
        T0, g0 = s["period_viscous_theory_lattice"], s["damping_rate_theory_lattice"]
        print("| 0.5/%d | %.1f | %.5f | %.4f | %.4f | %+.2f%% | %+.2f to %+.2f | %.3f | %.3f | %+.1f%% | %+.1f to %+.1f | %.0f |" % (
            n, 0.1875 / dx, s["radius_lattice"] / 0.1875, T0 * (1 + eT / 100), T0, eT, lo, hi, g0 * (1 + eg / 100), g0, eg,
            glo, ghi, s["wall_time_s"]))
    if rows:
        print("exact for R = 0.1875: period %.4f, damping rate %.4f" % (rows[0][8]["period_viscous_theory"], rows[0][8]["damping_rate_theory"]))
    for name, k in (("period", 2), ("damping rate", 3)):
        errs = [r[k] for r in rows]
        later = rows[1:]
        signs = {math.copysign(1, r[k]) for r in later}
        order = slope([r[1] for r in later], [r[k] for r in later])
        falls = all(abs(b[k]) < abs(a[k]) for a, b in zip(later, later[1:]))
        print("%s: errors %s; after the first: %s, observed order %s; finest %+.2f%%" % (
            name, ", ".join("%+.2f" % e for e in errs),
            "one sign" if len(signs) == 1 else "a sign change",
            "%.2f" % order if len(signs) == 1 and falls else "none (%s)" % ("sign change" if len(signs) > 1 else "does not fall at each step"),
            errs[-1] if errs else float("nan")))


if __name__ == "__main__":
    main()
