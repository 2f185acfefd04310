"""The state proxies in paraview.simple: ISPH2Source -> ISPH2Step -> ISPH2PressureVisualiser,
time steps seen by the time keeper, the client-side objects, both visualiser ports."""
import sys

import isph2
import paraview.simple as pvs


def main():
    isph2.load_plugin(ns=globals())
    source = ISPH2Source(CaseFile="hydrostatic", ParticleSpacing=0.05)  # noqa: F821
    assert source.SchemePreset == "case", source.SchemePreset
    step = ISPH2Step(Input=source, OutputInterval=0.05, EndTime=0.1)  # noqa: F821
    assert step.SurfaceMethod == "case", step.SurfaceMethod
    step.UpdatePipelineInformation()
    assert [round(t, 9) for t in step.TimestepValues] == [0.0, 0.05, 0.1], step.TimestepValues
    assert [round(t, 9) for t in pvs.GetTimeKeeper().TimestepValues] == [0.0, 0.05, 0.1]

    step.UpdatePipeline(time=0.05)
    step.UpdatePipeline(time=0.1)
    algo = step.GetClientSideObject()
    assert algo.GetClassName() == "vtkISPH2Step"
    assert algo.GetNumberOfStepsTaken() == 100, algo.GetNumberOfStepsTaken()
    state = algo.GetOutputDataObject(0)
    assert state.GetNumberOfPoints() == 156, state.GetNumberOfPoints()
    assert abs(state.GetFieldData().GetArray("time").GetValue(0) - 0.1) < 1e-9
    step.UpdatePipeline(time=0.05)
    hits = algo.GetNumberOfCacheHits()
    assert algo.GetNumberOfStepsTaken() == 100 and hits == 1, (algo.GetNumberOfStepsTaken(), hits)

    step.SurfaceMethod = "det"  # a scheme part: the run restarts
    step.UpdatePipeline(time=0.05)
    assert algo.GetNumberOfRestarts() == 2, algo.GetNumberOfRestarts()
    assert algo.GetSurfaceMethodAsString() == "det"

    vis = ISPH2PressureVisualiser(Input=step, Resolution=[40, 30])  # noqa: F821
    vis.UpdatePipeline(time=0.05)
    v = vis.GetClientSideObject()
    image, isobars = v.GetOutputDataObject(0), v.GetOutputDataObject(1)
    assert image.GetDimensions() == (40, 30, 1), image.GetDimensions()
    for name in ("pressure", "fluid_mask", "shepard_sum", "pressure_normalised",
                 "hydrostatic_deviation"):
        assert image.GetPointData().GetArray(name) is not None, name
    assert isobars.GetNumberOfCells() > 0
    contour = pvs.Contour(Input=pvs.OutputPort(vis, 1), ContourBy=["POINTS", "pressure"],
                          Isosurfaces=[1000.0])
    contour.UpdatePipeline(time=0.05)
    print("state proxies ok")
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main()
    if _rc:
        sys.exit(_rc)
