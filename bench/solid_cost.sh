#!/usr/bin/env bash
# The cost of a solid body: config/scenes/tilted_wall.yaml (the drop on a flat solid
# slab) against tilted_wall_floor.yaml (the same drop on the domain floor, no body), both at
# 0.5/30 for sim time 0.4 (about 1,950 steps) with THREADS threads (default 2), alternating,
# REPEAT times each (default 3); prints each run's steps, wall time, time per step and
# particle-steps/s (summary.json) and the ratio of the medians. Run it on an idle machine.
#   bash bench/solid_cost.sh
set -euo pipefail
cd "$(dirname "$0")/.."
THREADS=${THREADS:-2}
REPEAT=${REPEAT:-3}
OUT=bench/out/solid_cost
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh solid_cost)
for k in $(seq "$REPEAT"); do
  for scene in tilted_wall_floor tilted_wall; do
    set=()
    [[ $scene == tilted_wall ]] && set=(--set bodies.0.rotate_deg=0)
    LD_LIBRARY_PATH=$BIN "$BIN/droplet_sph_run" config/scenes/$scene.yaml --out "$OUT/${scene}_$k" --threads "$THREADS" \
      --end-time 0.4 --set output.frames=false ${set[@]+"${set[@]}"} > "$OUT/${scene}_$k.log" 2>&1
  done
done
/usr/bin/python3 - "$OUT" "$REPEAT" <<'PY'
import json, sys, statistics
out, repeat = sys.argv[1], int(sys.argv[2])
med = {}
print("| scene | run | steps | particles | wall s | ms / step | particle-steps / s |")
print("|---|---|---|---|---|---|---|")
for scene in ["tilted_wall_floor", "tilted_wall"]:
    per = []
    for k in range(1, repeat + 1):
        s = json.load(open(f"{out}/{scene}_{k}/summary.json"))
        ms = 1000 * s["wall_time_s"] / s["steps"]
        per.append(ms)
        print(f"| {scene} | {k} | {s['steps']} | {s.get('particles', '')} | {s['wall_time_s']:.1f} | {ms:.2f} | {s['particle_steps_per_s']:.3g} |")
    med[scene] = statistics.median(per)
print(f"\nmedian ms / step: floor {med['tilted_wall_floor']:.2f}, solid slab {med['tilted_wall']:.2f}, "
      f"ratio {med['tilted_wall'] / med['tilted_wall_floor']:.3f}")
PY
