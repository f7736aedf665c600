#!/usr/bin/env bash
# Step throughput of the two-phase box (~20,000 fluid particles, walls all round) at 1 and
# 2 threads. Prints Google Benchmark's table; bench/RESULTS.md quotes one such run.
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -x devel/lib/droplet_sph/bench_throughput ]] || bash scripts/build.sh
devel/lib/droplet_sph/bench_throughput --benchmark_min_time=3 "$@"
