#!/usr/bin/env bash
# Reproduces the paper's wetting comparisons (not run in CI):
#   sessile90 and relax60 with the three_phase and corrected models, no-slip and free-slip
#   bottom walls, at one resolution (default 0.5/65), then plots and a table from run.h5.
#   bash bench/wetting_compare.sh [DX] [JOBS]
# Each run uses one thread; JOBS runs go at once (default: the number of cores).
set -euo pipefail
cd "$(dirname "$0")/.."
DX=${1:-0.5/65}
JOBS=${2:-$(nproc)}
RUN=devel/lib/droplet_sph/droplet_sph_run
[[ -x $RUN ]] || bash scripts/build.sh
OUT=bench/out/wetting_${DX//\//_}
mkdir -p "$OUT"
cases=()
for model in corrected three_phase; do
  for wall in no_slip free_slip; do
    cases+=("relax60 $model $wall")
  done
  cases+=("sessile90 $model no_slip")
done
run_case() {
  local scene=$1 model=$2 wall=$3
  local dir=$OUT/${scene}_${model}_${wall}
  /usr/bin/time -f "%e" -o "$dir.time" "$RUN" "config/scenes/$scene.yaml" --out "$dir" --threads 1 \
    --set resolution.dx="$DX" --set wetting.model="$model" --set boundaries.bottom="$wall" \
    --set output.frame_interval=0.25 > "$dir.log" 2>&1 || echo "FAILED: $dir (see $dir.log)"
}
export -f run_case; export RUN OUT DX
printf '%s\n' "${cases[@]}" | xargs -P "$JOBS" -I{} bash -c 'run_case {}'
/usr/bin/python3 bench/wetting_plots.py "$OUT"
