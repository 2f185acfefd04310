"""The ParaView plugin loads in paraview.simple and its proxies run and chain."""
import sys

import isph2
from paraview import servermanager
import paraview.simple as pvs


def main():
    pvs.LoadPlugin(isph2.plugin_path(), ns=globals())
    plane = pvs.Plane(Origin=[0, 0, 0], Point1=[1.1, 0, 0], Point2=[0, 1.1, 0],
                        XResolution=11, YResolution=11)
    detector = ISPH2FreeSurfaceDetector(Input=plane, ParticleSpacing=0.1)  # noqa: F821
    assert detector.Kernel == "wendland_c2", detector.Kernel
    assert detector.Method == "marrone+det", detector.Method
    detector.Kernel = "cubic_spline"
    detector.Kernel = "wendland_c2"
    pvs.UpdatePipeline(proxy=detector)
    data = servermanager.Fetch(detector)
    assert data.GetNumberOfPoints() == 144, data.GetNumberOfPoints()
    for array in ("free_surface", "det_L", "lambda_min", "surface_normal"):
        assert data.GetPointData().GetArray(array) is not None, array
    algorithm = detector.GetClientSideObject()
    assert algorithm.GetClassName() == "vtkISPH2FreeSurfaceDetector"
    assert algorithm.GetSurfaceCount() == 44, algorithm.GetSurfaceCount()
    assert algorithm.GetKernelAsString() == "wendland_c2"

    derivs = ISPH2Derivatives(Input=detector, ParticleSpacing=0.1,  # noqa: F821
                              InputArray=["POINTS", "det_L"], Operator="corrected")
    pvs.UpdatePipeline(proxy=derivs)
    data = servermanager.Fetch(derivs)
    for array in ("det_L_gradient", "det_L_hessian", "det_L_laplacian", "free_surface"):
        assert data.GetPointData().GetArray(array) is not None, array
    assert derivs.GetClientSideObject().GetOperatorAsString() == "corrected"
    print("plugin proxies ok")
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
