#!/usr/bin/python3
"""Fluid particles farther than a distance from every other fluid particle, per frame of a run.

    /usr/bin/python3 scripts/isolated_particles.py OUT/particles.h5 --dx DX [--factor 2]
        [--times 0.2,0.5,1.0]

A measure of whether a surge tip stays one body or sprays (issue "I-SPH(2) stable at the
paper's own settings": count the fluid particles farther than 2 dx from every other). For each
frame (or the frames nearest to --times) it prints the time, that count, the fluid particle
count and the largest fluid x (the front of a dam break). Reads the run's H5Part file with
VTK's own reader; needs python3-paraview's vtkmodules and numpy (scripts/install-deps.sh).
Exit 2 on a missing file or bad option.
"""
import argparse
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkStaticPointLocator
from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOH5part import vtkH5PartReader


def isolated_count(points, distance):
    """Points whose nearest other point is farther than `distance` (a locator query each)."""
    if len(points) < 2:
        return len(points)
    xyz = np.zeros((len(points), 3))
    xyz[:, :2] = points
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(xyz, deep=True))
    data = vtkPolyData()
    data.SetPoints(vtk_points)
    locator = vtkStaticPointLocator()
    locator.SetDataSet(data)
    locator.BuildLocator()
    found = vtkIdList()
    isolated = 0
    for p in points:
        locator.FindPointsWithinRadius(distance, (p[0], p[1], 0.0), found)
        isolated += found.GetNumberOfIds() <= 1  # itself only
    return isolated


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("particles", help="a run's particles.h5")
    ap.add_argument("--dx", type=float, required=True, help="the run's particle spacing [m]")
    ap.add_argument("--factor", type=float, default=2.0,
                    help="isolated: no other fluid particle within factor x dx (default 2)")
    ap.add_argument("--times", help="comma-separated times [s]: the nearest frame of each")
    a = ap.parse_args()
    if not os.path.isfile(a.particles):
        ap.error("no file %s" % a.particles)
    if not (a.dx > 0 and a.factor > 0):
        ap.error("--dx and --factor must be positive (got %g, %g)" % (a.dx, a.factor))
    reader = vtkH5PartReader()
    reader.SetFileName(a.particles)
    reader.UpdateInformation()
    times = reader.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    if not times:
        sys.exit("scripts/isolated_particles.py: %s has no frames" % a.particles)
    frames = list(times)
    if a.times:
        try:
            wanted = [float(t) for t in a.times.split(",")]
        except ValueError:
            ap.error("--times %s: expected comma-separated numbers" % a.times)
        frames = [min(times, key=lambda t, w=w: abs(t - w)) for w in wanted]
    print("time [s], isolated (no fluid neighbour within %g dx), fluid particles, front x [m]"
          % a.factor)
    for t in frames:
        reader.UpdateTimeStep(t)
        out = reader.GetOutput()
        kind = vtk_to_numpy(out.GetPointData().GetArray("kind"))
        points = vtk_to_numpy(out.GetPoints().GetData())[:, :2][kind == 0]
        front = points[:, 0].max() if len(points) else float("nan")
        print("%.4f, %d, %d, %.4f" % (t, isolated_count(points, a.factor * a.dx), len(points),
                                      front))


if __name__ == "__main__":
    main()
