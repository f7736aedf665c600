#!/usr/bin/env bash
# Two phases against the free-surface liquid (gas: none), case by case: the
# same scene with and without the gas's particles, one thread per run, JOBS at a time
# (bench/sweep.py; RESUME=1 keeps the runs a cut study finished). Cases: the Laplace drop,
# the oscillating rod (its period against the inviscid theory of each: with the outer fluid
# or without), relax60 with eq. 12 at 0.5/30 and with the line force at ANGLES (default
# 30 60 90 120 150; to END, default 6), and with IMPACTS=1 the water and glycerin impacts
# (two phases take 15-20 minutes each). Then the table: each case's error against its exact
# reference and its wall time in both modes, and the free surface's speed-up.
#   bash bench/free_surface.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
END=${END:-6}
ANGLES=(${ANGLES:-30 60 90 120 150})
OUT=bench/out/free_surface
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh free_surface)
{
  for gas in particles none; do
    echo "laplace_$gas config/scenes/laplace.yaml gas=$gas time.end=1.0"
    echo "rod_$gas config/scenes/rod.yaml gas=$gas"
    echo "relax60_$gas config/scenes/relax60.yaml gas=$gas resolution.dx=0.5/30"
    for a in "${ANGLES[@]}"; do
      echo "lf${a}_$gas config/scenes/relax60.yaml gas=$gas resolution.dx=0.5/30 wetting.closure=line_force wetting.theta_deg=$a time.end=$END"
    done
    if [[ ${IMPACTS:-0} == 1 ]]; then
      echo "water_$gas config/scenes/impact_water.yaml gas=$gas"
      echo "glycerin_$gas config/scenes/impact_glycerin.yaml gas=$gas"
    fi
  done
} | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - || echo "free_surface: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 - "$OUT" "${ANGLES[@]}" <<'PY'
import json, os, sys
out, angles = sys.argv[1], sys.argv[2:]
def load(name):
    p = f"{out}/{name}/summary.json"
    return json.load(open(p)) if os.path.exists(p) else None
def num(x, f="{:.4g}"):
    return "-" if x is None else f.format(x)
rows = [("laplace", "pressure jump", lambda s: s.get("pressure_jump"), lambda s: s.get("pressure_jump_exact"), "rel"),
        ("rod", "period (irrotational theory of each)", lambda s: s.get("period"), lambda s: s.get("period_irrotational_theory"), "rel"),
        ("rod", "damping rate (theory of each)", lambda s: s.get("damping_rate"), lambda s: s.get("damping_rate_irrotational_theory"), "rel"),
        ("relax60", "base angle (eq. 12)", lambda s: s.get("contact_angle_base_deg"), lambda s: 60.0, "abs"),
        ("relax60", "D/D0 (eq. 12)", lambda s: s.get("spread_factor"), lambda s: s.get("spread_factor_exact"), "rel")]
for a in angles:
    rows.append((f"lf{a}", f"line force {a}: base angle", lambda s: s.get("contact_angle_base_deg"), lambda s, a=a: float(a), "abs"))
    rows.append((f"lf{a}", f"line force {a}: D/D0", lambda s: s.get("spread_factor"), lambda s: s.get("spread_factor_exact"), "rel"))
for c in ("water", "glycerin"):
    rows.append((c, f"{c} impact: max D/D0 (eq. 15 thin-thick)", lambda s: s.get("max_spread_factor"),
                 lambda s: None, "none"))
print("| case | quantity | two phases (error) | free surface (error) | wall s: two phases / free surface | speed-up |")
print("|---|---|---|---|---|---|")
for case, what, value, exact, kind in rows:
    t, f = load(f"{case}_particles"), load(f"{case}_none")
    if t is None and f is None:
        continue
    cells = []
    for s in (t, f):
        if s is None:
            cells.append("not run"); continue
        v, e = value(s), exact(s)
        status = "" if s.get("status") == "finished" else f" ({s.get('status')} at t = {s.get('sim_time', 0):.3g})"
        if v is None:
            cells.append("-" + status); continue
        if kind == "rel" and e:
            cells.append(f"{v:.4g} ({100 * (v / e - 1):+.1f}% of {e:.4g}){status}")
        elif kind == "abs":
            cells.append(f"{v:.2f} ({v - e:+.2f}){status}")
        else:
            band = f"{s.get('max_spread_factor_eq15_thin_film', 0):.3f}-{s.get('max_spread_factor_eq15_thick_film', 0):.3f}"
            cells.append(f"{v:.3f} (eq. 15: {band}){status}")
    wt = [s.get("wall_time_s") if s else None for s in (t, f)]
    speed = f"{wt[0] / wt[1]:.1f}x" if all(wt) else "-"
    print(f"| {case} | {what} | {cells[0]} | {cells[1]} | {num(wt[0], '{:.1f}')} / {num(wt[1], '{:.1f}')} | {speed} |")
PY
