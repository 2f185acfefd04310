#!/usr/bin/python3
"""Writes RUN_DIR/view.py: a paraview.simple script that opens one isph2 run in ParaView.

The script shows the run's particles.h5 (stock H5PartReader, no plugin needed) with the fluid
coloured by speed (or pressure), walls grey, particles as Point Gaussian discs of the
particle spacing, a 2D camera on the whole domain and the animation on the run's output
times: the view of the main job's frames. Open it in a desktop ParaView with
    paraview --script=RUN_DIR/view.py
(or View > Python Shell > Run Script), or render its last frame without a display with
    build/bin/isph2-pvbatch RUN_DIR/view.py --screenshot FILE.png

  write_view_script.py RUN_DIR [--field velocity|pressure]
"""
import argparse
import os
import sys

TEMPLATE = '''# ParaView view of the isph2 run in this folder, written by pvpython/write_view_script.py.
#   desktop:  paraview --script={script}
#   batch:    build/bin/isph2-pvbatch {script} --screenshot view.png
# If the folder has moved, change RUN below.
import math
import os
import sys

from paraview.simple import (ColorBy, CreateView, GetAnimationScene, GetColorTransferFunction,
                             GetScalarBar, H5PartReader, Render, SaveScreenshot, SetActiveView, Show,
                             Text, Threshold)

RUN = {run!r}
FIELD = {field!r}
TITLE = {title!r}

reader = H5PartReader(FileName=os.path.join(RUN, "particles.h5"))
if hasattr(reader, "GenerateVertexCells"):
    reader.GenerateVertexCells = 1
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) or [0.0]
view = CreateView("RenderView")
SetActiveView(view)
view.ViewSize = [1280, 720]
view.InteractionMode = "2D"
view.CameraParallelProjection = 1
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]


def kind_threshold(lower, upper):
    t = Threshold(Input=reader, Scalars=["POINTS", "kind"])
    if hasattr(t, "LowerThreshold"):
        t.LowerThreshold, t.UpperThreshold = lower, upper
        if hasattr(t, "ThresholdMethod"):
            t.ThresholdMethod = "Between"
    else:
        t.ThresholdRange = [lower, upper]
    return t


reader.UpdatePipeline(times[0])
volume = reader.PointData["volume"].GetRange()[1]
dx = math.sqrt(volume) if volume > 0 else 0.01
fluid = Show(kind_threshold(-0.5, 0.5), view)
walls = Show(kind_threshold(0.5, 1e9), view)
for display in (fluid, walls):
    display.SetRepresentationType("Point Gaussian")
    display.ShaderPreset = "Sphere"
    display.ScaleByArray = 0
    display.GaussianRadius = 0.5 * dx
walls.ColorArrayName = ["POINTS", ""]
walls.AmbientColor = walls.DiffuseColor = [0.7, 0.7, 0.7]
if FIELD == "velocity":
    ColorBy(fluid, ("POINTS", "velocity", "Magnitude"))
else:
    ColorBy(fluid, ("POINTS", "pressure"))
lut = GetColorTransferFunction(FIELD)
lut.ApplyPreset("Turbo", True)
fluid.RescaleTransferFunctionToDataRangeOverTime()
fluid.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "speed [m/s]" if FIELD == "velocity" else "pressure [Pa]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
bar.TitleFontSize, bar.LabelFontSize = 16, 14
bar.WindowLocation = "Any Location"
bar.Position, bar.ScalarBarLength = [0.9, 0.15], 0.6
label = Show(Text(Text=TITLE), view)
label.WindowLocation = "Upper Left Corner"
label.Color = [0.1, 0.1, 0.1]
label.FontSize = 14
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
view.ResetCamera()
scene.AnimationTime = times[-1]
Render(view)
if "--screenshot" in sys.argv[1:]:
    SaveScreenshot(sys.argv[sys.argv.index("--screenshot") + 1], view,
                   ImageResolution=[1280, 720])
'''


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", help="an `isph2 run` output folder (with particles.h5)")
    p.add_argument("--field", choices=["velocity", "pressure"], default="velocity")
    args = p.parse_args(argv)
    run = os.path.abspath(args.run)
    if not os.path.isfile(os.path.join(run, "particles.h5")):
        sys.exit("write_view_script.py: %s has no particles.h5" % run)
    title = os.path.basename(os.path.dirname(run)) + " / " + os.path.basename(run)
    script = os.path.join(run, "view.py")
    with open(script, "w") as f:
        f.write(TEMPLATE.format(script=script, run=run, field=args.field, title=title))
    print("wrote " + script)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
