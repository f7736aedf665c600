#!/usr/bin/env bash
# Sliding onset of a 2D drop on an inclined wall with contact-angle hysteresis (method.md 7):
# config/scenes/incline.yaml (full drop, theta_r 80, theta_a 110, line-force closure, closed
# box) with gravity g0 = 11.66 tilted by beta, one run per beta at DX (default the scene's
# 0.5/30). The exact onset in 2D: (rho_l - rho_g) g0 A sin(beta_c) = alpha (cos theta_r -
# cos theta_a), beta_c = 30.0 degrees here. bench/incline.py prints, per beta, the liquid's
# centre-of-mass speed along the wall over the last third of the run. One thread per run,
# JOBS at a time (bench/sweep.py; RESUME=1 keeps the runs a cut sweep finished); about 3
# minutes of one core per run at 0.5/30.
# END=T runs to sim time T instead of the scene's t = 3 (its own folder).
#   bash bench/incline.sh [JOBS] [DX]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
DX=${2:-0.5/30}
BETAS=(${BETAS:-10 20 25 30 35 40 50})
END=${END:-}
OUT=bench/out/incline/${DX//\//_}${END:+_t$END}
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
for beta in "${BETAS[@]}"; do
  /usr/bin/python3 -c "import math; b = math.radians($beta)
print(\"beta$beta config/scenes/incline.yaml 'gravity=[%.6f, %.6f]'\" % (11.66 * math.sin(b), -11.66 * math.cos(b)))"
done | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - --set resolution.dx="$DX" ${END:+--set time.end=$END} \
  || echo "incline: some runs did not finish (see $OUT/beta*.log)"
/usr/bin/python3 bench/incline.py "$OUT" "${BETAS[@]}"
