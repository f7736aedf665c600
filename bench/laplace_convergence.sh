#!/usr/bin/env bash
# The static drop's Laplace jump against resolution: the drop R = 0.25 (config/scenes/
# laplace.yaml, box 1) and the small drop R = 0.05 (laplace_small.yaml, box 0.2), each at N
# particles per radius (dx = R / N), to the scene's end time (about 5 viscous times R^2 rho /
# mu; the drop starts circular). The jump is compared with alpha / R three ways: R the body's
# radius, R of the liquid's lattice area (sum m / rho0) and R of its area as compressed
# (sum m / rho); bench/laplace_convergence.py prints the errors, the observed order (the
# least-squares slope of log |error| on log dx over the resolutions after the first) and
# OUT/convergence.png.
#   bash bench/laplace_convergence.sh [JOBS] [N ...]
# Environment: SET="key=value ..." overrides for both drops (folder name includes them),
# DROPS="large small" (either), RESUME=1 keeps finished runs.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
shift || true
NS=("$@")
(( ${#NS[@]} )) || NS=(10 15 20 30 40 50)
DROPS=${DROPS:-large small}
OUT=bench/out/laplace_convergence${SET:+_${SET//[^A-Za-z0-9]/_}}
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
for n in $(printf '%s\n' "${NS[@]}" | sort -nr); do  # longest first
  for drop in $DROPS; do
    case $drop in
      large) echo "large_n$n config/scenes/laplace.yaml resolution.dx=0.25/$n ${SET:-}" ;;
      small) echo "small_n$n config/scenes/laplace_small.yaml resolution.dx=0.05/$n ${SET:-}" ;;
    esac
  done
done | bash bench/study_sweep.sh "$BIN" "$OUT" "$JOBS" --cases - || echo "laplace_convergence: some runs did not finish (see $OUT/*.log)"
/usr/bin/python3 bench/laplace_convergence.py "$OUT" "${NS[@]}"
