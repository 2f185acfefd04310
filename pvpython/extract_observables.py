"""Extracts observables of an isph2 run with stock ParaView filters, over every output
time: Threshold (fluid particles, kind = 0) -> Calculator (speed = mag(velocity)) ->
PlotDataOverTime (max speed, mean pressure), and ProbeLocation on the
ISPH2PressureVisualiser image (the interpolated pressure at a point). Writes a CSV with
those columns and, for comparison, the core's own observables that ISPH2Step puts in its
field data, prefixed core_ (e.g. core_p_bottom for the hydrostatic case).

    build/bin/isph2-pvpython pvpython/extract_observables.py hydrostatic --dx 0.05 \\
        --until 0.5 --probe 0.25 0.15 --csv out/observables_pv.csv
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import isph2_pipeline  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Extract observables of an isph2 run with stock ParaView filters "
        "(Threshold, Calculator, PlotDataOverTime, ProbeLocation) into a CSV.")
    isph2_pipeline.add_case_arguments(p)
    p.add_argument("--probe", type=float, nargs=2, metavar=("X", "Y"),
                   help="pressure probe point [m] (default: the centre of the fluid)")
    p.add_argument("--csv", default="observables_pv.csv",
                   help="output CSV (default: %(default)s)")
    return p.parse_args(argv)


def column(table, name):
    a = table.GetRowData().GetArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())] if a else None


def fetch_table(proxy, pvs):
    """The first table of a PlotDataOverTime output (a multiblock of tables)."""
    from paraview import servermanager
    data = servermanager.Fetch(proxy)
    return data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data


def fluid_statistics(step, pvs):
    fluid = pvs.Threshold(Input=step, Scalars=["POINTS", "kind"], LowerThreshold=-0.5,
                          UpperThreshold=0.5, ThresholdMethod="Between")
    speed = pvs.Calculator(Input=fluid, ResultArrayName="speed", Function="mag(velocity)")
    over_time = pvs.PlotDataOverTime(Input=speed, OnlyReportSelectionStatistics=1)
    return fetch_table(over_time, pvs)


def probe_pressure(step, at, pvs, ns):
    image = ns["ISPH2PressureVisualiser"](Input=step, Resolution=[101, 101])
    probe = pvs.ProbeLocation(Input=image, ProbeType="Fixed Radius Point Source")
    probe.ProbeType.Center = [at[0], at[1], 0.0]
    probe.ProbeType.NumberOfPoints = 1
    probe.ProbeType.Radius = 0.0
    return fetch_table(pvs.PlotDataOverTime(Input=probe, OnlyReportSelectionStatistics=1), pvs)


def core_observables(step, times):
    """The core's observables from the step's field data, at each time."""
    rows = []
    for t in times:
        fd = isph2_pipeline.state_at(step, t).GetFieldData()
        skip = {"time", "step", "dt", "particle_spacing", "smoothing_length",
                "reference_density", "gravity"}
        rows.append({fd.GetArrayName(i): fd.GetArray(i).GetValue(0)
                     for i in range(fd.GetNumberOfArrays())
                     if fd.GetArray(i) is not None and fd.GetArrayName(i) not in skip})
    return rows


def main(argv):
    args = parse_args(argv)
    import paraview.simple as pvs
    source, step = isph2_pipeline.make_pipeline(args, globals())
    times = list(step.TimestepValues)
    if not times:
        source.UpdatePipeline()
        return 2
    at = args.probe
    if at is None:
        b = isph2_pipeline.state_at(step, times[0]).GetBounds()
        at = (0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]))
    stats = fluid_statistics(step, pvs)
    probe = probe_pressure(step, at, pvs, globals())
    core = core_observables(step, times)
    header = (["time", "max_speed", "mean_pressure", "probe_pressure"] +
              ["core_" + k for k in sorted(core[0])])
    columns = [column(stats, "Time"), column(stats, "max(speed)"),
               column(stats, "avg(pressure)"), column(probe, "avg(pressure)")]
    if any(c is None or len(c) != len(times) for c in columns):
        print("extract_observables: PlotDataOverTime gave no complete columns",
              file=sys.stderr)
        return 1
    isph2_pipeline.ensure_dir(os.path.dirname(os.path.abspath(args.csv)))
    with open(args.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for i in range(len(times)):
            w.writerow([c[i] for c in columns] + [core[i][k] for k in sorted(core[0])])
    print("extract_observables: %d times, probe at (%g, %g) -> %s"
          % (len(times), at[0], at[1], args.csv))
    return 0


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main(sys.argv[1:])
    if _rc:
        sys.exit(_rc)
