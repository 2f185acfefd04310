"""Checks what the pvpython pipeline scripts wrote: the .vtp series and the H5Part file of
run_case.py read back through ParaView's readers with every time step and the contract's
arrays, and the CSV of extract_observables.py agrees with the core's observables.

    check_pipeline_outputs.py OUT_DIR
"""
import csv
import json
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkDataObject
import paraview.simple as pvs

ARRAYS = ("velocity", "pressure", "density", "volume", "mass", "kind", "free_surface",
          "det_L", "lambda_min", "surface_normal")


def check_state(data, what):
    assert data.GetNumberOfPoints() == 156, (what, data.GetNumberOfPoints())
    for name in ARRAYS:
        assert data.GetPointData().GetArray(name) is not None, (what, name)


def at_time(proxy, t):
    """The proxy's output at time t (Fetch would update at the time keeper's time)."""
    proxy.UpdatePipeline(time=t)
    return proxy.GetClientSideObject().GetOutputDataObject(0)


def check_vtp_series(out):
    path = os.path.join(out, "run_vtp", "hydrostatic.vtp.series")
    with open(path) as f:
        files = json.load(f)["files"]
    assert [round(e["time"], 9) for e in files] == [0.0, 0.05, 0.1], files
    for e in files:
        with open(os.path.join(out, "run_vtp", e["name"]), "rb") as f:
            assert b"AppendedData" not in f.read(), e["name"]
    reader = pvs.OpenDataFile(path)
    assert [round(t, 9) for t in reader.TimestepValues] == [0.0, 0.05, 0.1], \
        reader.TimestepValues
    data = at_time(reader, reader.TimestepValues[-1])
    check_state(data, "vtp")
    assert abs(data.GetFieldData().GetArray("time").GetValue(0) - 0.1) < 1e-9


def check_h5part(out):
    path = os.path.join(out, "run_h5part", "hydrostatic.h5part")
    reader = pvs.H5PartReader(FileName=path)
    reader.UpdatePipelineInformation()
    assert len(reader.TimestepValues) == 3, reader.TimestepValues
    data = at_time(reader, reader.TimestepValues[-1])
    assert data.GetNumberOfPoints() == 156, data.GetNumberOfPoints()
    assert data.GetPointData().GetArray("pressure") is not None
    # A state read back is a valid ISPH2Step input (the case from CaseFile).
    import isph2
    isph2.load_plugin(ns=globals())
    step = ISPH2Step(Input=reader, CaseFile="hydrostatic",  # noqa: F821
                     Settings=["resolution.dx=0.05"])
    # The step asks its input for no time, so the reader gives the frame it has: the step
    # starts from that frame's time (the reader's DATA_TIME_STEP).
    start = step.GetClientSideObject()
    state = at_time(step, 0.2)
    t0 = start.GetInputDataObject(0, 0).GetInformation().Get(
        vtkDataObject.DATA_TIME_STEP())
    check_state(state, "step on H5PartReader")
    assert abs(state.GetFieldData().GetArray("time").GetValue(0) - 0.2) < 1e-9, t0
    taken = start.GetNumberOfStepsTaken()
    assert taken == round((0.2 - t0) / 1e-3), (t0, taken)


def check_observables(out):
    with open(os.path.join(out, "observables_pv.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 5, len(rows)
    for r in rows:
        # Stock filters and the core's observables measure the same maximum speed.
        assert abs(float(r["max_speed"]) - float(r["core_max_speed"])) <= 1e-12, r
        # Still water: the probe at mid-depth sees rho g (H - y) within 20% at dx = 5 cm.
        assert abs(float(r["probe_pressure"]) - 1471.5) < 0.2 * 1471.5, r
        assert float(r["max_speed"]) < float(r["core_speed_limit"]), r


def main():
    out = sys.argv[1]
    check_vtp_series(out)
    check_h5part(out)
    check_observables(out)
    print("pipeline outputs ok")
    return 0


if __name__ == "__main__":
    _rc = main()
    if _rc:
        sys.exit(_rc)
