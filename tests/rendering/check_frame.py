"""Checks a frame of pvpython/compare.py: size, not blank, both panels present, the
colour range as asked, the renderer used; optionally that it matches a reference frame
(the same scene under another renderer) within a tolerance.

    check_frame.py FRAME.png COMPARE.json --size W H [--range MIN MAX] [--render osmesa]
                   [--reference OTHER.png] [--video]
"""
import argparse
import json
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader


def load(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    comps = scalars.GetNumberOfComponents()
    # Rows bottom-up, as VTK stores them; a flat list of (r, g, b).
    pixels = [scalars.GetTuple(i)[:3] for i in range(w * h)]
    assert comps >= 3, "not an RGB image: %s" % path
    return w, h, pixels


def saturated(p):
    """A colour of the colour map, not the white background, grey walls or black text."""
    return max(p) - min(p) > 60


def panels(w, h, arrangement):
    """Pixel-index predicates of the two panels (first = I-SPH(2): left or top)."""
    if arrangement == "side-by-side":
        return [lambda i: (i % w) < w // 2, lambda i: (i % w) >= w // 2]
    return [lambda i: (i // w) >= h // 2, lambda i: (i // w) < h // 2]  # rows bottom-up


def main():
    p = argparse.ArgumentParser()
    p.add_argument("frame")
    p.add_argument("meta")
    p.add_argument("--size", type=int, nargs=2, required=True)
    p.add_argument("--range", type=float, nargs=2,
                   help="the range compare.py was given (default: any, as recorded)")
    p.add_argument("--render")
    p.add_argument("--reference")
    p.add_argument("--video", action="store_true")
    args = p.parse_args()

    with open(args.meta) as f:
        meta = json.load(f)
    w, h, pixels = load(args.frame)
    print("%s: %d x %d, arrangement %s, rendered with %s" % (
        args.frame, w, h, meta["arrangement"], meta["render"]))
    assert [w, h] == args.size, "size %dx%d, asked %s" % (w, h, args.size)

    # Not blank: many distinct colours and some spread.
    step = 7
    sample = [sum(pixels[i]) for i in range(0, w * h, step)]
    mean = sum(sample) / len(sample)
    variance = sum((v - mean) ** 2 for v in sample) / len(sample)
    distinct = len(set(pixels[i] for i in range(0, w * h, step)))
    print("variance %.1f, %d distinct colours" % (variance, distinct))
    assert variance > 10.0 and distinct > 20, "the frame looks blank"

    # Both panels present: each has particles in colour-map colours.
    counts = []
    for inside in panels(w, h, meta["arrangement"]):
        counts.append(sum(1 for i in range(0, w * h, 3) if inside(i) and saturated(pixels[i])))
    print("coloured pixels per panel (1 in 3 sampled): %s" % counts)
    assert min(counts) > 50, "a panel has no coloured particles: %s" % counts

    # The colour range as set: recorded, and both ends of the map drawn (the colour bar).
    if args.range:
        assert abs(meta["range"][0] - args.range[0]) < 1e-12 and \
            abs(meta["range"][1] - args.range[1]) < 1e-12, meta["range"]
    print("colour range %s" % meta["range"])
    for end in meta["range_colours"]:
        target = [255.0 * c for c in end]
        best = min(max(abs(p[c] - target[c]) for c in range(3)) for p in pixels)
        print("colour-map end %s: closest pixel within %d" % ([round(t) for t in target], best))
        assert best <= 24, "colour-map end %s not in the frame" % target

    if args.render:
        assert meta["render"] == args.render, "rendered with %s, expected %s" % (
            meta["render"], args.render)
    if args.video:
        for name in ("compare.mp4",):
            path = os.path.join(os.path.dirname(args.meta), name)
            assert os.path.isfile(path) and os.path.getsize(path) > 1000, "no " + path
            print("%s: %d bytes" % (path, os.path.getsize(path)))

    if args.reference:
        rw, rh, ref = load(args.reference)
        assert (rw, rh) == (w, h), "reference size %dx%d" % (rw, rh)
        diffs = [max(abs(a[c] - b[c]) for c in range(3)) for a, b in zip(pixels, ref)]
        mean_diff = sum(diffs) / len(diffs)
        big = sum(1 for d in diffs if d > 32) / float(len(diffs))
        print("against %s: mean difference %.3f, %.4f%% of pixels differ by more than 32, "
              "largest %d" % (args.reference, mean_diff, 100 * big, max(diffs)))
        assert mean_diff < 1.0 and big < 0.005, "the frames differ"
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
