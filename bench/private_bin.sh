#!/usr/bin/env bash
# A private copy of the CLI runner and the core library for one study, so that rebuilding
# during its runs changes nothing: copies them to build/bench_bin/<STUDY>/ (under build/,
# where rosrun does not look) and prints that folder. Run from the repository root.
#   BIN=$(bash bench/private_bin.sh STUDY)
set -euo pipefail
# Every study runs through bench/sweep.py on Dask: without it a study would go on to write
# its tables and plots from no runs.
if ! /usr/bin/python3 -c "import distributed" 2> /dev/null; then
  echo "bench: the studies need Dask distributed: apt-get install python3-distributed" >&2
  exit 2
fi
[[ -x devel/lib/droplet_sph/droplet_sph_run ]] || bash scripts/build.sh >&2
BIN=build/bench_bin/$1
mkdir -p "$BIN"
cp devel/lib/droplet_sph/droplet_sph_run devel/lib/libdroplet_sph_core.so "$BIN/"
echo "$BIN"
