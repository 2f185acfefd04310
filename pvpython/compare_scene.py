"""The scene of pvpython/compare.py: two panels (I-SPH(2), conventional ISPH) in one
ParaView layout, synchronised in time, sharing a colour map and a camera.

Scene(args, runs) builds it from compare.py's parsed arguments and {scheme: (output
directory, exit code)}; Scene.render(t, png) writes the frame at time t. Kept apart from
compare.py (running, encoding, the command line) so that tests/rendering/bench_frame.py
can time frames with it.
"""
import math
import os

SCHEMES = ("isph2", "conventional")
LABELS = {"isph2": "I-SPH(2)", "conventional": "conventional ISPH"}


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
        self.image = self.image_display = self.isobars_display = None
        if args.field == "pressure-image":
            # The pressure visualiser (ISPH2 plugin): particle pressure interpolated onto
            # an image, masked outside the fluid, with isobars on its second port. Its
            # bounds, resolution and smoothing length are set once dx is known.
            self.image = pvs.ISPH2PressureVisualiser(
                Input=self.reader,
                SmoothingLength=1.3 * particle_spacing(pvs, self.reader, self.times[0]))
            self.image_display = pvs.Show(pvs.OutputPort(self.image, 0), view)
            self.image_display.SetRepresentationType("Slice")
            self.isobars_display = pvs.Show(pvs.OutputPort(self.image, 1), view)
            self.isobars_display.ColorArrayName = ["POINTS", ""]
            self.isobars_display.AmbientColor = self.isobars_display.DiffuseColor = \
                [0.1, 0.1, 0.1]
            self.isobars_display.LineWidth = 1.5
            self.fluid_display.Visibility = 0
        self.walls_display = None
        if not args.no_walls:
            self.walls = pvs.Threshold(Input=self.reader, Scalars=["POINTS", "kind"])
            set_threshold(self.walls, 0.5, 1e9)
            self.walls_display = pvs.Show(self.walls, view)
            self.walls_display.ColorArrayName = ["POINTS", ""]
            self.walls_display.AmbientColor = self.walls_display.DiffuseColor = \
                [0.70, 0.70, 0.70]
        self.surface_display = None
        if args.free_surface:
            self.surface = pvs.Threshold(Input=self.fluid, Scalars=["POINTS", "free_surface"])
            set_threshold(self.surface, 0.5, 1e9)
            self.surface_display = pvs.Show(self.surface, view)
            self.surface_display.ColorArrayName = ["POINTS", ""]
            # White: the one colour the colour maps and the walls do not use.
            self.surface_display.AmbientColor = self.surface_display.DiffuseColor = \
                [1.0, 1.0, 1.0]
        self.apply_style("gaussian" if args.style == "auto" else args.style)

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

    def apply_style(self, style):
        """Particles as splats, flat points or spheres; walls and surface marks flat."""
        style_points(self.fluid_display, style)
        for display in (self.walls_display, self.surface_display):
            if display is not None:
                style_points(display, style)
                if style == "gaussian":
                    display.ShaderPreset = "Plain circle"  # flat: background, marks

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


def array_name(args):
    """The particle array coloured: velocity (magnitude) or pressure."""
    return "velocity" if args.field == "velocity" else "pressure"


def colour_range(pvs, args, panels, times):
    """The colour range: --range, else from 0 (velocity) or the smallest pressure to the
    largest value in the fluid of the states shown, over both runs."""
    if args.range:
        return tuple(args.range)
    lo, hi = None, None
    component = -1 if args.field == "velocity" else 0  # -1: magnitude
    name = array_name(args)
    for panel in panels:
        for t in sorted(set(state_time(panel.times, t) for t in times)):
            panel.fluid.UpdatePipeline(t)
            array = panel.fluid.PointData[name]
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
# --style auto: Point Gaussian splats from this many pixels per particle spacing up.
AUTO_SPLAT_PIXELS = 6.0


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
        if args.field == "pressure-image":
            import isph2
            isph2.load_plugin()  # the ISPH2PressureVisualiser proxy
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
        if args.style == "auto":
            # Splats of a few pixels alias into a moire of gaps: below AUTO_SPLAT_PIXELS
            # per dx, flat square points tile the fluid instead.
            args.style = "gaussian" if self.point_size >= AUTO_SPLAT_PIXELS else "points"
            for panel in self.panels:
                panel.apply_style(args.style)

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
        name = array_name(args)
        # ColorBy first: it rescales the map to the data, which the fixed range replaces.
        for panel in self.panels:
            if args.field == "velocity":
                pvs.ColorBy(panel.fluid_display, ("POINTS", "velocity", "Magnitude"))
            else:
                pvs.ColorBy(panel.fluid_display, ("POINTS", "pressure"))
            if panel.image_display is not None:
                pvs.ColorBy(panel.image_display, ("POINTS", "pressure"))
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
        lut.NanColor = [1.0, 1.0, 1.0]  # the visualiser's mask: no fluid
        for panel in self.panels:
            panel.fluid_display.LookupTable = lut
            if panel.image_display is not None:
                panel.image_display.LookupTable = lut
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
            display = panel.image_display or panel.fluid_display
            display.SetScalarBarVisibility(panel.view, panel is self.panels[1])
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
        if self.args.style in ("points", "auto") and point_size < AUTO_SPLAT_PIXELS:
            point_size = math.ceil(point_size)  # whole pixels: flat points tile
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
            if panel.image is not None:
                panel.image.Bounds = [b[0], b[1], b[2], b[3]]
                # About two pixels a cell, at most 800 cells a side.
                panel.image.Resolution = [
                    max(20, min(800, int(w * pixels_per_metre / 2))),
                    max(20, min(800, int(h * pixels_per_metre / 2)))]
                panel.image.SmoothingLength = 1.3 * self.dx
                # Image behind the walls, isobars in front of it.
                panel.image_display.Position = [0.0, 0.0, -1e-3 * scale]
                panel.isobars_display.Position = [0.0, 0.0, 1e-3 * scale]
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
