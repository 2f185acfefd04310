#!/usr/bin/python3
"""The main job after the build: the paper's three results, coarse, in a few minutes.

Runs every simulation of RUNS (two at a time, one thread each), renders the dam break of
both schemes side by side twice (velocity; pressure through the ISPH2 pressure visualiser)
as frames, MP4 and GIF, writes a ParaView script per run (pvpython/write_view_script.py),
then pvpython/report.py draws the plots and writes OUT/report.html.

A simulation that stops on a numerical failure (exit code 3: the last good state is written)
is a result, shown as stopped; the job fails only when a run is rejected (exit 2), crashes,
or a file cannot be produced.

  /usr/bin/python3 scripts/main_job.py [--out out] [--jobs 2] [--tiny] [--no-render]
--tiny: the same runs, much coarser and shorter (seconds; the test uses it).
"""
import argparse
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build", "bin")
ISPH2 = os.path.join(BIN, "isph2")
PVBATCH = os.path.join(BIN, "isph2-pvbatch")

# The solitary wave on a 6 m flume (the paper's is 14 m) with gauges every metre.
FLUME = ["geometry.tank.width=6.0", "geometry.fluid=[{origin=[0.0,0.0],size=[6.0,0.2]}]",
         "gauges.elevation=[1.0,2.0,3.0,4.0]", "gauges.velocity=[[3.0,0.1]]"]
MARRONE = ["scheme.surface.method=marrone"]
# The paper's I-SPH(2): without isph2's default noise damping (2026-12-22), which holds the
# paper's failing variants as well at these resolutions (docs/projection_stability.md, "The
# default since 2026-12-22"), so that the page shows what the paper compares.
PAPER_SCHEME = ["scheme.noise_damping=0"]

# group, name, case, scheme, --set overrides, --until; and the tiny variant's overrides.
RUNS = [
    ("dam_break", "isph2", "cases/dam_break.toml", "isph2",
     ["resolution.dx=0.01"] + PAPER_SCHEME, 2.0),
    ("dam_break", "conventional", "cases/dam_break.toml", "conventional",
     ["resolution.dx=0.01"], 2.0),
    # The paper's "SPH(2) alone": its operators without the surface improvements (Marrone's
    # detection only, the corrected divergence also next to the surface).
    ("dam_break", "sph2_without_surface_improvements", "cases/dam_break.toml", "isph2",
     ["resolution.dx=0.01", "scheme.surface.method=marrone", "scheme.divergence=corrected"]
     + PAPER_SCHEME, 2.0),
    ("martin_moyce", "isph2", "cases/dam_break_mm2.toml", "isph2", PAPER_SCHEME, None),
    ("martin_moyce", "conventional", "cases/dam_break_mm2.toml", "conventional", [], None),
    ("rotating_square", "isph2", "cases/rotating_square.toml", "isph2",
     ["resolution.dx=0.02", "time.dt=1e-3"] + PAPER_SCHEME, 2.0),
    ("rotating_square", "isph2_without_detL", "cases/rotating_square.toml", "isph2",
     ["resolution.dx=0.02", "time.dt=1e-3"] + MARRONE + PAPER_SCHEME, 2.0),
    ("rotating_square", "conventional", "cases/rotating_square.toml", "conventional",
     ["resolution.dx=0.02", "time.dt=1e-3"], 2.0),
    ("solitary_wave", "isph2", "cases/solitary_wave.toml", "isph2",
     ["resolution.dx=0.02", "time.dt=2e-3"] + FLUME + PAPER_SCHEME, 4.3),
    # Conventional ISPH needs the smaller step: with 2e-3 s a particle leaves the domain at
    # t = 1.41 s (measured), as bench/trade_study.py's conv+dt1e-3 variant says.
    ("solitary_wave", "conventional", "cases/solitary_wave.toml", "conventional",
     ["resolution.dx=0.02", "time.dt=1e-3"] + FLUME, 4.3),
]
TINY = {  # group: (extra overrides, until)
    "dam_break": (["resolution.dx=0.05", "time.dt=2e-3", "output.interval=0.02"], 0.1),
    "martin_moyce": (["resolution.dx=0.04"], 0.08),
    "rotating_square": (["resolution.dx=0.1", "time.dt=5e-3"], 0.1),
    "solitary_wave": (["resolution.dx=0.05", "time.dt=5e-3"], 0.3),
}
# The paper's resolution of each group (the page prints these commands).
PAPER = {
    "dam_break": "build/bin/isph2 run cases/dam_break.toml --scheme SCHEME [--set "
                 "scheme.surface.method=marrone --set scheme.divergence=corrected] "
                 "[--set scheme.noise_damping=0] --out DIR"
                 "   # dx 5 mm, dt 5e-4 s, to t = 3 s",
    "martin_moyce": "build/bin/isph2 run cases/dam_break_mm2.toml --scheme SCHEME "
                    "--set resolution.dx=0.005 [--set scheme.noise_damping=0] --out DIR",
    "rotating_square": "build/bin/isph2 run cases/rotating_square.toml --scheme SCHEME "
                       "[--set scheme.surface.method=marrone] [--set scheme.noise_damping=0] "
                       "--out DIR"
                       "   # dx 5 mm, dt 1e-4 s, to t = 3 s",
    "solitary_wave": "build/bin/isph2 run cases/solitary_wave.toml --scheme SCHEME "
                     "[--set scheme.noise_damping=0] --out DIR"
                     "   # 14 m flume, dx 5 mm, dt 1e-4 s",
}


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", default=os.path.join(ROOT, "out"), help="output folder")
    p.add_argument("--jobs", type=int, default=2, help="simulations at once (default 2)")
    p.add_argument("--tiny", action="store_true", help="tiny runs (seconds): for tests")
    p.add_argument("--no-render", action="store_true",
                   help="no frames or videos (the report shows the plots only)")
    p.add_argument("--bin", default=BIN,
                   help="folder of isph2 and isph2-pvbatch (default: %(default)s)")
    p.add_argument("--only", nargs="+", choices=sorted({r[0] for r in RUNS}),
                   help="only these groups")
    return p.parse_args(argv)


def fail(message):
    sys.exit("main_job.py: " + message)


def run_spec(entry, tiny):
    group, name, case, scheme, sets, until = entry
    sets = list(sets)
    if tiny:
        extra, until = TINY[group]
        keys = {e.split("=", 1)[0] for e in extra}
        sets = [s for s in sets if s.split("=", 1)[0] not in keys] + extra
    return {"group": group, "name": name, "case": case, "scheme": scheme, "set": sets,
            "until": until}


def command_args(spec):
    args = [spec["case"], "--scheme", spec["scheme"]]
    for s in spec["set"]:
        args += ["--set", s]
    return args


def fluid_particles(spec):
    """The fluid particle count as `isph2 info` prints it."""
    text = subprocess.run([ISPH2, "info"] + command_args(spec), cwd=ROOT, text=True,
                          capture_output=True)
    if text.returncode != 0:
        fail("isph2 info %s: %s" % (spec["case"], text.stderr.strip()))
    for line in text.stdout.splitlines():
        words = line.split()
        if len(words) >= 2 and words[0] == "fluid":
            return int(words[1].rstrip(","))
    fail("isph2 info %s printed no fluid particle count" % spec["case"])


def shown_path(path):
    """A path as the page shows it: relative to the repository when inside it."""
    rel = os.path.relpath(path, ROOT)
    return path if rel.startswith(os.pardir) else rel


def simulate(spec, out):
    directory = os.path.join(out, "runs", spec["group"], spec["name"])
    os.makedirs(directory, exist_ok=True)
    command = [ISPH2, "run"] + command_args(spec) + ["--out", directory]
    if spec["until"] is not None:
        command += ["--until", repr(spec["until"])]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    start = time.time()
    with open(os.path.join(directory, "run.log"), "w") as log:
        rc = subprocess.call(command, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT)
    spec = dict(spec, dir=os.path.relpath(directory, out), exit_code=rc,
                wall_seconds=round(time.time() - start, 1),
                command=" ".join(["build/bin/isph2", "run"] + command_args(spec)
                                 + ([] if spec["until"] is None
                                    else ["--until", repr(spec["until"])])
                                 + ["--out", shown_path(directory)]),
                fluid_particles=fluid_particles(spec))
    if rc == 3:
        spec["failure"] = failure_message(os.path.join(directory, "run.log"))
    state = {0: "finished", 3: "stopped (numerical failure)"}.get(rc)
    print("main_job: %s/%s: %s in %.1f s" % (spec["group"], spec["name"],
                                            state or "exit code %d" % rc,
                                            spec["wall_seconds"]), flush=True)
    return spec


def failure_message(log):
    """The solver's own words for a numerical failure (isph2 run prints 'isph2: <what>')."""
    with open(log, errors="replace") as f:
        for line in f.read().replace("\r", "\n").splitlines():
            if line.startswith("isph2: numerical failure"):
                return line[len("isph2: "):].strip()
    return "numerical failure (no message in %s)" % log


def check_files(directory, names):
    for name in names:
        path = os.path.join(directory, name)
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            fail("%s was not produced" % path)


def render(out, runs, tiny):
    """The dam break side by side: speed, then pressure through the visualiser."""
    by_name = {r["name"]: r for r in runs if r["group"] == "dam_break"}
    dirs = ["--isph2-dir", os.path.join(out, by_name["isph2"]["dir"]),
            "--conventional-dir", os.path.join(out, by_name["conventional"]["dir"])]
    for scheme in ("isph2", "conventional"):
        dirs += ["--exit-code", "%s=%d" % (scheme, by_name[scheme]["exit_code"])]
    rendered = []
    # Pressure from 0 to about rho g H of the initial column (3.9 kPa): the flow's pressure
    # is readable, the impact's peaks (about 20 kPa) saturate the scale.
    for field, sub, scale in (("velocity", "dam_break_velocity", []),
                              ("pressure-image", "dam_break_pressure", ["--range", "0", "4000"])):
        target = os.path.join(out, sub)
        command = [PVBATCH, os.path.join(ROOT, "pvpython", "compare.py")] + dirs + scale + [
            "--field", field, "--out", target, "--state", "--fps", "8"]
        if tiny:
            command += ["--size", "480", "270", "--max-frames", "3"]
        print("main_job: rendering %s" % sub, flush=True)
        rc = subprocess.call(command, cwd=ROOT)
        if rc != 0:
            fail("compare.py (%s) failed with exit code %d" % (field, rc))
        check_files(target, ["frames/frame_0000.png", "compare.mp4", "compare.gif",
                             "compare.pvsm"])
        rendered.append(sub)
    return rendered


def main(argv=None):
    global ISPH2, PVBATCH
    args = parse_args(sys.argv[1:] if argv is None else argv)
    ISPH2 = os.path.join(os.path.abspath(args.bin), "isph2")
    PVBATCH = os.path.join(os.path.abspath(args.bin), "isph2-pvbatch")
    out = os.path.abspath(args.out)
    for tool in (ISPH2,) + (() if args.no_render else (PVBATCH,)):
        if not os.access(tool, os.X_OK):
            fail("%s not found: build first (sh scripts/build.sh)" % tool)
    os.makedirs(out, exist_ok=True)
    specs = [run_spec(e, args.tiny) for e in RUNS if not args.only or e[0] in args.only]
    start = time.time()
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        runs = list(pool.map(lambda s: simulate(s, out), specs))
    for r in runs:
        if r["exit_code"] not in (0, 3):
            fail("%s/%s: `%s` failed with exit code %d (see %s)" % (
                r["group"], r["name"], r["command"], r["exit_code"],
                os.path.join(out, r["dir"], "run.log")))
        check_files(os.path.join(out, r["dir"]),
                    ["case.toml", "diagnostics.csv", "observables.csv", "particles.h5"])
    simulated = time.time() - start
    rendered = []
    if not args.no_render and any(r["group"] == "dam_break" for r in runs):
        rendered = render(out, runs, args.tiny)
    for r in runs:
        command = [sys.executable, os.path.join(ROOT, "pvpython", "write_view_script.py"),
                   os.path.join(out, r["dir"]), "--field",
                   "pressure" if r["group"] == "solitary_wave" else "velocity"]
        if subprocess.call(command, cwd=ROOT) != 0:
            fail("write_view_script.py %s failed" % r["dir"])
    if not args.no_render:
        # The rotating square's shape at the end of each run, through its view.py.
        for r in runs:
            if r["group"] != "rotating_square":
                continue
            directory = os.path.join(out, r["dir"])
            rc = subprocess.call([PVBATCH, os.path.join(directory, "view.py"), "--screenshot",
                                  os.path.join(directory, "last_state.png")], cwd=ROOT)
            if rc != 0:
                fail("%s/view.py --screenshot failed with exit code %d" % (directory, rc))
            check_files(directory, ["last_state.png"])
            r["last_state"] = os.path.join(r["dir"], "last_state.png")
    meta = {"tiny": args.tiny, "runs": runs, "rendered": rendered,
            "paper_commands": PAPER, "simulation_seconds": round(simulated, 1),
            "jobs": args.jobs}
    with open(os.path.join(out, "runs.json"), "w") as f:
        json.dump(meta, f, indent=1)
    rc = subprocess.call([sys.executable, os.path.join(ROOT, "pvpython", "report.py"),
                          "--out", out])
    if rc != 0:
        fail("report.py failed with exit code %d" % rc)
    print("main_job: %d runs, %.0f s of simulation, %.0f s in all; report: %s" % (
        len(runs), simulated, time.time() - start, os.path.join(out, "report.html")),
        flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
