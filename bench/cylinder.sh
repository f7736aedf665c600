#!/usr/bin/env bash
# A drop on a cylinder (issue 14 item 4): config/scenes/cylinder.yaml (a solid circle of
# radius 0.2, the relax60 drop's area as the exact 90-degree drop on its top) relaxing to
# theta_D = 60, 90 and 120 (line-force closure, no gravity) at DX (default 0.5/30) to sim time
# END (default 10). One thread per run, JOBS at a time (bench/sweep.py; RESUME=1 keeps the runs
# a cut sweep finished). Then the table against the exact shape (Analysis exactCylinderCap, the
# drop's own area): the fit angle (two circles meeting), the height above the cylinder and
# the wetted arc (D/D0 = arc / 0.5), means over the last 20%.
#   bash bench/cylinder.sh [JOBS] [DX]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
DX=${2:-0.5/30}
END=${END:-10}
ANGLES=(${ANGLES:-60 90 120})
OUT=bench/out/cylinder/${DX//\//_}_t$END
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
join() { local IFS=,; echo "$*"; }
bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --scene config/scenes/cylinder.yaml --name 'theta{wetting.theta_deg}' \
  --grid "wetting.theta_deg=$(join "${ANGLES[@]}")" --set resolution.dx="$DX" --set time.end="$END" \
  || echo "cylinder: some runs did not finish (see $OUT/theta*.log)"
/usr/bin/python3 - "$OUT" "${ANGLES[@]}" <<'PY'
import json, sys
out, angles = sys.argv[1], sys.argv[2:]
print("| theta_D | angle fit | error | height (exact) | error | wetted arc / D0 (exact) | error | wall s |")
print("|---|---|---|---|---|---|---|---|")
for a in angles:
    s = json.load(open(f"{out}/theta{a}/summary.json"))
    fit, h, he, d, de = (s[k] for k in ("contact_angle_fit_deg", "drop_height", "drop_height_exact", "spread_factor", "spread_factor_exact"))
    print(f"| {a} | {fit:.2f} | {fit - float(a):+.2f} | {h:.4f} ({he:.4f}) | {100 * (h / he - 1):+.1f}% | "
          f"{d:.4f} ({de:.4f}) | {100 * (d / de - 1):+.1f}% | {s['wall_time_s']:.0f} |")
PY
