"""Checks that the main job wrote a .vtp with the detector's arrays and a PNG that is not
blank."""
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def check_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    assert data.GetNumberOfPoints() > 0, "no points in " + path
    for name in ("free_surface", "det_L", "lambda_min", "surface_normal"):
        assert data.GetPointData().GetArray(name) is not None, name + " missing in " + path
    fs = data.GetPointData().GetArray("free_surface")
    surface = sum(fs.GetValue(i) for i in range(fs.GetNumberOfTuples()))
    assert 0 < surface < data.GetNumberOfPoints(), surface
    print("%s: %d particles, %d on the surface" % (path, data.GetNumberOfPoints(), surface))


def main():
    vtp, png = sys.argv[1], sys.argv[2]
    for path in (vtp, png):
        assert os.path.isfile(path) and os.path.getsize(path) > 0, "missing " + path
    check_vtp(vtp)
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    n, comps = scalars.GetNumberOfTuples(), scalars.GetNumberOfComponents()
    assert dims[0] >= 100 and dims[1] >= 100, dims
    # Variance of the pixel intensities over a sparse sample of pixels.
    values = [sum(scalars.GetComponent(i, c) for c in range(min(3, comps)))
              for i in range(0, n, 7)]
    mean = sum(values) / len(values)
    variance = sum((v - mean) ** 2 for v in values) / len(values)
    distinct = len(set(values))
    print("%s: %dx%d, variance %.1f, %d distinct values" % (png, dims[0], dims[1], variance,
                                                           distinct))
    assert variance > 10.0 and distinct > 3, "the PNG looks blank"
    check_particles_drawn(scalars, dims, comps)
    return 0


def check_particles_drawn(scalars, dims, comps):
    """The particles themselves must be visible: a title and a legend alone pass the variance
    test. Counts interior-blue and surface-red pixels left of the legend (right 15 %)."""
    blue = red = total = 0
    for y in range(0, dims[1], 3):
        for x in range(0, int(0.85 * dims[0]), 3):
            i = y * dims[0] + x
            r, g, b = (scalars.GetComponent(i, c) for c in range(3))
            total += 1
            blue += b > r + 60 and b > 120
            red += r > b + 60 and r > 120
    print("particle pixels: %.1f %% blue (interior), %.1f %% red (surface)"
          % (100.0 * blue / total, 100.0 * red / total))
    assert comps >= 3, "not an RGB image"
    assert blue > 0.05 * total, "interior particles not drawn"
    assert red > 0.005 * total, "surface particles not drawn"


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
