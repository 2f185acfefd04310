#!/bin/sh
# Configures and builds isph2 in build/ (Release, Ninja). Usage: scripts/build.sh [cmake args]
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j"$(nproc)"
