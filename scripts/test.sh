#!/bin/sh
# The test command of the README (and of .ci/run): installs what is missing, builds, and runs
# every test except the long validation runs (ctest label "validation"), then the same tests
# under the sanitizers.
set -eu
cd "$(dirname "$0")/.."
sh scripts/install-deps.sh
sh scripts/build.sh
(cd build && ctest --output-on-failure -j2 -LE validation)
# Then the same fast tests built with AddressSanitizer + UndefinedBehaviorSanitizer, in
# build-asan/ (scripts/sanitize.sh: the core, io, cases, app and vtk tests; not the python:
# and render: ones, see there). Any sanitizer report fails its test and this command.
# ISPH2_TEST_SANITIZE=0 skips this step.
if [ "${ISPH2_TEST_SANITIZE:-1}" != 0 ]; then
  sh scripts/sanitize.sh
fi
