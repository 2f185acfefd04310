#!/bin/sh
# Builds isph2 with AddressSanitizer + UndefinedBehaviorSanitizer (gcc, ISPH2_SANITIZE=ON) in
# build-asan/ and runs the fast tests (ctest -LE validation) under them; any report fails
# its test (UBSan does not recover, ASan aborts).
#
# Only the core, io, cases and app tests: the VTK layer is not built (ISPH2_BUILD_VTK=OFF).
# Its tests load our libraries into pvpython/pvbatch and ParaView's Python, which are not
# built with ASan, so the ASan runtime would have to be LD_PRELOADed into those processes
# (ASan must come first in the initial library list), where LeakSanitizer would also report
# ParaView's and Python's own allocations. That has not been tried here; the VTK layer only
# moves data between VTK and the core, which these tests cover. (io's ParaView-reader test
# still runs: pvpython only reads a file that our ASan build wrote.)
# Usage: scripts/sanitize.sh [ctest args], e.g. scripts/sanitize.sh -R cases
set -eu
cd "$(dirname "$0")/.."
build=build-asan
start=$(date +%s)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=g++ \
  -DISPH2_SANITIZE=ON -DISPH2_BUILD_VTK=OFF -DISPH2_BUILD_PARAVIEW_PLUGIN=OFF \
  -DISPH2_BUILD_BENCH=OFF >/dev/null
ninja -C "$build" -j2
built=$(date +%s)
# One OpenMP thread per test: two tests at a time share the machine's two cores.
export OMP_NUM_THREADS=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
ctest --test-dir "$build" -LE validation -j2 --output-on-failure "$@" || status=$?
echo "sanitize.sh: build $((built - start)) s, tests $(($(date +%s) - built)) s, ctest status $status"
exit $status
