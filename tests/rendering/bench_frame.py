"""Seconds per frame of pvpython/compare.py's scene: renders one frame time N times and
reports the mean (the first frame, which compiles the shaders, is timed separately).

    build/bin/isph2-pvbatch tests/rendering/bench_frame.py RUN_DIR [N] [compare.py options]

RUN_DIR (an `isph2 run` output) is shown in both panels. Frames alternate between its
output times (reading and filtering the particles each frame, as an animation does);
with --same they repeat one time (drawing and writing the PNG only). Example, 40,000 particles at
1280x720 (the rotating square's initial state):
    build/bin/isph2 run cases/rotating_square.toml --until 0.0002 --out out/rs40k
    env -u DISPLAY build/bin/isph2-pvbatch tests/rendering/bench_frame.py out/rs40k 20
    ISPH2_RENDER=xvfb build/bin/isph2-pvbatch tests/rendering/bench_frame.py out/rs40k 20
"""
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir,
                                os.pardir, "pvpython"))
import compare  # noqa: E402  (parse_args, prepare_runs)
import compare_scene  # noqa: E402


def main():
    argv = sys.argv[1:]
    # --same: render the same time every frame (drawing and PNG only, no data update).
    same = "--same" in argv
    argv = [a for a in argv if a != "--same"]
    run_dir = argv[0]
    n = int(argv[1]) if len(argv) > 1 else 10
    out = tempfile.mkdtemp(prefix="isph2-bench-")
    args = compare.parse_args(["--isph2-dir", run_dir, "--conventional-dir", run_dir,
                               "--out", out] + argv[2:])
    start = time.time()
    scene = compare_scene.Scene(args, compare.prepare_runs(args))
    setup = time.time() - start
    t = scene.times[0]
    png = os.path.join(out, "frame.png")
    start = time.time()
    scene.render(t, png)
    first = time.time() - start
    points = sum(p.reader.GetDataInformation().GetNumberOfPoints() for p in scene.panels)
    times = []
    for k in range(n):
        # Alternate the time so that every frame really re-renders.
        start = time.time()
        scene.render(t if same else scene.times[(k + 1) % len(scene.times)], png)
        times.append(time.time() - start)
    mean = sum(times) / len(times)
    print("bench: %s, %dx%d, %d particles in both panels, style %s, %s: setup %.2f s, "
          "first frame %.2f s, then %.3f s per frame (min %.3f, max %.3f, %d frames)" % (
              os.environ.get("ISPH2_RENDER", "?"), args.size[0], args.size[1], points,
              args.style, "same time" if same else "alternating times", setup, first,
              mean, min(times), max(times), n))
    scene.close()
    return 0


if __name__ == "__main__":
    _rc = main()
    if _rc:
        sys.exit(_rc)
