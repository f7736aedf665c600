#!/usr/bin/env bash
# Hard cases (not run in CI, except coarse25 which is also a validation test):
# the scenes of config/scenes/hard/ (15 and 175 degrees, density ratio 1000 with viscosity
# ratio 100, sessile90 held to t = 50, a coarse 0.5/25 relax60, a drop in a corner, two drops
# merging) and the high-We glycerin impact (config/scenes/impact_glycerin.yaml, We 93).
# One thread per run, JOBS runs at a time; about 40 minutes of one core in all (the glycerin
# impact 15 of them). Then bench/hard_cases.py prints the table for bench/RESULTS.md: status,
# mass drift, wall penetrations, finiteness, and angle / spread against the exact cap.
#   bash bench/hard_cases.sh [JOBS] [CASE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${1:-$(nproc)}
shift || true
CASES=("$@")
(( ${#CASES[@]} )) || CASES=(glycerin sessile90_long ratio1000 theta15 merge60 theta175 corner60 coarse25)
OUT=bench/out/hard
mkdir -p "$OUT"
BIN=$(bash bench/private_bin.sh "${OUT#bench/out/}")
run_case() {
  local name=$1 scene=config/scenes/hard/$1.yaml
  [[ $name == glycerin ]] && scene=config/scenes/impact_glycerin.yaml
  LD_LIBRARY_PATH=$BIN /usr/bin/time -f "%e s, %M KiB" -o "$OUT/$name.time" \
    "$BIN/droplet_sph_run" "$scene" --out "$OUT/$name" --threads 1 > "$OUT/$name.log" 2>&1 \
    || echo "$name: exit $? (see $OUT/$name.log)"
}
export -f run_case; export OUT BIN
printf '%s\n' "${CASES[@]}" | xargs -P "$JOBS" -I{} bash -c 'run_case {}'
/usr/bin/python3 bench/hard_cases.py "$OUT"
