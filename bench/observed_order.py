"""The observed order of a convergence study: the least-squares slope of log |error| on log dx.
Points without an error (None, zero or not finite) are left out; NaN below two points."""
import math


def slope(xs, ys):
    pts = [(math.log(x), math.log(abs(y))) for x, y in zip(xs, ys) if y is not None and y != 0 and math.isfinite(y)]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else float("nan")
