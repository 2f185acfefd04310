#!/bin/sh
# Builds isph2 with AddressSanitizer + UndefinedBehaviorSanitizer (gcc, ISPH2_SANITIZE=ON) in
# build-asan/ and runs the fast tests (ctest -LE validation) under them; any report fails
# its test (UBSan does not recover, ASan aborts). scripts/test.sh (CI) runs it after the
# normal tests.
#
# The core, io, cases, app and vtk tests. The vtk: tests are plain executables (Catch2) that
# link our VTK module and ParaView's VTK libraries, so ASan is in the executable and covers
# our code in both layers (ParaView's libraries are not instrumented, which ASan allows).
# Not the python: tests: they load our libraries into pvpython/pvbatch and ParaView's
# Python, which are not built with ASan, so the ASan runtime would have to be LD_PRELOADed
# into those processes (ASan must come first in the initial library list), where
# LeakSanitizer would also report ParaView's and Python's own allocations; not tried. Not
# the render: tests: their C++ ones pass under ASan, but LeakSanitizer then reports
# libOSMesa's own allocations (480 bytes in 5 blocks from OSMesaMakeCurrent, measured) and
# the rest are Python scripts.
# (io's ParaView-reader test still runs: pvpython only reads a file that our ASan build
# wrote.) The ParaView plugin and the benchmarks are not built.
# Usage: scripts/sanitize.sh [ctest args], e.g. scripts/sanitize.sh -R cases
set -eu
cd "$(dirname "$0")/.."
build=build-asan
start=$(date +%s)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=g++ \
  -DISPH2_SANITIZE=ON -DISPH2_BUILD_VTK=ON -DISPH2_BUILD_PARAVIEW_PLUGIN=OFF \
  -DISPH2_BUILD_BENCH=OFF >/dev/null
ninja -C "$build" -j2
built=$(date +%s)
# One OpenMP thread per test: two tests at a time share the machine's two cores.
export OMP_NUM_THREADS=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
ctest --test-dir "$build" -LE validation -E '^(python|render):' -j2 --output-on-failure "$@" ||
  status=$?
echo "sanitize.sh: build $((built - start)) s, tests $(($(date +%s) - built)) s, ctest status $status"
exit $status
