"""Measures what the VTK path costs against the command line for the same run, and what
ISPH2Step's state cache costs in memory.

Runs `isph2 run CASE --set resolution.dx=DX --until T` (writing particles.h5, the
diagnostics and observables CSVs) and the same run through the VTK layer, which steps
through every output time and writes each state to an H5Part file: once with the wrapped
classes (vtkISPH2Source -> vtkISPH2Step -> vtkISPH2H5PartWriter) and once with the
ParaView proxies (ISPH2Source -> ISPH2Step, UpdatePipeline(time=t)). Each is repeated
--repeat times, interleaved; the minimum wall-clock time counts. Prints the ratios and
the cache's bytes per state and per particle.

    build/bin/isph2-pvpython pvpython/measure_overhead.py --isph2 build/bin/isph2
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Time the same isph2 run through the command line and the VTK layer, "
        "and measure the state cache's memory.")
    p.add_argument("--isph2", required=True, help="the isph2 command line executable")
    p.add_argument("--case", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                  "..", "cases", "hydrostatic.toml"),
                   help="case file (default: cases/hydrostatic.toml)")
    p.add_argument("--dx", type=float, default=0.02, help="particle spacing [m] (default 0.02)")
    p.add_argument("--until", type=float, default=1.0, help="end time [s] (default 1)")
    p.add_argument("--repeat", type=int, default=3, help="runs of each path (default 3)")
    return p.parse_args(argv)


def run_cli(args, out, sets=()):
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)  # the launcher's render window is not the command's business
    cmd = [args.isph2, "run", args.case, "--set", "resolution.dx=%g" % args.dx,
           "--until", "%g" % args.until, "--out", out]
    for s in sets:
        cmd += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def run_vtk(args, out):
    import isph2
    start, cpu = time.perf_counter(), time.process_time()
    source = isph2.vtkISPH2Source()
    source.SetCaseFile(args.case)
    source.SetParticleSpacing(args.dx)
    step = isph2.vtkISPH2Step()
    step.SetInputConnection(source.GetOutputPort())
    step.SetEndTime(args.until)
    writer = isph2.vtkISPH2H5PartWriter()
    writer.SetFileName(os.path.join(out, "particles.h5"))
    writer.SetInputConnection(step.GetOutputPort())
    step.UpdateInformation()
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as S
    info = step.GetOutputInformation(0)
    times = [info.Get(S.TIME_STEPS(), i) for i in range(info.Length(S.TIME_STEPS()))]
    for t in times:
        step.UpdateTimeStep(t)
        writer.Write()
    writer.Close()
    return (time.perf_counter() - start, time.process_time() - cpu), step


def run_proxies(args, out):
    import isph2
    import paraview.simple as pvs
    start, cpu = time.perf_counter(), time.process_time()
    isph2.load_plugin()
    source = pvs.ISPH2Source(CaseFile=args.case, ParticleSpacing=args.dx)
    step = pvs.ISPH2Step(Input=source, EndTime=args.until)
    step.UpdatePipelineInformation()
    writer = isph2.vtkISPH2H5PartWriter()
    writer.SetFileName(os.path.join(out, "particles.h5"))
    algo = step.GetClientSideObject()
    for t in list(step.TimestepValues):
        step.UpdatePipeline(time=t)
        writer.SetInputData(algo.GetOutputDataObject(0))
        writer.Write()
    writer.Close()
    elapsed = (time.perf_counter() - start, time.process_time() - cpu)
    pvs.Delete(step)
    pvs.Delete(source)
    return elapsed


def report(args, times):
    """Best (minimum) wall and CPU seconds of each path, and their ratios to the command."""
    print("case %s, dx = %g, to t = %g s, OMP_NUM_THREADS = %s, best of %d"
          % (os.path.basename(args.case), args.dx, args.until,
             os.environ.get("OMP_NUM_THREADS", "(unset)"), args.repeat))
    for i, what in ((0, "wall"), (1, "cpu")):
        best = {k: min(v[i] for v in runs) for k, runs in times.items()}
        print("%s: " % what + ", ".join("%s %.3f s" % kv for kv in best.items()))
        for k in ("vtk", "proxies"):
            print("  %s ratio %s / cli = %.3f, %s / cli_frames = %.3f"
                  % (what, k, best[k] / best["cli"], k, best[k] / best["cli_frames"]))


def main(argv):
    args = parse_args(argv)
    # cli: as the case says (diagnostics and observables rows every step); cli_frames: those
    # rows only at the particle output times, which is what the VTK path computes.
    times = {"cli": [], "cli_frames": [], "vtk": [], "proxies": []}
    step = None
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.repeat):
            times["cli"].append(run_cli(args, os.path.join(tmp, "cli%d" % r)))
            times["cli_frames"].append(run_cli(args, os.path.join(tmp, "clf%d" % r),
                                               ["output.diagnostics_interval=0.05"]))
            os.makedirs(os.path.join(tmp, "vtk%d" % r))
            elapsed, step = run_vtk(args, os.path.join(tmp, "vtk%d" % r))
            times["vtk"].append(elapsed)
            os.makedirs(os.path.join(tmp, "pv%d" % r))
            times["proxies"].append(run_proxies(args, os.path.join(tmp, "pv%d" % r)))
            print("run %d (wall/cpu): " % r + ", ".join(
                "%s %.3f/%.3f s" % (k, v[-1][0], v[-1][1]) for k, v in times.items()))
    report(args, times)
    n = step.GetOutputDataObject(0).GetNumberOfPoints()

    states = step.GetNumberOfCachedStates()
    per_state = step.GetCacheMemoryBytes() / max(states, 1)
    print("cache: %d states of %d particles, %.0f bytes per state, %.1f bytes per particle"
          % (states, n, per_state, per_state / n))
    return 0


if __name__ == "__main__":
    _rc = main(sys.argv[1:])
    if _rc:
        sys.exit(_rc)
