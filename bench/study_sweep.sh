#!/usr/bin/env bash
# How the bench/ studies call bench/sweep.py: with their private runner (bench/private_bin.sh),
# one thread per run on JOBS workers, every run afresh unless RESUME=1 (then the runs a cut
# study finished are kept). Standard input (a --cases list) passes through.
#   bash bench/study_sweep.sh BIN OUT JOBS [sweep.py arguments ...]
set -euo pipefail
BIN=$1 OUT=$2 JOBS=$3
shift 3
fresh=(--fresh)
[[ ${RESUME:-} == 1 ]] && fresh=()
LD_LIBRARY_PATH=$BIN exec /usr/bin/python3 "$(dirname "$0")/sweep.py" --out "$OUT" --runner "$BIN/droplet_sph_run" \
  --workers "$JOBS" ${fresh[@]+"${fresh[@]}"} "$@"
