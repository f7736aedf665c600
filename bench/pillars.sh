#!/usr/bin/env bash
# Cassie or Wenzel on micro-pillars: config/scenes/pillars.yaml (pillars of
# height 0.1 on the floor, material at 120 degrees, a 0.4 x 0.45 block of liquid on their
# tops, no gravity) at solid fractions f = 1/3 (width 0.05, gap 0.1), 1/2 (0.05, 0.05) and
# 2/3 (0.1, 0.05), DX (default 0.5/30), to t = END (default 6). One thread per run, JOBS at a
# time (bench/sweep.py). Then, from the last three frames: the apparent angle (a circle fitted
# to the liquid-gas interface above the pillars' tops, against the plane of the tops), the
# Cassie-Baxter angle cos theta* = f (cos theta + 1) - 1, and the liquid below the tops (in
# the gaps: a Cassie drop leaves them to the gas, a Wenzel drop fills them).
# WIDE=1: a drop over 10+ periods instead (domain 2.6 x 1.8, pillars from 0.1 to 2.5, a 1.4 x
# 1.2 block: the Cassie cap of that area spans ~1.0); CASES picks the fractions (default all).
#   bash bench/pillars.sh [JOBS] [DX]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
DX=${2:-0.5/30}
END=${END:-6}
WIDE=${WIDE:-0}
CASES=(${CASES:-f0.33 f0.50 f0.67})
OUT=bench/out/pillars/${DX//\//_}_t$END$([[ $WIDE == 1 ]] && echo _wide)
EXTRA=()
[[ $WIDE == 1 ]] && EXTRA=(--set domain.xmax=2.6 --set domain.ymax=1.8 --set bodies.0.to=2.5 \
  --set "bodies.1.min=[0.6, 0.1]" --set "bodies.1.max=[2.0, 1.3]")
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
declare -A GEOMETRY=([f0.33]="bodies.0.width=0.05 bodies.0.gap=0.1" [f0.50]="bodies.0.width=0.05 bodies.0.gap=0.05"
                     [f0.67]="bodies.0.width=0.1 bodies.0.gap=0.05")
for c in "${CASES[@]}"; do echo "$c config/scenes/pillars.yaml ${GEOMETRY[$c]}"; done \
  | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - --set resolution.dx="$DX" --set time.end="$END" "${EXTRA[@]}" \
  || echo "pillars: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 - "$OUT" "${CASES[@]}" <<'PY'
import math, sys, h5py, numpy as np
from scipy.spatial import cKDTree
out, cases = sys.argv[1], sys.argv[2:]
top, theta = 0.1, math.radians(120)
period = {"f0.33": 0.15, "f0.50": 0.1, "f0.67": 0.15}
print("| f | Cassie-Baxter theta* | apparent angle | error | base (periods) | liquid below the tops (particles) | state |")
print("|---|---|---|---|---|---|---|")
for name, f in [(c, {"f0.33": 1 / 3, "f0.50": 0.5, "f0.67": 2 / 3}[c]) for c in cases]:
    h = h5py.File(f"{out}/{name}/run.h5", "r")
    frames = sorted(h["frames"].keys(), key=int)[-3:]
    angles, below = [], []
    for k in frames:
        g = h["frames"][k]
        x, y, ph = g["x"][:], g["y"][:], g["phase"][:]
        dx = h.attrs["scene"].split("dx: ")[1].split(",")[0]
        dx = eval(dx) if "/" in dx else float(dx)
        liq, gas = np.where(ph == 0)[0], np.where(ph == 1)[0]
        tree = cKDTree(np.c_[x[gas], y[gas]])
        pts = [((x[i] + x[gas[j]]) / 2, (y[i] + y[gas[j]]) / 2)
               for i in liq for j in tree.query_ball_point([x[i], y[i]], 1.5 * dx)]
        pts = np.array([p for p in pts if p[1] > top + 4.5 * dx])  # above the tops' wall band
        A = np.c_[2 * pts[:, 0], 2 * pts[:, 1], np.ones(len(pts))]
        cx, cy, c = np.linalg.lstsq(A, (pts ** 2).sum(1), rcond=None)[0]
        R = math.sqrt(c + cx * cx + cy * cy)
        angles.append(math.degrees(math.acos(max(-1, min(1, -(cy - top) / R)))))
        below.append(int((y[liq] < top - 0.5 * dx).sum()))
        base = x[liq][(y[liq] > top) & (y[liq] < top + 2 * dx)]
        span = (base.max() - base.min()) / period[name] if len(base) else 0.0
    star = math.degrees(math.acos(f * (math.cos(theta) + 1) - 1))
    a = float(np.mean(angles))
    state = "Cassie" if max(below) == 0 else "Wenzel (liquid in the gaps)"
    print(f"| {f:.2f} | {star:.1f} | {a:.1f} | {a - star:+.1f} | {span:.1f} | {below} | {state} |")
PY
