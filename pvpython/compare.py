"""I-SPH(2) against conventional ISPH, side by side: PNG frames, an MP4 and a GIF.

For a case, runs both schemes with the `isph2` command (or reads outputs that exist:
--isph2-dir, --conventional-dir) and renders the two particle sets next to each other at
the same simulated times: velocity magnitude on the same colour scale (or pressure), a
colour bar, the time, the scheme names, walls in grey and, optionally, the free-surface
particles. Particles are Point Gaussian splats (or flat points), not glyphs, which cost ten
times more per frame. ffmpeg (Debian's) turns the frames into
OUT/compare.mp4 and OUT/compare.gif.

A run that stopped early (exit code 3: numerical failure, the last good state is written)
is still shown: its panel keeps its last state, marked "stopped at t = ...", while the
other run goes on.

Run it through the launcher (the isph2 plugin and Python path; OSMesa rendering when
DISPLAY is unset, ISPH2_RENDER=xvfb for the Xvfb fallback):
    build/bin/isph2-pvbatch pvpython/compare.py cases/dam_break_mm2.toml --out out/compare
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time

SCHEMES = ("isph2", "conventional")
LABELS = {"isph2": "I-SPH(2)", "conventional": "conventional ISPH"}
HERE = os.path.dirname(os.path.abspath(__file__))


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="compare.py",
        description="Render I-SPH(2) and conventional ISPH side by side, synchronised in "
        "time, as PNG frames, an MP4 and a GIF. Runs both schemes with the isph2 command "
        "unless --isph2-dir/--conventional-dir give existing outputs.",
        epilog="Example: build/bin/isph2-pvbatch pvpython/compare.py "
        "cases/dam_break_mm2.toml --out out/compare   (OSMesa when DISPLAY is unset; "
        "ISPH2_RENDER=xvfb for the Xvfb fallback)")
    p.add_argument("case", nargs="?", help="case file (TOML) to run with both schemes")
    p.add_argument("--out", default="out/compare",
                   help="output directory: isph2/ and conventional/ runs, frames/, "
                   "compare.mp4, compare.gif (default: %(default)s)")
    p.add_argument("--isph2-dir", metavar="DIR",
                   help="existing I-SPH(2) output (with particles.h5): do not run it")
    p.add_argument("--conventional-dir", metavar="DIR",
                   help="existing conventional output (with particles.h5): do not run it")
    p.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                   help="case override passed to `isph2 run` (repeatable)")
    p.add_argument("--until", type=float, metavar="T",
                   help="stop the runs at this simulated time [s]")
    p.add_argument("--reuse", action="store_true",
                   help="do not run a scheme whose OUT/<scheme>/particles.h5 exists")
    p.add_argument("--isph2-command", metavar="PATH",
                   help="the isph2 executable (default: $ISPH2_COMMAND, the build tree's "
                   "build/bin/isph2, or isph2 on PATH)")
    p.add_argument("--size", type=int, nargs=2, default=[1280, 720], metavar=("W", "H"),
                   help="frame size in pixels, both panels (default: 1280 720)")
    p.add_argument("--field", choices=["velocity", "pressure"], default="velocity",
                   help="colour by velocity magnitude or pressure (default: %(default)s)")
    p.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   help="colour range, the same for both panels (default: 0 to the "
                   "largest speed, or the pressure range, of the fluid in the frames of "
                   "either run)")
    p.add_argument("--colormap", default="Turbo",
                   help="ParaView colour-map preset (default: %(default)s)")
    p.add_argument("--style", choices=["gaussian", "points", "spheres"], default="gaussian",
                   help="particles as Point Gaussian splats shaded as spheres, flat "
                   "points, or points rendered as spheres (default: %(default)s; "
                   "'spheres' renders incompletely under OSMesa: use it with "
                   "ISPH2_RENDER=xvfb)")
    p.add_argument("--arrange", choices=["auto", "side-by-side", "stacked"], default="auto",
                   help="panels left/right or top/bottom; auto takes the one that shows "
                   "the domain larger (default: %(default)s)")
    p.add_argument("--free-surface", action="store_true",
                   help="mark the particles flagged free_surface (white dots)")
    p.add_argument("--no-walls", action="store_true", help="hide wall/dummy particles")
    p.add_argument("--every", type=int, default=1, metavar="K",
                   help="render every K-th output time (default: %(default)s)")
    p.add_argument("--max-frames", type=int, metavar="N", help="render at most N frames")
    p.add_argument("--fps", type=float, default=10.0,
                   help="frames per second of the MP4/GIF (default: %(default)s)")
    p.add_argument("--no-video", action="store_true", help="PNG frames only")
    p.add_argument("--no-gif", action="store_true", help="no GIF")
    p.add_argument("--gif-width", type=int, default=640,
                   help="GIF width in pixels (default: %(default)s)")
    return p.parse_args(argv)


# --- running the schemes -----------------------------------------------------------------

def child_env():
    """The environment for programs we start: without the launcher's OSMesa preload, which
    would load VTK into ffmpeg and the solver."""
    env = dict(os.environ)
    preload = env.get("ISPH2_PRELOAD")
    if preload and "LD_PRELOAD" in env:
        rest = [p for p in env["LD_PRELOAD"].split(":") if p and p != preload]
        if rest:
            env["LD_PRELOAD"] = ":".join(rest)
        else:
            del env["LD_PRELOAD"]
    return env


def find_isph2_command(args):
    for candidate in (args.isph2_command, os.environ.get("ISPH2_COMMAND"),
                      os.path.join(HERE, os.pardir, "build", "bin", "isph2")):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return os.path.abspath(candidate)
    found = shutil.which("isph2")
    if found:
        return found
    sys.exit("compare.py: the isph2 command was not found; build it or pass "
             "--isph2-command")


def run_scheme(args, scheme, out_dir):
    """Runs one scheme; returns its exit code (0, or 3/130 with the last state written)."""
    command = [find_isph2_command(args), "run", args.case, "--scheme", scheme,
               "--out", out_dir]
    for override in args.set:
        command += ["--set", override]
    if args.until is not None:
        command += ["--until", repr(args.until)]
    print("compare: running %s" % " ".join(command), flush=True)
    start = time.time()
    rc = subprocess.call(command, env=child_env())
    print("compare: %s run finished with exit code %d in %.1f s"
          % (scheme, rc, time.time() - start), flush=True)
    if rc == 2:
        sys.exit("compare.py: `isph2 run` rejected the input (exit code 2)")
    if rc not in (0, 3, 130):
        sys.exit("compare.py: `isph2 run` failed with exit code %d" % rc)
    if rc == 3:
        print("compare: WARNING: the %s run stopped early (numerical failure, exit code 3);"
              " its last good state is shown" % scheme, flush=True)
    return rc


def prepare_runs(args):
    """{scheme: (directory, exit code or None when read)}."""
    given = {"isph2": args.isph2_dir, "conventional": args.conventional_dir}
    runs = {}
    for scheme in SCHEMES:
        if given[scheme]:
            runs[scheme] = (given[scheme], None)
            continue
        out_dir = os.path.join(args.out, scheme)
        if args.reuse and os.path.isfile(os.path.join(out_dir, "particles.h5")):
            print("compare: reusing %s" % out_dir, flush=True)
            runs[scheme] = (out_dir, None)
            continue
        if not args.case:
            sys.exit("compare.py: give a case file, or --isph2-dir and --conventional-dir")
        runs[scheme] = (out_dir, run_scheme(args, scheme, out_dir))
    for scheme, (directory, _) in runs.items():
        if not os.path.isfile(os.path.join(directory, "particles.h5")):
            sys.exit("compare.py: no particles.h5 in %s (%s)" % (directory, scheme))
    return runs


# --- frame times ---------------------------------------------------------------------------

def frame_times(times_by_scheme, every, max_frames):
    """The union of both runs' output times (equal within 1e-9 s), every K-th, at most N."""
    merged = []
    for t in sorted(t for times in times_by_scheme.values() for t in times):
        if not merged or t - merged[-1] > 1e-9 * max(1.0, abs(t)):
            merged.append(t)
    merged = merged[::max(1, every)]
    if max_frames:
        merged = merged[:max_frames]
    return merged


def state_time(times, t):
    """The latest output time of a run not after t (its first one before it starts)."""
    best = times[0]
    for s in times:
        if s <= t + 1e-9 * max(1.0, abs(t)):
            best = s
    return best


# --- the scene ---------------------------------------------------------------------------

class Panel(object):
    """One scheme's view: reader, fluid/wall/free-surface displays, label, stop note."""

    def __init__(self, pvs, scheme, directory, args, exit_code=None):
        self.scheme = scheme
        self.exit_code = exit_code  # of `isph2 run`, None when the output was only read
        self.reader = pvs.H5PartReader(FileName=os.path.join(directory, "particles.h5"))
        if hasattr(self.reader, "GenerateVertexCells"):
            self.reader.GenerateVertexCells = 1
        self.reader.UpdatePipelineInformation()
        self.times = [float(t) for t in self.reader.TimestepValues] or [0.0]
        self.view = pvs.CreateView("RenderView")
        view = self.view
        view.OrientationAxesVisibility = 0
        if hasattr(view, "UseColorPaletteForBackground"):
            view.UseColorPaletteForBackground = 0
        view.Background = [1.0, 1.0, 1.0]
        view.InteractionMode = "2D"
        view.CameraParallelProjection = 1

        self.fluid = pvs.Threshold(Input=self.reader, Scalars=["POINTS", "kind"])
        set_threshold(self.fluid, -0.5, 0.5)
        self.fluid_display = pvs.Show(self.fluid, view)
        style_points(self.fluid_display, args.style)
        self.walls_display = None
        if not args.no_walls:
            self.walls = pvs.Threshold(Input=self.reader, Scalars=["POINTS", "kind"])
            set_threshold(self.walls, 0.5, 1e9)
            self.walls_display = pvs.Show(self.walls, view)
            style_points(self.walls_display, args.style)
            self.walls_display.ColorArrayName = ["POINTS", ""]
            self.walls_display.AmbientColor = self.walls_display.DiffuseColor = \
                [0.70, 0.70, 0.70]
            if args.style == "gaussian":
                self.walls_display.ShaderPreset = "Plain circle"  # flat: background
        self.surface_display = None
        if args.free_surface:
            self.surface = pvs.Threshold(Input=self.fluid, Scalars=["POINTS", "free_surface"])
            set_threshold(self.surface, 0.5, 1e9)
            self.surface_display = pvs.Show(self.surface, view)
            style_points(self.surface_display, args.style)
            self.surface_display.ColorArrayName = ["POINTS", ""]
            # White: the one colour the colour maps and the walls do not use.
            self.surface_display.AmbientColor = self.surface_display.DiffuseColor = \
                [1.0, 1.0, 1.0]
            if args.style == "gaussian":
                self.surface_display.ShaderPreset = "Plain circle"

        self.label = pvs.Text(Text=LABELS.get(scheme, scheme))
        label_display = pvs.Show(self.label, view)
        label_display.WindowLocation = "Upper Left Corner"
        label_display.Color = [0.1, 0.1, 0.1]
        label_display.FontSize = 26
        label_display.Bold = 1
        self.note = pvs.Text(Text="")
        note_display = pvs.Show(self.note, view)
        note_display.WindowLocation = "Lower Left Corner"
        note_display.Color = [0.75, 0.05, 0.05]
        note_display.FontSize = 20

    def set_time(self, t):
        """Shows the state at frame time t; returns the time of the state shown."""
        shown = state_time(self.times, t)
        self.view.ViewTime = shown
        eps = 1e-9 * max(1.0, abs(t))
        failed = self.exit_code == 3
        if t > self.times[-1] + eps or (failed and t >= self.times[-1] - eps):
            self.note.Text = "run stopped at t = %.3f s%s" % (
                self.times[-1], " (numerical failure)" if failed else "")
        else:
            self.note.Text = ""
        return shown


def set_threshold(threshold, lower, upper):
    """Threshold between lower and upper, with ParaView 5.10+'s or older property names."""
    if hasattr(threshold, "LowerThreshold"):
        threshold.LowerThreshold = lower
        threshold.UpperThreshold = upper
        if hasattr(threshold, "ThresholdMethod"):
            threshold.ThresholdMethod = "Between"
    else:
        threshold.ThresholdRange = [lower, upper]


def style_points(display, style):
    if style == "gaussian":
        display.SetRepresentationType("Point Gaussian")
        display.ShaderPreset = "Sphere"
        display.ScaleByArray = 0
    else:
        display.SetRepresentationType("Points")
        display.RenderPointsAsSpheres = 1 if style == "spheres" else 0


def particle_spacing(pvs, reader, t):
    """dx from the particles' 'volume' (dx^2 in 2D), or from the bounding box."""
    reader.UpdatePipeline(t)
    info = reader.GetDataInformation()
    volume = reader.PointData["volume"] if "volume" in reader.PointData.keys() else None
    if volume is not None:
        vmax = volume.GetRange()[1]
        if vmax > 0:
            return math.sqrt(vmax)
    bounds = info.GetBounds()
    n = max(info.GetNumberOfPoints(), 1)
    return math.sqrt(max((bounds[1] - bounds[0]) * (bounds[3] - bounds[2]), 1e-12) / n)


def colour_range(pvs, args, panels, times):
    """The colour range: --range, else from 0 (velocity) or the smallest pressure to the
    largest value in the fluid of the states shown, over both runs."""
    if args.range:
        return tuple(args.range)
    lo, hi = None, None
    component = -1 if args.field == "velocity" else 0  # -1: magnitude
    for panel in panels:
        for t in sorted(set(state_time(panel.times, t) for t in times)):
            panel.fluid.UpdatePipeline(t)
            array = panel.fluid.PointData[args.field]
            if array is None:
                continue
            a, b = array.GetRange(component)
            if not (math.isfinite(a) and math.isfinite(b)):
                continue
            lo = a if lo is None else min(lo, a)
            hi = b if hi is None else max(hi, b)
    if lo is None:
        return (0.0, 1.0)
    if args.field == "velocity":
        lo = 0.0
    return (lo, hi if hi > lo else lo + 1e-12)


# The visible frame as multiples of the domain's width and height: room on the right for
# the colour bar and at the top for the labels.
FRAME_MARGIN = (1.35, 1.25)


def domain_bounds(panels):
    """The region to show: the union of the bounds of each run's first, middle and last
    states (walls included), so that moving bodies (the rotating square) stay in view."""
    lo, hi = [float("inf")] * 3, [float("-inf")] * 3
    for panel in panels:
        times = panel.times
        for t in sorted(set([times[0], times[len(times) // 2], times[-1]])):
            panel.reader.UpdatePipeline(t)
            b = panel.reader.GetDataInformation().GetBounds()
            for k in range(3):
                lo[k], hi[k] = min(lo[k], b[2 * k]), max(hi[k], b[2 * k + 1])
    return [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]


def choose_arrangement(args, bounds):
    """side-by-side or stacked: as asked, or (auto) the one showing the domain larger."""
    if args.arrange != "auto":
        return args.arrange
    w = max(bounds[1] - bounds[0], 1e-9)
    h = max(bounds[3] - bounds[2], 1e-9)
    W, H = float(args.size[0]), float(args.size[1])
    fit_w, fit_h = FRAME_MARGIN
    side = min(0.5 * W / (w * fit_w), H / (h * fit_h))
    stacked = min(W / (w * fit_w), 0.5 * H / (h * fit_h))
    return "side-by-side" if side >= stacked else "stacked"


class Scene(object):
    """Both panels in one layout, sharing the colour map and the camera."""

    def __init__(self, args, runs):
        import paraview.simple as pvs
        self.pvs = pvs
        self.args = args
        self.panels = [Panel(pvs, s, runs[s][0], args, runs[s][1]) for s in SCHEMES]
        self.bounds = domain_bounds(self.panels)
        self.arrangement = choose_arrangement(args, self.bounds)
        self.layout = pvs.CreateLayout("isph2 compare")
        if self.arrangement == "side-by-side":
            self.layout.SplitHorizontal(0, 0.5)
        else:
            self.layout.SplitVertical(0, 0.5)
        pvs.AssignViewToLayout(view=self.panels[0].view, layout=self.layout, hint=1)
        pvs.AssignViewToLayout(view=self.panels[1].view, layout=self.layout, hint=2)
        if hasattr(self.layout, "SeparatorWidth"):
            self.layout.SeparatorWidth = 2
            self.layout.SeparatorColor = [0.3, 0.3, 0.3]
        self.layout.SetSize(args.size[0], args.size[1])

        self.times = frame_times({p.scheme: p.times for p in self.panels}, args.every,
                                 args.max_frames)
        self.range = colour_range(pvs, args, self.panels, self.times)
        self.lut = self.colour_map()
        self.dx = particle_spacing(pvs, self.panels[0].reader, self.panels[0].times[0])
        self.frame_camera()

        self.clock = pvs.Text(Text="")
        clock_display = pvs.Show(self.clock, self.panels[0].view)
        clock_display.WindowLocation = "Upper Right Corner"
        clock_display.Color = [0.1, 0.1, 0.1]
        clock_display.FontSize = 26

    def panel_size(self):
        w, h = self.args.size
        return (0.5 * w, h) if self.arrangement == "side-by-side" else (w, 0.5 * h)

    def colour_map(self):
        pvs, args = self.pvs, self.args
        name = args.field
        # ColorBy first: it rescales the map to the data, which the fixed range replaces.
        for panel in self.panels:
            if args.field == "velocity":
                pvs.ColorBy(panel.fluid_display, ("POINTS", "velocity", "Magnitude"))
            else:
                pvs.ColorBy(panel.fluid_display, ("POINTS", "pressure"))
        lut = pvs.GetColorTransferFunction(name)
        if not lut.ApplyPreset(args.colormap, True):
            print("compare: colour map %r not found; using Viridis" % args.colormap)
            lut.ApplyPreset("Viridis (matplotlib)", True)
        if args.field == "velocity":
            lut.VectorMode = "Magnitude"
        lut.AutomaticRescaleRangeMode = "Never"
        lut.RescaleTransferFunction(self.range[0], self.range[1])
        pwf = pvs.GetOpacityTransferFunction(name)
        pwf.RescaleTransferFunction(self.range[0], self.range[1])
        for panel in self.panels:
            panel.fluid_display.LookupTable = lut
        bar = pvs.GetScalarBar(lut, self.panels[1].view)
        bar.Title = "speed [m/s]" if args.field == "velocity" else "pressure [Pa]"
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
        bar.TitleFontSize = 18
        bar.LabelFontSize = 16
        bar.WindowLocation = "Any Location"
        bar.Orientation = "Vertical"
        bar.Position = [0.86, 0.12]
        bar.ScalarBarLength = 0.6
        bar.RangeLabelFormat = "%-#.3g"
        bar.AddRangeLabels = 1
        bar.AutomaticLabelFormat = 1
        bar.Visibility = 1
        for panel in self.panels:  # the bar only in the right panel
            panel.fluid_display.SetScalarBarVisibility(panel.view, panel is self.panels[1])
        return lut

    def frame_camera(self):
        """Both views look at the whole tank (the first state's bounds, walls included),
        with room for the labels above and the colour bar on the right."""
        b = self.bounds
        w, h = max(b[1] - b[0], 1e-9), max(b[3] - b[2], 1e-9)
        pw, ph = self.panel_size()
        fit_w, fit_h = FRAME_MARGIN
        scale = 0.5 * max(h * fit_h, w * fit_w * ph / pw)  # half the visible height [m]
        pixels_per_metre = ph / (2.0 * scale)
        # Shift the domain left (room for the colour bar) and down (for the labels).
        cx = 0.5 * (b[0] + b[1]) + 0.5 * (fit_w - 1.0) * w * 0.5
        cy = 0.5 * (b[2] + b[3]) + 0.5 * (fit_h - 1.0) * h * 0.5
        point_size = max(1.0, 1.05 * self.dx * pixels_per_metre)
        for panel in self.panels:
            view = panel.view
            view.CameraPosition = [cx, cy, 10.0]
            view.CameraFocalPoint = [cx, cy, 0.0]
            view.CameraViewUp = [0.0, 1.0, 0.0]
            view.CameraParallelScale = scale
            for display in (panel.fluid_display, panel.walls_display):
                if display is not None:
                    display.PointSize = point_size
                    # Discs of diameter dx: neighbours touch. Larger, overlapping splats
                    # (at the same depth) make the pixels where they meet differ between
                    # OSMesa and Xvfb.
                    display.GaussianRadius = 0.5 * self.dx
            if panel.surface_display is not None:
                # In front of the fluid (the camera looks down -z), a third of its size.
                panel.surface_display.Position = [0.0, 0.0, 1e-3 * scale]
                panel.surface_display.PointSize = max(1.0, 0.4 * point_size)
                panel.surface_display.GaussianRadius = 0.25 * self.dx
        self.point_size = point_size
        self.pixels_per_metre = pixels_per_metre

    def render(self, t, png):
        """Renders frame time t into png; returns the state times shown per scheme."""
        shown = {}
        for panel in self.panels:
            shown[panel.scheme] = panel.set_time(t)
        self.clock.Text = "t = %.3f s" % t
        self.pvs.SaveScreenshot(png, self.layout, SaveAllViews=1,
                                ImageResolution=list(self.args.size))
        return shown

    def close(self):
        # Deleting the readers closes their HDF5 files before exit (no HDF5 noise).
        for panel in self.panels:
            for proxy in (panel.reader,):
                try:
                    self.pvs.Delete(proxy)
                except Exception:  # noqa: BLE001 (only tidying up)
                    pass


# --- video -------------------------------------------------------------------------------

def encode(args, frames_dir, count):
    ffmpeg = shutil.which("ffmpeg")
    if not ffmpeg:
        print("compare: ffmpeg not found (apt-get install ffmpeg): PNG frames only")
        return []
    pattern = os.path.join(frames_dir, "frame_%04d.png")
    outputs = []
    mp4 = os.path.join(args.out, "compare.mp4")
    command = [ffmpeg, "-y", "-loglevel", "error", "-framerate", str(args.fps), "-i", pattern,
               "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", mp4]
    if subprocess.call(command, env=child_env()) == 0:
        outputs.append(mp4)
    else:
        print("compare: ffmpeg could not write %s" % mp4)
    if not args.no_gif:
        gif = os.path.join(args.out, "compare.gif")
        graph = ("scale=%d:-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=diff[p];"
                 "[b][p]paletteuse=dither=bayer:bayer_scale=4" % args.gif_width)
        command = [ffmpeg, "-y", "-loglevel", "error", "-framerate", str(args.fps),
                   "-i", pattern, "-vf", graph, "-loop", "0", gif]
        if subprocess.call(command, env=child_env()) == 0:
            outputs.append(gif)
        else:
            print("compare: ffmpeg could not write %s" % gif)
    return outputs


# --- main --------------------------------------------------------------------------------

def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if not args.case and not (args.isph2_dir and args.conventional_dir) and not args.reuse:
        sys.exit("compare.py: give a case file, or --isph2-dir and --conventional-dir")
    os.makedirs(args.out, exist_ok=True)
    runs = prepare_runs(args)

    scene = Scene(args, runs)
    frames_dir = os.path.join(args.out, "frames")
    os.makedirs(frames_dir, exist_ok=True)
    for old in os.listdir(frames_dir):
        if old.startswith("frame_") and old.endswith(".png"):
            os.remove(os.path.join(frames_dir, old))
    ends = {p.scheme: p.times[-1] for p in scene.panels}
    last = max(ends.values())
    for scheme, (directory, rc) in runs.items():
        if rc == 3 or ends[scheme] < last - 1e-9:
            print("compare: %s ended at t = %.4f s%s%s" % (
                scheme, ends[scheme], " (numerical failure)" if rc == 3 else "",
                "; its panel keeps that state to t = %.4f s" % last
                if ends[scheme] < last - 1e-9 else ""), flush=True)
    print("compare: %d frames of %dx%d (%s), %s range %.4g to %.4g, rendering: %s" % (
        len(scene.times), args.size[0], args.size[1], scene.arrangement, args.field,
        scene.range[0], scene.range[1], os.environ.get("ISPH2_RENDER", "?")), flush=True)
    if args.style == "spheres" and os.environ.get("ISPH2_RENDER") == "osmesa":
        # Seen with ParaView 5.11 + OSMesa (Mesa 22.3): points rendered as spheres lose
        # fragments (all left of the view's centre with the light kit, all of them when
        # coloured by an array); plain VTK with the same window, and Xvfb, are fine.
        print("compare: WARNING: --style spheres renders incompletely under OSMesa; use "
              "--style gaussian (the default) or ISPH2_RENDER=xvfb", flush=True)

    start = time.time()
    records = []
    for k, t in enumerate(scene.times):
        frame_start = time.time()
        png = os.path.join(frames_dir, "frame_%04d.png" % k)
        shown = scene.render(t, png)
        seconds = time.time() - frame_start
        records.append({"frame": k, "time": t, "shown": shown, "seconds": seconds})
        print("frame %d/%d  t = %.4f s  (%s)  %.2f s" % (
            k + 1, len(scene.times), t,
            ", ".join("%s t = %.4f" % (s, shown[s]) for s in SCHEMES), seconds), flush=True)
    render_seconds = time.time() - start

    meta = {
        "size": args.size, "field": args.field, "range": list(scene.range),
        "arrangement": scene.arrangement,
        "colormap": args.colormap, "style": args.style, "dx": scene.dx,
        "point_size": scene.point_size, "render": os.environ.get("ISPH2_RENDER"),
        "runs": {s: {"dir": runs[s][0], "exit_code": runs[s][1], "last_time": ends[s],
                     "times": len(p.times)} for s, p in zip(SCHEMES, scene.panels)},
        "frames": records,
        "seconds_per_frame": render_seconds / max(len(records), 1),
    }
    lut_ends = [scene.lut.RGBPoints[1:4], scene.lut.RGBPoints[-3:]]
    meta["range_colours"] = [list(c) for c in lut_ends]
    with open(os.path.join(args.out, "compare.json"), "w") as f:
        json.dump(meta, f, indent=1)
    scene.close()
    print("compare: %d frames in %s, %.2f s per frame" % (
        len(records), frames_dir, meta["seconds_per_frame"]), flush=True)

    if not args.no_video and records:
        for path in encode(args, frames_dir, len(records)):
            print("compare: wrote %s" % path, flush=True)
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort.
    _rc = main()
    if _rc:
        sys.exit(_rc)
