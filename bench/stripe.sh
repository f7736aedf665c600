#!/usr/bin/env bash
# A drop pinned by a hydrophilic stripe: config/scenes/stripe.yaml (a
# 30-degree stripe of width w = 0.6 on a 110-degree slab, the relax60 drop starting as a
# 90-degree cap inside it) at DX (default 0.5/30) to t = 10. Gibbs' criterion: a line on an
# edge holds any angle between 30 and 110, so the drop takes the cap of its own area on the
# base w; the table compares the fit angle and the base with that cap. One thread.
#   bash bench/stripe.sh [DX]
set -euo pipefail
cd "$(dirname "$0")/.."
DX=${1:-0.5/30}
OUT=bench/out/stripe/${DX//\//_}
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
echo "stripe config/scenes/stripe.yaml" | bash bench/study_sweep.sh "$BIN" "$OUT" 1 --cases - --set resolution.dx="$DX" \
  || echo "stripe: the run did not finish (see $OUT/stripe.log)"
/usr/bin/python3 - "$OUT" <<'PY'
import sys, math, h5py, numpy as np
out = sys.argv[1]
f = h5py.File(f"{out}/stripe/run.h5", "r")
ts = f["timeseries"]
t = ts["time"][:]
last = t > 0.8 * t[-1]
area = ts["mass_liquid"][0]  # rho0 = 1: the liquid area
w = 0.6
# The cap on base w: A = (w/2)^2 (theta - sin theta cos theta) / sin^2 theta, solved by bisection.
g = lambda th: (w / 2) ** 2 * (th - math.sin(th) * math.cos(th)) / math.sin(th) ** 2 - area
lo, hi = math.radians(1), math.radians(179)
for _ in range(100):
    mid = 0.5 * (lo + hi)
    lo, hi = (mid, hi) if g(mid) < 0 else (lo, mid)
exact = math.degrees(lo)
fit = np.nanmean(ts["contact_angle_fit_deg"][last])
base = 0.5 * np.nanmean(ts["spread_factor"][last])  # D/D0 x D0 = D, D0 = 0.5
print(f"| stripe w | liquid area | pinned cap angle (exact) | angle fit | error | base D (exact) | error |")
print(f"|---|---|---|---|---|---|---|")
print(f"| {w} | {area:.5f} | {exact:.2f} | {fit:.2f} | {fit - exact:+.2f} | {base:.4f} ({w}) | {100 * (base / w - 1):+.1f}% |")
PY
