#!/usr/bin/env bash
# The range of contact angles the corrected model reaches (issue 8's extreme-angle misses):
# the relax60 half drop (R = 0.25, symmetry at x = 0, no-slip wall, mu 0.15) switched to
# theta_D = 15 ... 175 degrees, one run per angle at DX (default 0.5/30). Angles below 60 use
# the wide domain of config/scenes/hard/theta15.yaml (1.0 x 0.4, t = 8), the others that of
# theta175.yaml (0.5 x 0.5, t = 4.4). One thread per run, JOBS runs at a time: about 2 minutes
# on 2 cores at 0.5/30 (about 8 at 0.5/45). Then bench/angle_range.py prints the table for
# bench/RESULTS.md: the circle-fit angle and D/D0 (means over the last 20%) against the exact
# cap, and the wall-parallel force per unit length that angle balances (alpha cos theta).
# A third argument is one more scene override, e.g. wetting.closure=line_force (its own folder);
# ANGLES="15 30" picks the angles (default 10 15 20 30 45 60 90 120 135 150 160 165 170).
#   bash bench/angle_range.sh [JOBS] [DX] [KEY=VALUE]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
DX=${2:-0.5/30}
EXTRA=${3:-}
ANGLES=(${ANGLES:-10 15 20 30 45 60 90 120 135 150 160 165 170})
OUT=bench/out/angle_range/${DX//\//_}${EXTRA:+_${EXTRA//[^A-Za-z0-9]/_}}
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
run_angle() {
  local theta=$1 scene=config/scenes/hard/theta175.yaml
  (( theta < 60 )) && scene=config/scenes/hard/theta15.yaml
  LD_LIBRARY_PATH=$BIN "$BIN/droplet_sph_run" "$scene" --out "$OUT/theta$theta" --threads 1 \
    --set resolution.dx="$DX" --set wetting.theta_deg="$theta" ${EXTRA:+--set "$EXTRA"} > "$OUT/theta$theta.log" 2>&1 \
    || echo "theta $theta: exit $? (see $OUT/theta$theta.log)"
}
export -f run_angle; export OUT BIN DX EXTRA
printf '%s\n' "${ANGLES[@]}" | xargs -P "$JOBS" -I{} bash -c 'run_angle {}'
/usr/bin/python3 bench/angle_range.py "$OUT" "${ANGLES[@]}"
