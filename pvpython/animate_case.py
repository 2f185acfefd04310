"""Steps an isph2 case through time with ParaView's animation scene: the scene's time
drives ISPH2Step, which continues its simulation frame by frame (and serves frames it
has computed from its cache when the scene goes back). Renders the particles coloured by
pressure and, with --png, saves one PNG per frame; prints one line per frame.

    build/bin/isph2-pvbatch pvpython/animate_case.py rotating_square --dx 0.05 --until 0.5
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import isph2_pipeline  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Step an isph2 case through time with the animation scene, rendering "
        "each frame (and saving PNGs with --png).")
    isph2_pipeline.add_case_arguments(p)
    p.add_argument("--png", metavar="DIR", help="save NAME_0000.png, ... in DIR")
    p.add_argument("--name", default="frame", help="PNG base name (default: %(default)s)")
    p.add_argument("--back", action="store_true",
                   help="then play the frames backwards (served from the state cache)")
    p.add_argument("--resolution", type=int, nargs=2, default=[800, 600],
                   metavar=("W", "H"), help="view size in pixels (default: 800 600)")
    return p.parse_args(argv)


def show(step, resolution, pvs):
    view = pvs.CreateView("RenderView")
    view.ViewSize = resolution
    view.OrientationAxesVisibility = 0
    display = pvs.Show(step, view)
    display.SetRepresentationType("Points")
    display.PointSize = 4
    pvs.ColorBy(display, ("POINTS", "pressure"))
    display.SetScalarBarVisibility(view, True)
    view.InteractionMode = "2D"
    pvs.ResetCamera(view)
    return view, display


def report(step, t):
    algo = step.GetClientSideObject()
    data = algo.GetOutputDataObject(0)
    fd = data.GetFieldData()
    sim_time = fd.GetArray("time").GetValue(0) if fd.GetArray("time") else float("nan")
    print("frame t = %-8g  simulated %-8g  steps %-6d  cache hits %d"
          % (t, sim_time, algo.GetNumberOfStepsTaken(), algo.GetNumberOfCacheHits()))
    return isph2_pipeline.reached(data, t)


def main(argv):
    args = parse_args(argv)
    import paraview.simple as pvs
    source, step = isph2_pipeline.make_pipeline(args, globals())
    if not list(step.TimestepValues):
        source.UpdatePipeline()
        return 2
    view, display = show(step, args.resolution, pvs)
    scene = pvs.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = list(scene.TimeKeeper.TimestepValues)
    order = list(range(len(times))) + (list(reversed(range(len(times) - 1))) if args.back else [])
    for frame, k in enumerate(order):
        scene.AnimationTime = times[k]
        pvs.Render(view)
        if not report(step, times[k]):
            print("animate_case: numerical failure before t = %g s" % times[k], file=sys.stderr)
            return 3
        if frame == 0:
            display.RescaleTransferFunctionToDataRange(False, True)
        if args.png:
            path = os.path.join(isph2_pipeline.ensure_dir(args.png),
                                "%s_%04d.png" % (args.name, frame))
            pvs.SaveScreenshot(path, view, ImageResolution=args.resolution)
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main(sys.argv[1:])
    if _rc:
        sys.exit(_rc)
