"""Detector -> SaveData (.vtp, inline binary) -> read back with the right arrays."""
import os
import sys

import isph2
from paraview import servermanager
import paraview.simple as pvs


def main():
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "detector.vtp")
    isph2.load_plugin(ns=globals())
    plane = pvs.Plane(Origin=[0, 0, 0], Point1=[0.9, 0, 0], Point2=[0, 0.9, 0], XResolution=9, YResolution=9)
    detector = ISPH2FreeSurfaceDetector(Input=plane, ParticleSpacing=0.1)  # noqa: F821
    # Inline binary: appended XML cannot be read back with Debian's expat (docs/environment.md).
    pvs.SaveData(path, proxy=detector, DataMode="Binary")
    with open(path, "rb") as f:
        head = f.read()
    assert b"AppendedData" not in head, "the .vtp has appended data"
    assert b'format="binary"' in head, "the .vtp is not inline binary"

    data = servermanager.Fetch(pvs.XMLPolyDataReader(FileName=[path]))
    assert data.GetNumberOfPoints() == 100, data.GetNumberOfPoints()
    fs = data.GetPointData().GetArray("free_surface")
    assert fs is not None
    assert sum(fs.GetValue(i) for i in range(100)) == 36
    normal = data.GetPointData().GetArray("surface_normal")
    assert normal is not None and normal.GetNumberOfComponents() == 3
    for array in ("det_L", "lambda_min"):
        assert data.GetPointData().GetArray(array) is not None, array
    assert data.GetFieldData().GetArray("surface_count").GetValue(0) == 36
    print("saved and read back %s" % path)
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
