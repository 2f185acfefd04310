#!/bin/sh
# The main job of the README: installs what is missing, builds, then tells the paper's story
# at coarse resolution (scripts/main_job.py; the page out/report.html says which):
#  1. the free surface of a sample particle set through a pvpython pipeline
#     (out/free_surface.vtp and .png);
#  2. the paper's dam break (dx 1 cm) with I-SPH(2) and conventional ISPH to t = 2 s, through
#     the impact on the far wall, side by side: speed (out/dam_break_velocity/) and pressure
#     through the pressure visualiser (out/dam_break_pressure/): frames, compare.mp4,
#     compare.gif, compare.pvsm; the Martin & Moyce column against the experiment;
#  3. the rotating square (dx 2 cm): both schemes and I-SPH(2) without det L;
#  4. a solitary wave on a 6 m flume (dx 2 cm): crest height along the flume;
#  5. out/report.html: the plots (out/plots/), the measured numbers beside the paper's claims,
#     every run's settings and the commands for the paper's resolution.
# A simulation that stops on a numerical failure is shown as stopped; the job fails only if a
# file cannot be produced. Every run's folder (out/runs/GROUP/NAME/) has a view.py for ParaView.
set -eu
cd "$(dirname "$0")/.."
sh scripts/install-deps.sh
sh scripts/build.sh
build/bin/isph2-pvbatch pvpython/detect_free_surface.py --out out/
/usr/bin/python3 scripts/main_job.py --out out
