"""Table of bench/rod_study.sh: the rod's mode-2 period and damping rate, read from the
liquid's quadrupole moment (summary.json `period`, `damping_rate`), against the exact linear
theory of two viscous fluids (`period_viscous_theory`, `damping_rate_theory`: Analysis.hpp
dropModeExact), the irrotational weak-damping estimate (`period_irrotational_theory`:
dropModeDamping, dampedPeriod) and the inviscid period.
    python3 bench/rod_study.py bench/out/rod_study
"""
import json
import os
import re
import sys

out = sys.argv[1]
rows = []
for name in os.listdir(out):
    m = re.fullmatch(r"(full_)?mu([0-9.]+)_n([0-9]+)", name)
    p = os.path.join(out, name, "summary.json")
    if m and os.path.exists(p):
        rows.append((m.group(1) is not None, float(m.group(2)), int(m.group(3)), json.load(open(p))))
rows.sort(key=lambda r: (r[0], -r[1], r[2]))
print("| drop | mu | N | fluid particles | dt | period | exact linear theory | period / theory - 1 | "
      "irrotational theory | period / irrotational - 1 | damping rate | theory | extrema | wall s |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for full, mu, n, s in rows:
    T, Tv, Ti = s.get("period"), s.get("period_viscous_theory"), s.get("period_irrotational_theory")
    ok = isinstance(T, (int, float)) and T > 0
    print("| %s | %g | %d | %d | %.2g | %s | %.4f | %s | %.4f | %s | %s | %.2f | %d | %.0f |" % (
        "full, 1 x 1" if full else "quarter", mu, n, s["particles"], s["last_dt"],
        "%.4f" % T if ok else "none", Tv, "%+.1f%%" % (100 * (T / Tv - 1)) if ok else "",
        Ti, "%+.1f%%" % (100 * (T / Ti - 1)) if ok else "",
        "%.2f" % s["damping_rate"] if ok else "", s["damping_rate_theory"],
        s.get("oscillation_extrema", 0), s["wall_time_s"]))
