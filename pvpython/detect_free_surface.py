"""Free-surface detection of a 2D particle set through a paraview.simple pipeline.

Builds a sample particle set (a water column, a circular drop or a square with a hole,
randomly perturbed) or reads a .vtp, runs the ISPH2 Free Surface Detector (the ParaView
plugin), saves the result as an inline-binary .vtp and renders a PNG coloured by
free_surface. Prints the particle and surface-particle counts.

Run it through the launcher, which sets up the plugin and the Python package:
    build/bin/isph2-pvbatch pvpython/detect_free_surface.py --out out/
"""
import argparse
import math
import os
import random
import sys


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Detect the free surface of a 2D particle set with the ISPH2 plugin "
        "and save a .vtp and a PNG.")
    p.add_argument("--shape", choices=["column", "drop", "holed-square"], default="column",
                   help="built-in particle set (default: %(default)s)")
    p.add_argument("--input", metavar="FILE.vtp",
                   help="read particles from this .vtp instead of building a shape")
    p.add_argument("--dx", type=float, default=0.02,
                   help="particle spacing [m] (default: %(default)s); for --input, the "
                   "spacing of its particles unless it has a 'volume' array")
    p.add_argument("--size", type=float, default=1.0,
                   help="size of the built-in shape [m] (default: %(default)s)")
    p.add_argument("--perturb", type=float, default=0.1,
                   help="random displacement as a fraction of dx (default: %(default)s)")
    p.add_argument("--seed", type=int, default=1, help="random seed (default: %(default)s)")
    p.add_argument("--method", choices=["marrone", "marrone+det", "det"],
                   default="marrone+det", help="detection method (default: %(default)s)")
    p.add_argument("--kernel", choices=["wendland_c2", "cubic_spline", "quintic_spline"],
                   default="wendland_c2", help="SPH kernel (default: %(default)s)")
    p.add_argument("--out", default="out", help="output directory (default: %(default)s)")
    p.add_argument("--name", default="free_surface",
                   help="base name of the output files (default: %(default)s)")
    p.add_argument("--resolution", type=int, nargs=2, default=[1280, 720],
                   metavar=("W", "H"), help="PNG size in pixels (default: 1280 720)")
    return p.parse_args(argv)


def lattice_points(shape, dx, size):
    """Lattice points (x, y) inside the shape, spacing dx, cell-centred."""
    n = max(2, int(round(size / dx)))
    pts = []
    for i in range(n if shape != "column" else n // 2):
        for j in range(n):
            x, y = (i + 0.5) * dx, (j + 0.5) * dx
            if shape == "drop" and math.hypot(x - size / 2, y - size / 2) > size / 2:
                continue
            if shape == "holed-square" and \
                    max(abs(x - size / 2), abs(y - size / 2)) < size / 5:
                continue
            pts.append((x, y))
    return pts


def sample_polydata(args):
    """The built-in shape as a vtkPolyData of vertices, perturbed by args.perturb * dx."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    rng = random.Random(args.seed)
    amp = args.perturb * args.dx
    points = vtkPoints()
    points.SetDataTypeToDouble()
    verts = vtkCellArray()
    for x, y in lattice_points(args.shape, args.dx, args.size):
        k = points.InsertNextPoint(x + rng.uniform(-amp, amp), y + rng.uniform(-amp, amp), 0)
        verts.InsertNextCell(1)
        verts.InsertCellPoint(k)
    pd = vtkPolyData()
    pd.SetPoints(points)
    pd.SetVerts(verts)
    return pd


def make_source(args):
    """A pipeline source: the .vtp reader, or a trivial producer holding the sample."""
    import paraview.simple as pvs
    if args.input:
        return pvs.XMLPolyDataReader(FileName=[args.input])
    source = pvs.PVTrivialProducer()
    source.GetClientSideObject().SetOutput(sample_polydata(args))
    return source


def render(detector, args, png, counts):
    """PNG coloured by free_surface: points as spheres, a legend and a title."""
    import paraview.simple as pvs
    view = pvs.CreateView("RenderView")
    view.ViewSize = list(args.resolution)
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    display = pvs.Show(detector, view)
    # Point Gaussian splats shaded as spheres: ParaView's points-as-spheres lose fragments
    # under the OSMesa window (llvmpipe), splats render the same under OSMesa and Xvfb.
    display.SetRepresentationType("Point Gaussian")
    display.ShaderPreset = "Sphere"
    display.ScaleByArray = 0
    display.GaussianRadius = 0.5 * args.dx
    pvs.ColorBy(display, ("POINTS", "free_surface"))
    lut = pvs.GetColorTransferFunction("free_surface")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "interior", "1", "free surface"]
    lut.IndexedColors = [0.23, 0.30, 0.75, 0.85, 0.15, 0.10]
    bar = pvs.GetScalarBar(lut, view)
    bar.Title = "free_surface"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    display.SetScalarBarVisibility(view, True)
    title = pvs.Text(Text="I-SPH(2) free surface (%s): %d of %d particles"
                     % (args.method, counts[1], counts[0]))
    title_display = pvs.Show(title, view)
    title_display.WindowLocation = "Upper Center"
    title_display.Color = [0.1, 0.1, 0.1]
    title_display.FontSize = 24
    view.InteractionMode = "2D"
    pvs.ResetCamera(view)
    view.CameraParallelProjection = 1
    pvs.Render(view)
    pvs.SaveScreenshot(png, view, ImageResolution=list(args.resolution))


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    import isph2  # noqa: F401  (wrapped classes, so GetClientSideObject() is typed)
    import paraview.simple as pvs
    try:
        isph2.load_plugin(ns=globals())  # LoadPlugin, unless the launcher preloaded it
    except RuntimeError as e:
        sys.exit("detect_free_surface: %s; run through build/bin/isph2-pvbatch" % e)
    os.makedirs(args.out, exist_ok=True)

    detector = ISPH2FreeSurfaceDetector(  # noqa: F821  (defined by LoadPlugin)
        Input=make_source(args), ParticleSpacing=args.dx, Method=args.method,
        Kernel=args.kernel)
    detector.UpdatePipeline()
    algorithm = detector.GetClientSideObject()
    output = algorithm.GetOutput()
    counts = (output.GetNumberOfPoints(), algorithm.GetSurfaceCount())
    if counts[0] == 0:
        sys.exit("detect_free_surface: the detector produced no particles (see the error "
                 "above)")
    print("particles: %d" % counts[0])
    print("surface particles: %d" % counts[1])

    vtp = os.path.join(args.out, args.name + ".vtp")
    png = os.path.join(args.out, args.name + ".png")
    # Inline binary, never appended: Debian's expat cannot read appended XML back.
    pvs.SaveData(vtp, proxy=detector, DataMode="Binary")
    render(detector, args, png, counts)
    print("wrote %s and %s" % (vtp, png))
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
