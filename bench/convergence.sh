#!/usr/bin/env bash
# Convergence study (paper figs. 16-19; not run in CI): relax60 with the corrected
# model on a no-slip wall at dx = 0.5/45, 0.5/65, 0.5/85, 0.5/105 (or the resolutions
# given), one thread per run, JOBS runs at a time (bench/sweep.py; RESUME=1 keeps the runs a
# cut sweep finished). Prints final angle, D/D0 and wall shear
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
for n in $(printf '%s\n' "${NS[@]}" | sort -nr); do  # longest first
  bg=""
  if [[ ${BACKGROUND:-} == scaled ]]; then
    pb=$(bash bench/scaled_background.sh "$n")
    bg="phases.liquid.background=$pb phases.gas.background=$pb"
  fi
  echo "n$n config/scenes/relax60.yaml resolution.dx=0.5/$n output.frame_interval=1.0 ${SET:-} $bg"
done | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - || echo "convergence: some runs did not finish (see $OUT/n*.log)"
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
