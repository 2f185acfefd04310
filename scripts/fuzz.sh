#!/bin/sh
# Fuzzes the case loader with libFuzzer (clang, ASan + UBSan): configures build-fuzz/ (core
# only, no VTK), builds fuzz/fuzz_case_loader.cpp and runs it for SECONDS (default 60), seeded
# with cases/*.toml and fuzz/seeds/. The corpus grows in build-fuzz/corpus between runs;
# findings (crash-*, leak-*, timeout-*, oom-*) land in build-fuzz/artifacts/ and make the
# script exit non-zero. Reproduce one with: build-fuzz/bin/isph2_fuzz_case_loader FILE
# Usage: scripts/fuzz.sh [seconds]
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=build-fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DISPH2_FUZZ=ON \
  -DISPH2_BUILD_VTK=OFF -DISPH2_BUILD_PARAVIEW_PLUGIN=OFF -DISPH2_BUILD_TESTS=OFF \
  -DISPH2_BUILD_BENCH=OFF >/dev/null
ninja -C "$build" -j2 isph2_fuzz_case_loader
mkdir -p "$build/corpus" "$build/artifacts"
cp cases/*.toml fuzz/seeds/* "$build/corpus/"
# One worker: the machine's two cores are shared. 10 s per input is a hang; inputs up to
# 64 KiB (case files are a few KiB) and 2 GiB of memory (a larger request is a finding).
OMP_NUM_THREADS=1 "$build/bin/isph2_fuzz_case_loader" "$build/corpus" \
  -dict=fuzz/case_keys.dict -max_total_time="$seconds" -timeout=10 -max_len=65536 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/artifacts/"
