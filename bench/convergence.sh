#!/usr/bin/env bash
# Convergence study (issue 4; paper figs. 16-19; not run in CI): relax60 with the corrected
# model on a no-slip wall at dx = 0.5/45, 0.5/65, 0.5/85, 0.5/105 (or the resolutions
# given), one thread per run, JOBS runs at a time. Prints final angle, D/D0 and wall shear
# against dx, and bench/convergence.png. About 2, 8, 15 and 35 minutes per run on this
# machine's cores (one core each).
#   bash bench/convergence.sh [JOBS] [N ...]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
shift || true
NS=("$@")
(( ${#NS[@]} )) || NS=(45 65 85 105)
RUN=devel/lib/droplet_sph/droplet_sph_run
[[ -x $RUN ]] || bash scripts/build.sh
OUT=bench/out/convergence
mkdir -p "$OUT"
printf '%s\n' "${NS[@]}" | xargs -P "$JOBS" -I{} bash -c \
  "$RUN config/scenes/relax60.yaml --out $OUT/n{} --threads 1 --set resolution.dx=0.5/{} --set output.frame_interval=1.0 > $OUT/n{}.log 2>&1 || echo 'FAILED: n{}'"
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
