"""`import isph2` works in this interpreter; the classes chain with stock VTK filters."""
import sys

import isph2
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkPlaneSource


def main():
    for name in ("vtkISPH2FreeSurfaceDetector", "vtkISPH2Derivatives"):
        obj = getattr(isph2, name)()
        assert obj.GetClassName() == name, obj.GetClassName()
        assert obj.IsA("vtkPolyDataAlgorithm")

    # A 10 x 10 lattice of plane points, spacing 0.1, fed by a stock VTK source.
    plane = vtkPlaneSource()
    plane.SetOrigin(0, 0, 0)
    plane.SetPoint1(0.9, 0, 0)
    plane.SetPoint2(0, 0.9, 0)
    plane.SetResolution(9, 9)
    detector = isph2.vtkISPH2FreeSurfaceDetector()
    detector.SetInputConnection(plane.GetOutputPort())
    detector.SetParticleSpacing(0.1)
    detector.Update()
    out = detector.GetOutput()
    assert isinstance(out, vtkPolyData)
    assert out.GetNumberOfPoints() == 100, out.GetNumberOfPoints()
    assert detector.GetSurfaceCount() == 36, detector.GetSurfaceCount()
    for array in ("free_surface", "det_L", "lambda_min", "surface_normal"):
        assert out.GetPointData().GetArray(array) is not None, array
    plugin = isph2.plugin_path()
    print("%s: import isph2 ok (%s), plugin %s" % (sys.executable, isph2.__file__, plugin))
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
