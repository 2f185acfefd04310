#!/bin/sh
# The main job of the README: installs what is missing, builds, and detects the free surface
# of a sample particle set through a pvpython pipeline (out/free_surface.vtp and .png).
set -eu
cd "$(dirname "$0")/.."
sh scripts/install-deps.sh
sh scripts/build.sh
build/bin/isph2-pvbatch pvpython/detect_free_surface.py --out out/
