#!/usr/bin/env bash
# Fuzzes the scene loader with libFuzzer from clang, for SECONDS (default 600) of
# wall time, one process: bench/fuzz/fuzz_scene.cpp on the core built with clang and
# AddressSanitizer + UndefinedBehaviorSanitizer. Seeds: the shipped scenes and the test
# scenes; dictionary bench/fuzz/scene.dict. Any crash, sanitizer report or non-SceneError
# exception stops the run and leaves the input in bench/out/fuzz/crash-*; the script then
# exits nonzero. Prints libFuzzer's final statistics (inputs tried, coverage).
#   bash bench/fuzz_scenes.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${1:-600}
need=()
for p in clang libclang-rt-14-dev libomp-14-dev libyaml-cpp-dev libhdf5-dev libeigen3-dev; do
  dpkg -s "$p" > /dev/null 2>&1 || need+=("$p")
done
if (( ${#need[@]} )); then
  SUDO=""; (( EUID != 0 )) && SUDO=sudo
  $SUDO apt-get install -y "${need[@]}"
fi
OUT=bench/out/fuzz
mkdir -p "$OUT/corpus" "$OUT/seeds"
cp config/scenes/*.yaml config/scenes/hard/*.yaml test/cli/*.yaml "$OUT/seeds/"
BIN=$OUT/fuzz_scene
SAN="-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
# Rebuilt only when a source is newer than the binary (the build takes a few minutes).
[[ -x $BIN && -z $(find src include bench/fuzz -newer "$BIN" -print -quit) ]] ||
clang++ -std=c++17 -O1 -g -fopenmp $SAN -Iinclude -I/usr/include/eigen3 -I/usr/include/hdf5/serial \
  src/core/*.cpp bench/fuzz/fuzz_scene.cpp -o "$BIN" \
  -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -lyaml-cpp
# One thread: the solver part of the target must not race other runs for the cores.
OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=0 "$BIN" -max_total_time="$SECONDS_TO_RUN" -timeout=20 \
  -rss_limit_mb=4096 -max_len=4096 -dict=bench/fuzz/scene.dict -artifact_prefix="$OUT/" \
  -print_final_stats=1 "$OUT/corpus" "$OUT/seeds" 2>&1 | tee "$OUT/fuzz.log" | grep -v "^#[0-9]*.*\(NEW\|REDUCE\|pulse\)" 
