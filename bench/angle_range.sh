#!/usr/bin/env bash
# The range of contact angles the corrected model reaches: the relax60 drop's area
# (R0 = 0.25, D0 = 0.5, symmetry at x = 0, no-slip wall, mu 0.15) at theta_D = 10 ... 170,
# one run per angle at DX (default 0.5/30). Angles below 60 start from a cap 15 degrees above
# the target on the wide domain of config/scenes/hard/cap_small_angle.yaml (1.0 x 0.4, t = 12:
# a small-angle wedge creeps), the others from the 90-degree half disc of theta175.yaml
# (0.5 x 0.5), run to t = 10. One thread per run, JOBS runs at a time (bench/sweep.py): about
# 6 minutes on 2 cores at 0.5/30 (about 20 at 0.5/45). Then bench/angle_range.py prints the
# table for bench/RESULTS.md: the circle-fit angle and D/D0 (means over the last 20%) against
# the exact cap, and the wall-parallel force per unit length that angle balances (alpha cos theta).
# A third argument is one more scene override, e.g. wetting.closure=line_force (its own folder);
# ANGLES="15 30" picks the angles (default 10 15 20 30 45 60 90 120 135 150 160 165 170).
# BACKGROUND=scaled sets both phases' background pressure to max(100, 1.5 alpha / h) for
# DX = 0.5/N (bench/scaled_background.sh; the scenes' 100 is below alpha / h from 0.5/50 on;
# its own folder, ..._bgscaled). START=exact starts every angle from its own exact cap instead
# (held, not relaxed: does the closure keep the equilibrium?), below 60 on cap_small_angle.yaml,
# from 60 on config/scenes/hard/cap_large_angle.yaml (0.5 x 0.5, t = 10); folder ..._exact.
#   bash bench/angle_range.sh [JOBS] [DX] [KEY=VALUE]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
DX=${2:-0.5/30}
EXTRA=${3:-}
ANGLES=(${ANGLES:-10 15 20 30 45 60 90 120 135 150 160 165 170})
OUT=bench/out/angle_range/${DX//\//_}${EXTRA:+_${EXTRA//[^A-Za-z0-9]/_}}${BACKGROUND:+_bg$BACKGROUND}${START:+_$START}
[[ -z ${START:-} || ${START} == exact ]] || { echo "angle_range: START is exact or unset, not $START" >&2; exit 2; }
BG=()
if [[ ${BACKGROUND:-} == scaled ]]; then
  [[ $DX =~ ^0\.5/([0-9]+)$ ]] || { echo "angle_range: BACKGROUND=scaled needs DX = 0.5/N, not $DX" >&2; exit 2; }
  pb=$(bash bench/scaled_background.sh "${BASH_REMATCH[1]}")
  BG=(--set phases.liquid.background="$pb" --set phases.gas.background="$pb")
fi
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
# One bench/sweep.py call per scene (Dask LocalCluster of JOBS one-thread workers); RESUME=1
# keeps the runs a cut sweep finished, else every angle runs again.
low=() high=()
for theta in "${ANGLES[@]}"; do (( theta < 60 )) && low+=("$theta") || high+=("$theta"); done
sweep() {  # SCENE GRID [SET]
  local scene=$1 grid=$2 set=${3:-}
  bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --scene "$scene" --name 'theta{wetting.theta_deg}' --grid "$grid" \
    ${set:+--set "$set"} --set resolution.dx="$DX" ${EXTRA:+--set "$EXTRA"} ${BG[@]+"${BG[@]}"} \
    || echo "angle_range: some runs did not finish (see $OUT/theta*.log)"
}
join() { local IFS=,; echo "$*"; }
capped=()
start=15; [[ ${START:-} == exact ]] && start=0  # the cap's angle above theta_D
for theta in ${low[@]+"${low[@]}"}; do capped+=("$theta:$((theta + start))"); done
(( ${#low[@]} )) && sweep config/scenes/hard/cap_small_angle.yaml "wetting.theta_deg:bodies.0.theta_deg=$(join "${capped[@]}")"
if [[ ${START:-} == exact ]]; then
  held=()
  for theta in ${high[@]+"${high[@]}"}; do held+=("$theta:$theta"); done
  (( ${#high[@]} )) && sweep config/scenes/hard/cap_large_angle.yaml "wetting.theta_deg:bodies.0.theta_deg=$(join "${held[@]}")"
else
  (( ${#high[@]} )) && sweep config/scenes/hard/theta175.yaml "wetting.theta_deg=$(join "${high[@]}")" time.end=10
fi
/usr/bin/python3 bench/angle_range.py "$OUT" "${ANGLES[@]}"
