"""Runs an isph2 case through the ParaView pipeline (ISPH2Source -> ISPH2Step) and writes
every output time: a .vtp series (inline binary, with a .vtp.series index ParaView opens
as one time series) or one H5Part file (ParaView's H5PartReader reads it).

    build/bin/isph2-pvpython pvpython/run_case.py hydrostatic --dx 0.02 --until 1 --out out/

Exit codes as `isph2 run`: 0 done, 2 bad case, 3 numerical failure (the last good state
is written).
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import isph2_pipeline  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Run an isph2 case through the ParaView pipeline and write its output "
        "times as a .vtp series or an H5Part file.")
    isph2_pipeline.add_case_arguments(p)
    p.add_argument("--format", choices=["vtp", "h5part"], default="vtp",
                   help="output format (default: %(default)s)")
    p.add_argument("--out", default="out", help="output directory (default: %(default)s)")
    p.add_argument("--name", default="",
                   help="base name of the output files (default: the case name)")
    return p.parse_args(argv)


class VtpSeries:
    """NAME_0000.vtp, ... (inline binary: appended XML does not read back here) and
    NAME.vtp.series."""

    def __init__(self, out, name):
        self.out, self.name, self.files = out, name, []

    def write(self, data, t):
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        file = "%s_%04d.vtp" % (self.name, len(self.files))
        w = vtkXMLPolyDataWriter()
        w.SetFileName(os.path.join(self.out, file))
        w.SetInputData(data)
        w.SetDataModeToBinary()
        if not w.Write():
            raise RuntimeError("cannot write " + file)
        self.files.append({"name": file, "time": t})

    def close(self):
        path = os.path.join(self.out, self.name + ".vtp.series")
        with open(path, "w") as f:
            json.dump({"file-series-version": "1.0", "files": self.files}, f, indent=1)
        return path


class H5PartFile:
    """NAME.h5part through the core's H5Part writer (the same layout as isph2 run)."""

    def __init__(self, out, name):
        import isph2
        self.path = os.path.join(out, name + ".h5part")
        self.writer = isph2.vtkISPH2H5PartWriter()
        self.writer.SetFileName(self.path)

    def write(self, data, t):
        self.writer.SetInputData(data)
        if not self.writer.Write():
            raise RuntimeError("cannot write " + self.path)

    def close(self):
        self.writer.Close()
        return self.path


def main(argv):
    args = parse_args(argv)
    import paraview.simple as pvs  # noqa: F401 (the session)
    source, step = isph2_pipeline.make_pipeline(args, globals())
    times = list(step.TimestepValues)
    if not times:
        source.UpdatePipeline()  # reports why the case does not load
        print("run_case: the case did not load", file=sys.stderr)
        return 2
    data = isph2_pipeline.state_at(step, times[0])
    name = args.name or data.GetFieldData().GetAbstractArray("case_name").GetValue(0)
    out = isph2_pipeline.ensure_dir(args.out)
    sink = H5PartFile(out, name) if args.format == "h5part" else VtpSeries(out, name)
    start = time.time()
    code = 0
    for t in times:
        data = isph2_pipeline.state_at(step, t)
        if data.GetNumberOfPoints() == 0:
            code = 2
            break
        sim_time = data.GetFieldData().GetArray("time").GetValue(0)
        sink.write(data, sim_time)
        if not isph2_pipeline.reached(data, t):
            print("run_case: numerical failure; the last good state (t = %g s) is written"
                  % sim_time, file=sys.stderr)
            code = 3
            break
    path = sink.close()
    algo = step.GetClientSideObject()
    print("run_case: %s, %d particles, %d steps, %d frames in %.2f s -> %s"
          % (name, data.GetNumberOfPoints(), algo.GetNumberOfStepsTaken(),
             len(times), time.time() - start, path))
    return code


if __name__ == "__main__":
    # No sys.exit() on success: after rendering, SystemExit makes pvbatch abort (X error).
    _rc = main(sys.argv[1:])
    if _rc:
        sys.exit(_rc)
