#!/usr/bin/env bash
# A drop on a tilted solid plate equals the same drop on the domain floor:
# config/scenes/tilted_wall.yaml at rotate_deg 0, 30 and 45 and config/scenes/tilted_wall_floor.yaml,
# relaxing from 90 to theta_D = 60 (line-force closure, no gravity) at DX (default 0.5/30) to
# sim time END (default 10). One thread per run, JOBS at a time (bench/sweep.py; RESUME=1
# keeps the runs a cut sweep finished). Then the table: fit angle and D/D0 (means over the
# last 20%) of each against the floor's and the exact cap's. About 4 minutes of one core per
# run at 0.5/30 to t = 10.
#   bash bench/tilted_wall.sh [JOBS] [DX]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
DX=${2:-0.5/30}
END=${END:-10}
OUT=bench/out/tilted_wall/${DX//\//_}_t$END
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
{
  echo "floor config/scenes/tilted_wall_floor.yaml"
  for beta in 0 30 45; do echo "tilt$beta config/scenes/tilted_wall.yaml bodies.0.rotate_deg=$beta"; done
} | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - --set resolution.dx="$DX" --set time.end="$END" \
  || echo "tilted_wall: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 - "$OUT" <<'PY'
import sys, h5py, numpy as np
out = sys.argv[1]
def means(name):
    ts = h5py.File(f"{out}/{name}/run.h5", "r")["timeseries"]
    t = ts["time"][:]
    last = t > 0.8 * t[-1]
    return np.nanmean(ts["contact_angle_fit_deg"][last]), np.nanmean(ts["spread_factor"][last])
import json
ref = means("floor")
print("| case | angle fit | vs floor | D/D0 | vs floor | D/D0 exact | wall s |")
print("|---|---|---|---|---|---|---|")
for name in ["floor", "tilt0", "tilt30", "tilt45"]:
    a, d = means(name)
    s = json.load(open(f"{out}/{name}/summary.json"))
    print(f"| {name} | {a:.2f} | {a - ref[0]:+.2f} | {d:.4f} | {100 * (d / ref[1] - 1):+.2f}% | "
          f"{s.get('spread_factor_exact', float('nan')):.4f} | {s.get('wall_time_s', float('nan')):.0f} |")
PY
