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
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
# pvbatch does not put the script's directory on sys.path.
if HERE not in sys.path:
    sys.path.insert(0, HERE)
from compare_scene import SCHEMES, Scene  # noqa: E402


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
    p.add_argument("--exit-code", action="append", default=[], metavar="SCHEME=N",
                   help="the exit code of a run given by --isph2-dir/--conventional-dir "
                   "(3: its panel is marked as stopped by a numerical failure)")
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
    p.add_argument("--field", choices=["velocity", "pressure", "pressure-image"],
                   default="velocity",
                   help="colour the particles by velocity magnitude or pressure, or show "
                   "the pressure visualiser's field (pressure interpolated onto an "
                   "image, masked outside the fluid, with isobars; ISPH2 plugin) "
                   "(default: %(default)s)")
    p.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   help="colour range, the same for both panels (default: 0 to the "
                   "largest speed, or the pressure range, of the fluid in the frames of "
                   "either run)")
    p.add_argument("--colormap", default="Turbo",
                   help="ParaView colour-map preset (default: %(default)s)")
    p.add_argument("--style", choices=["auto", "gaussian", "points", "spheres"],
                   default="auto",
                   help="particles as Point Gaussian splats shaded as spheres, flat "
                   "points, or points rendered as spheres; auto: splats when a particle "
                   "is at least 6 pixels wide, else flat points (default: %(default)s; "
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
    p.add_argument("--state", action="store_true",
                   help="also save the scene as OUT/compare.pvsm, a ParaView state: in a "
                   "desktop ParaView with the ISPH2 plugin loaded, File > Load State gives "
                   "the same two views at the last frame's time")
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
    elif rc == 130:
        print("compare: WARNING: the %s run was interrupted (exit code 130); the states it "
              "wrote are shown" % scheme, flush=True)
    return rc


def prepare_runs(args):
    """{scheme: (directory, exit code or None when read)}."""
    given = {"isph2": args.isph2_dir, "conventional": args.conventional_dir}
    codes = {}
    for item in args.exit_code:
        scheme, _, code = item.partition("=")
        if scheme not in SCHEMES or not code.lstrip("-").isdigit():
            sys.exit("compare.py: --exit-code %r: expected isph2=N or conventional=N" % item)
        codes[scheme] = int(code)
    runs = {}
    for scheme in SCHEMES:
        if given[scheme]:
            runs[scheme] = (given[scheme], codes.get(scheme))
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
    if args.state:
        # The animation scene, not the frames' fixed view times, drives a loaded state:
        # on the runs' output times, at the last frame; the clock text would not follow it.
        animation = scene.pvs.GetAnimationScene()
        animation.UpdateAnimationUsingDataTimeSteps()
        animation.AnimationTime = scene.times[-1] if scene.times else 0.0
        scene.clock.Text = ""
        state = os.path.join(args.out, "compare.pvsm")
        scene.pvs.SaveState(state)
        print("compare: wrote %s" % state, flush=True)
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
