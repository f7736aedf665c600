#!/usr/bin/env bash
# The oscillating rod against resolution (config/scenes/rod_free.yaml): at each 0.5/N the
# period and damping rate of mode 2 against the exact linear theory of the unbounded two-fluid
# drop, read by a least-squares fit of a damped cosine to the liquid's quadrupole moment from
# SKIP after the kick over SPAN exact periods (bench/rod_convergence.py; the fit's spread over
# windows is printed too). One thread per run, JOBS at a time; RESUME=1 keeps finished runs.
#   bash bench/rod_convergence.sh [JOBS] [N ...]        (default N: 20 30 45 65 90)
# Environment: SCENE (rod_free.yaml), MU (both phases, 0.01), BG = C sets both phases' background to C alpha / h
# (alpha = 1, h = 2.4 dx; 1.5 is the scene's auto), SET="key=value ..." more overrides.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
shift || true
NS=("$@")
(( ${#NS[@]} )) || NS=(20 30 45 65 90)
SCENE=${SCENE:-config/scenes/rod_free.yaml}
MU=${MU:-0.01}
BG=${BG:-1.5}
TAG="mu${MU}_bg${BG}${SET:+_${SET//[^A-Za-z0-9]/_}}"
OUT=bench/out/rod_convergence/$TAG
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "rod_convergence_$TAG")
for n in $(printf '%s\n' "${NS[@]}" | sort -nr); do  # longest first
  b=$(/usr/bin/python3 -c "print(round($BG * $n / 0.5 / 2.4, 6))")
  echo "n$n $SCENE resolution.dx=0.5/$n phases.liquid.mu=$MU phases.gas.mu=$MU" \
    "phases.liquid.background=$b phases.gas.background=$b ${SET:-}"
done | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - || echo "rod_convergence: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 bench/rod_convergence.py "$OUT" "${NS[@]}"
