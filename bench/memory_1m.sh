#!/usr/bin/env bash
# Memory: a one-million-particle two-phase box (laplace.yaml at dx = 1/1000:
# 1000 x 1000 fluid particles, periodic, surface tension on) stepped STEPS times (default 20)
# on all cores; prints the peak memory of the process, the bytes per particle and the time
# per step (the solver phases of summary.json's time_split_s), from summary.json.
#   bash bench/memory_1m.sh [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
STEPS=${1:-20}
[[ -x devel/lib/droplet_sph/droplet_sph_run ]] || bash scripts/build.sh
OUT=bench/out/memory_1m
# laplace.yaml's dt at this resolution is the capillary limit: ~8e-6 (h = 1.3e-3).
devel/lib/droplet_sph/droplet_sph_run config/scenes/laplace.yaml --out "$OUT" \
  --set resolution.dx=1/1000 --set time.dt=1e-6 --set time.end="$STEPS"e-6 --set output.interval="$STEPS"e-6 \
  --set output.frames=false > "$OUT.log" 2>&1
/usr/bin/python3 - "$OUT/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
n = s["particles"] + s["wall_particles"]
rss = s["peak_rss_mib"] * 2**20
step = sum(v for k, v in s["time_split_s"].items() if k != "diagnostics_output") / max(s["steps"], 1)
print("particles %d (fluid %d), steps %d, peak RSS %.0f MiB = %.0f bytes per particle; %.3f s per step "
      "(solver phases; set-up excluded) = %.2e particle-steps/s; whole run %.1f s"
      % (n, s["particles"], s["steps"], s["peak_rss_mib"], rss / n, step, s["particles"] / step, s["wall_time_s"]))
PY
