#!/usr/bin/env bash
# The oscillating rod (paper 4.1) against viscosity and resolution: the
# quarter drop of config/scenes/rod.yaml at mu = MUS (both phases; default 0.05 0.02 0.01)
# and N = NS particles per 0.5 (default 30 60 120), plus the same drop modelled whole in the
# 1 x 1 box at N = 30 (FULL=0 skips it). One thread per run, JOBS at a time (bench/sweep.py;
# RESUME=1 keeps the runs a cut sweep finished); the time step
# follows the capillary limit (the scene's dt 1e-4 is used only where it is stable). About
# 25 minutes on 2 cores. bench/rod_study.py prints the table for bench/RESULTS.md: period and
# damping rate (from the liquid's quadrupole moment) against the viscous theory.
# BACKGROUND=scaled raises both phases' background pressure to max(100, 1.5 alpha / h) at each
# resolution (alpha = 1, h = dx), above the surface stress alpha |gradC| ~ alpha / h (its own
# folder, rod_study_bgscaled).
#   bash bench/rod_study.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
MUS=(${MUS:-0.05 0.02 0.01})
NS=(${NS:-30 60 120})
OUT=bench/out/rod_study${BACKGROUND:+_bg$BACKGROUND}
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
background() {  # the override for N particles per 0.5
  [[ ${BACKGROUND:-} == scaled ]] || return 0
  local pb
  pb=$(bash bench/scaled_background.sh "$1")
  echo "phases.liquid.background=$pb phases.gas.background=$pb"
}
{
  for n in $(printf '%s\n' "${NS[@]}" | sort -nr); do for mu in "${MUS[@]}"; do  # longest first
    echo "mu${mu}_n$n config/scenes/rod.yaml phases.liquid.mu=$mu phases.gas.mu=$mu resolution.dx=0.5/$n $(background "$n")"
  done; done
  if [[ ${FULL:-1} == 1 ]]; then for mu in "${MUS[@]}"; do
    echo "full_mu${mu}_n30 config/scenes/rod.yaml phases.liquid.mu=$mu phases.gas.mu=$mu domain.xmax=1 domain.ymax=1" \
      "$(background 30) boundaries.left=no_slip boundaries.bottom=no_slip" \
      "'bodies=[{shape: circle, phase: liquid, center: [0.5, 0.5], radius: 0.1875}]'" \
      "'velocity_field.center=[0.5, 0.5]'"
  done; fi
} | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - --set output.frame_interval=0.5 \
  || echo "rod_study: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 bench/rod_study.py "$OUT"
