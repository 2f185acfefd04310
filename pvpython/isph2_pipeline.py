"""Shared by the pvpython scripts: the command-line options of a case and the
ISPH2Source -> ISPH2Step pipeline they describe (the same options as `isph2 run`)."""
import os


def add_case_arguments(p):
    """The options of `isph2 run` that choose and change a case."""
    p.add_argument("case", help="case file (cases/*.toml) or built-in scene name, "
                   "e.g. hydrostatic")
    p.add_argument("--dx", type=float, default=0.0,
                   help="particle spacing [m], as --set resolution.dx (default: the case's)")
    p.add_argument("--scheme", choices=["case", "isph2", "conventional"], default="case",
                   help="scheme preset (default: the case's)")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="change a case key, as isph2 run --set (repeatable)")
    p.add_argument("--until", type=float, default=0.0,
                   help="last output time [s] (default: the case's time.end)")
    p.add_argument("--interval", type=float, default=0.0,
                   help="simulated seconds between outputs (default: the case's "
                   "output.interval)")


def make_pipeline(args, ns):
    """ISPH2Source and ISPH2Step for the options; loads the plugin into `ns`."""
    import isph2
    isph2.load_plugin(ns=ns)
    source = ns["ISPH2Source"](CaseFile=args.case, ParticleSpacing=args.dx,
                               SchemePreset=args.scheme, Settings=list(args.sets))
    step = ns["ISPH2Step"](Input=source, OutputInterval=args.interval, EndTime=args.until)
    step.UpdatePipelineInformation()
    return source, step


def state_at(step, t):
    """The step's output at time t (builtin session: the client-side object's data)."""
    step.UpdatePipeline(time=t)
    return step.GetClientSideObject().GetOutputDataObject(0)


def reached(data, t):
    """Whether the state is the one for time t (a failed run stops before it)."""
    fd = data.GetFieldData()
    if data.GetNumberOfPoints() == 0 or fd.GetArray("time") is None:
        return False
    return fd.GetArray("time").GetValue(0) >= t - 0.5 * fd.GetArray("dt").GetValue(0) - 1e-12


def ensure_dir(path):
    os.makedirs(path, exist_ok=True)
    return path
