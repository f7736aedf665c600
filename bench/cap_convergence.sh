#!/usr/bin/env bash
# Static caps against resolution, approached from both sides (config/scenes/cap_static.yaml):
# at each resolution 0.5/N a cap started OFFSET degrees below and one started OFFSET above
# THETA relaxes to theta_D = THETA and runs to rest (the scene's time.rest: over 4 units of
# time the liquid's kinetic energy averages below 5e-9 and D/D0 drifts by less than 0.1%; at
# most t = 40). Against the exact cap of each run's own
# lattice area: the circle-fit angle, the base angle (the exact shape's angle for the measured
# base) and D/D0. Two rests where the exact answer has one are the line's pinning; their mean
# and half-difference are printed with the least-squares slope of log |error| on log dx
# (bench/cap_convergence.py), and OUT/convergence.png plots them.
#   bash bench/cap_convergence.sh [JOBS] [THETA] [N ...]
# Below 2 OFFSET the lower start is THETA / 2 (a cap needs an angle above zero).
# Environment: OFFSET (15), YMAX (the domain's height, 0.5), KERNEL (wendland_c4) and HDX = h/dx (2.4), the scene's; BG = C sets both phases'
# background pressure to C alpha / h at each resolution (alpha = 1; 1.5, the scene's auto),
# SET="key=value ..." more overrides (folder name includes them), RESUME=1 keeps finished runs.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
THETA=${2:-60}
shift 2 || shift $#
NS=("$@")
(( ${#NS[@]} )) || NS=(20 30 45 65)
OFFSET=${OFFSET:-15}
KERNEL=${KERNEL:-wendland_c4}  # the scene's; both named in the folder so that runs never mix
HDX=${HDX:-2.4}
BG=${BG:-1.5}
YMAX=${YMAX:-0.5}
YTAG=""
if [[ $YMAX != 0.5 ]]; then YTAG="_y$YMAX"; fi
TAG="theta${THETA}_off${OFFSET}${YTAG}_${KERNEL}_h${HDX}_bg${BG}${SET:+_${SET//[^A-Za-z0-9]/_}}"
OUT=bench/out/cap_convergence/$TAG
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "cap_convergence_$TAG")
BELOW=$(/usr/bin/python3 -c "print(max($THETA - $OFFSET, $THETA / 2))")
# The domain holds the lower start's base plus a kernel support and a margin.
XMAX=$(/usr/bin/python3 - "$BELOW" <<'PY'
import math, sys
t = math.radians(float(sys.argv[1]))
R = math.sqrt(math.pi * 0.25 ** 2 / 2 / (t - math.sin(t) * math.cos(t)))
print(max(0.5, math.ceil((R * math.sin(t) + 0.15) * 10) / 10))
PY
)
for n in $(printf '%s\n' "${NS[@]}" | sort -nr); do  # longest first
  b=$(/usr/bin/python3 -c "print(round($BG * $n / 0.5 / $HDX, 6))")
  sets="resolution.dx=0.5/$n domain.xmax=$XMAX domain.ymax=$YMAX wetting.theta_deg=$THETA resolution.kernel=$KERNEL resolution.h_over_dx=$HDX"
  sets+=" phases.liquid.background=$b phases.gas.background=$b ${SET:-}"
  for side in below above; do
    start=$([[ $side == below ]] && echo "$BELOW" || /usr/bin/python3 -c "print($THETA + $OFFSET)")
    echo "n${n}_$side config/scenes/cap_static.yaml $sets bodies.0.theta_deg=$start"
  done
done | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - || echo "cap_convergence: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 bench/cap_convergence.py "$OUT" "${NS[@]}"
