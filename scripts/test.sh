#!/bin/sh
# The test command of the README (and of .ci/run): installs what is missing, builds, and runs
# every test except the long validation runs (ctest label "validation").
set -eu
cd "$(dirname "$0")/.."
sh scripts/install-deps.sh
sh scripts/build.sh
cd build
ctest --output-on-failure -j2 -LE validation
