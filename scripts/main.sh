#!/bin/sh
# The main job of the README: installs what is missing, builds, then
#  1. detects the free surface of a sample particle set through a pvpython pipeline
#     (out/free_surface.vtp and .png);
#  2. runs the dam break (Martin & Moyce column, dx = 1 cm) with I-SPH(2) and conventional
#     ISPH and renders them side by side off-screen (out/compare_dam_break/: frames,
#     compare.mp4, compare.gif); the full resolution is `--set resolution.dx=0.005` away;
#  3. plots their observables against Martin & Moyce (out/plots/*.png).
set -eu
cd "$(dirname "$0")/.."
sh scripts/install-deps.sh
sh scripts/build.sh
build/bin/isph2-pvbatch pvpython/detect_free_surface.py --out out/
build/bin/isph2-pvbatch pvpython/compare.py cases/dam_break_mm2.toml --out out/compare_dam_break
/usr/bin/python3 pvpython/plot_observables.py --out out/plots \
  --run I-SPH2=out/compare_dam_break/isph2 --run conventional=out/compare_dam_break/conventional
