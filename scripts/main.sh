#!/usr/bin/env bash
# The main job: install what is needed, build, run the default scene.
# Output goes to out/default/ (run.h5, run.xdmf, summary.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
OUT=${OUT:-out/default}
build/devel/lib/droplet_sph/droplet_sph_run config/scenes/default.yaml --out "$OUT" "$@"
echo "main: summary in $OUT/summary.json"
cat "$OUT/summary.json"
