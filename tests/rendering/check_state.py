"""Loads a compare.py state (compare.pvsm) in pvbatch and checks it: two render views in one
layout, two H5Part readers on files that exist, the animation on the runs' output times at
the last frame's time (compare.json)."""
import json
import os
import sys

from paraview.simple import GetAnimationScene, GetLayouts, GetSources, GetViews, LoadState


def main():
    state, meta_path = sys.argv[1:3]
    with open(meta_path) as f:
        meta = json.load(f)
    LoadState(state)
    views = [v for v in GetViews() if v.GetXMLName() == "RenderView"]
    readers = [s for (name, _), s in GetSources().items() if s.GetXMLName() == "H5PartReader"]
    problems = []
    if len(GetLayouts()) != 1 or len(views) != 2:
        problems.append("%d layouts, %d render views (expected 1 and 2)" % (
            len(GetLayouts()), len(views)))
    files = [r.FileName for r in readers]
    if len(files) != 2 or not all(os.path.isfile(f) for f in files):
        problems.append("readers on %s" % files)
    last = meta["frames"][-1]["time"]
    t = GetAnimationScene().AnimationTime
    if abs(t - last) > 1e-9 * max(1.0, abs(last)):
        problems.append("animation time %r, last frame %r" % (t, last))
    if problems:
        print("FAIL: %s: %s" % (state, "; ".join(problems)))
        sys.exit(1)
    print("state ok: 2 views, readers %s, t = %g" % (files, t))


main()
