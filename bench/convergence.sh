#!/usr/bin/env bash
# Convergence study (issue 4; paper figs. 16-19; not run in CI): relax60 with the corrected
# model on a no-slip wall at dx = 0.5/45, 0.5/65, 0.5/85, 0.5/105 (or the resolutions
# given), one thread per run, JOBS runs at a time. Prints final angle, D/D0 and wall shear
# against dx, and bench/convergence.png. About 2, 8, 15 and 35 minutes per run on this
# machine's cores (one core each).
# SET="key=value ..." adds scene overrides (its own folder); BACKGROUND=scaled sets both
# phases' background pressure to max(100, 1.5 alpha / h) at each resolution (alpha = 1,
# h = dx; see bench/RESULTS.md, the oscillating rod).
#   bash bench/convergence.sh [JOBS] [N ...]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
shift || true
NS=("$@")
(( ${#NS[@]} )) || NS=(45 65 85 105)
TAG="${SET:-}${BACKGROUND:+ bg$BACKGROUND}"
OUT=bench/out/convergence${TAG:+_${TAG//[^A-Za-z0-9]/_}}
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
run_n() {
  local n=$1 sets=(--set resolution.dx=0.5/$1 --set output.frame_interval=1.0)
  for kv in ${SET:-}; do sets+=(--set "$kv"); done
  if [[ ${BACKGROUND:-} == scaled ]]; then
    local pb
    pb=$(bash bench/scaled_background.sh "$n")
    sets+=(--set phases.liquid.background=$pb --set phases.gas.background=$pb)
  fi
  LD_LIBRARY_PATH=$BIN "$BIN/droplet_sph_run" config/scenes/relax60.yaml --out "$OUT/n$n" --threads 1 "${sets[@]}" \
    > "$OUT/n$n.log" 2>&1 || echo "FAILED: n$n"
}
export -f run_n; export OUT BIN SET BACKGROUND
printf '%s\n' "${NS[@]}" | xargs -P "$JOBS" -I{} bash -c 'run_n {}' 
/usr/bin/python3 bench/convergence_plots.py "$OUT" "${NS[@]}"
/usr/bin/python3 - "$OUT" "${NS[@]}" <<'PY'
import json, os, sys
out, ns = sys.argv[1], sys.argv[2:]
print("| dx | particles | final fit angle | local angle | D/D0 | D/D0 exact | max wall shear (end) | peak wall shear | wall time s |")
print("|---|---|---|---|---|---|---|---|---|")
for n in ns:
    p = os.path.join(out, "n" + n, "summary.json")
    if not os.path.exists(p):
        print("| 0.5/%s | missing | | | | | | | |" % n)
        continue
    s = json.load(open(p))
    print("| 0.5/%s | %d | %.2f | %.2f | %.4f | %.4f | %.3g | %.3g | %.0f |" % (
        n, s["particles"], s["contact_angle_fit_deg"], s["contact_angle_local_deg"], s["spread_factor"],
        s["spread_factor_exact"], s["max_wall_shear"], s["peak_wall_shear"], s["wall_time_s"]))
PY
