"""One figure of every convergence reference: |error| against dx / R on log-log axes, one panel
per reference (bench/convergence_table.csv), each curve with its observed order - the
least-squares slope of log |error| on log dx over the resolutions after the first - in the
legend, and a marker where the error changes sign (no order is claimed across one).
    /usr/bin/python3 bench/convergence_figure.py [CSV] [PNG]   (default: doc/convergence.png)
"""
import csv
import sys
from collections import OrderedDict

from observed_order import slope


def order_text(tail, note):
    """The observed order over `tail` (the resolutions after the first), or why none is read."""
    if len(tail) < 2:
        return "no order (one point)"
    if len({e > 0 for _, e in tail}) > 1:
        return "no order (a sign change)"
    k = slope([x for x, _ in tail], [e for _, e in tail])
    if k <= 0:
        return "no order: it grows (slope %.2f)" % k
    return "no order claimed (%s; slope %.2f)" % (note, k) if note else "order %.2f" % k


def load(path):
    refs = OrderedDict()
    with open(path) as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            refs.setdefault(row["reference"], OrderedDict()).setdefault(
                (row["quantity"], row["unit"], row["note"]), []).append((float(row["dx_over_R"]), float(row["error"])))
    return refs


def main(path, png):
    refs = load(path)
    for ref, curves in refs.items():
        for (q, unit, note), pts in curves.items():
            pts.sort(reverse=True)  # coarse to fine
            tail = pts[1:]
            print("%-12s %-24s %s, finest %+.2f %s" % (ref, q, order_text(tail, note), pts[-1][1], unit))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(refs)
    cols = min(3, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax, (ref, curves) in zip(axes.flat, refs.items()):
        for (q, unit, note), pts in curves.items():
            xs, es = [x for x, _ in pts], [e for _, e in pts]
            label = "%s (%s): %s" % (q, unit, order_text(pts[1:], note))
            line, = ax.loglog(xs, [abs(e) for e in es], "o-", label=label)
            for x, e in pts:
                if e < 0:
                    ax.plot([x], [abs(e)], "v", color=line.get_color(), ms=9, mfc="none")
        ax.set_title(ref)
        ax.set_xlabel("dx / R")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes[0][0].set_ylabel("|error| (open triangles: negative)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote", png)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "bench/convergence_table.csv",
         sys.argv[2] if len(sys.argv) > 2 else "doc/convergence.png")
