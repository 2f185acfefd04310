#!/usr/bin/python3
"""Checkpoint and restart tests of `isph2 run` (ctest: app:restart_*).

  restart_test.py ISPH2 TOOL CASE OUT MODE [--scheme S] [--set time.dt=adaptive]

MODE
  identity   N steps uninterrupted against N/2, a checkpoint, a restart and N/2 more: the
             final checkpoints (every field, step, time, reference density) are identical bit
             for bit (TOOL compare), and so are observables.csv and diagnostics.csv without
             their wall-clock columns (s_*), which the restart cuts back and continues.
  sigkill    a run checkpointing every step is killed with SIGKILL at random moments, several
             times, each time restarted from its checkpoint: the checkpoint always opens and is
             complete (TOOL check), never goes back in time, and the last restart finishes.
  signals    SIGTERM and SIGINT between steps: exit 143 / 130, and a checkpoint of the very
             last step (the one diagnostics.csv ends with) is written at exit.
  changed    a restart under a changed case is refused (exit 2, the key and both values named)
             unless --force; time.end and [output] may change.
TOOL is isph2_checkpoint_tool. Runs use OMP_NUM_THREADS=1 (the machine's cores are shared).
"""
import os
import random
import signal
import subprocess
import sys
import time

ISPH2, TOOL, CASE, OUT, MODE = sys.argv[1:6]
EXTRA = sys.argv[6:]  # e.g. --scheme conventional
ENV = dict(os.environ, OMP_NUM_THREADS="1")
COARSE = ["--set", "resolution.dx=0.02"] + EXTRA


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def run(args, expect=0):
    p = subprocess.run([ISPH2, "run", CASE] + COARSE + args, env=ENV, capture_output=True,
                       text=True)
    print("isph2 run", " ".join(args), "->", p.returncode)
    if p.returncode != expect:
        fail("exit code %d, expected %d\n%s" % (p.returncode, expect, p.stderr))
    return p


def tool(*args):
    p = subprocess.run([TOOL] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def checkpoint_step(path):
    code, text = tool("check", path)
    if code != 0:
        fail("checkpoint %s does not read back: %s" % (path, text))
    return int(text.split()[1])


def csv_without_timings(path):
    with open(path) as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    keep = [i for i, name in enumerate(rows[0]) if not name.startswith("s_")]
    return [[r[i] for i in keep] for r in rows]


def identity():
    a, b = os.path.join(OUT, "uninterrupted"), os.path.join(OUT, "restarted")
    run(["--until", "0.2", "--out", a])
    run(["--until", "0.1", "--out", b])
    run(["--until", "0.2", "--restart", os.path.join(b, "checkpoint.h5")])
    code, text = tool("compare", os.path.join(a, "checkpoint.h5"), os.path.join(b, "checkpoint.h5"))
    print(text)
    if code != 0:
        fail("the restarted run's final state differs from the uninterrupted one's")
    # An adaptive dt lands on t = 0.1, an output time of both runs, in as many steps.
    if "time.dt=adaptive" not in EXTRA and checkpoint_step(os.path.join(a, "checkpoint.h5")) != 400:
        fail("expected 400 steps (0.2 s at dt = 5e-4)")
    for name in ("observables.csv", "diagnostics.csv"):
        if csv_without_timings(os.path.join(a, name)) != csv_without_timings(os.path.join(b, name)):
            fail(name + " of the restarted run differs from the uninterrupted one's")
    print("identical: final state, observables.csv, diagnostics.csv")


def wait_for(path, timeout=60):
    start = time.time()
    while not os.path.exists(path):
        if time.time() - start > timeout:
            fail(path + " did not appear")
        time.sleep(0.02)


def wait_for_rows(path, rows, timeout=60):
    start = time.time()
    while True:
        with open(path) as f:
            if sum(1 for _ in f) > rows:
                return
        if time.time() - start > timeout:
            fail(path + " did not reach %d rows" % rows)
        time.sleep(0.02)


def sigkill():
    out = os.path.join(OUT, "killed")
    ckpt = os.path.join(out, "checkpoint.h5")
    # Every step a checkpoint: a kill is likely to land inside one of the writes.
    base = ["--until", "1.5", "--set", "output.checkpoint_interval=5e-4", "--out", out]
    rng = random.Random(int(os.environ.get("ISPH2_TEST_SEED", "8")))
    last = -1
    for attempt in range(6):
        args = base + (["--restart", ckpt] if attempt > 0 else [])
        if attempt == 0 and os.path.exists(ckpt):
            os.remove(ckpt)
        p = subprocess.Popen([ISPH2, "run", CASE] + COARSE + args, env=ENV,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_for(ckpt)
        time.sleep(rng.uniform(0.05, 0.5))
        p.send_signal(signal.SIGKILL)
        p.wait()
        step = checkpoint_step(ckpt)
        inside = os.path.exists(ckpt + ".tmp")  # a write was under way: the kill hit it
        print("killed at a random moment (attempt %d)%s: checkpoint complete at step %d" %
              (attempt, ", inside a checkpoint write" if inside else "", step))
        if step < last:
            fail("the checkpoint went back from step %d to %d" % (last, step))
        last = step
    run(["--until", "%.6f" % ((last + 20) * 5e-4), "--set", "output.checkpoint_interval=5e-4",
         "--out", out, "--restart", ckpt])
    print("the last restart ran to the end")


def signals():
    for sig, code in ((signal.SIGTERM, 143), (signal.SIGINT, 130)):
        out = os.path.join(OUT, "signal_%d" % code)
        ckpt = os.path.join(out, "checkpoint.h5")
        if os.path.exists(ckpt):
            os.remove(ckpt)
        # Only the start and exit checkpoints: one at a later step was written at exit.
        p = subprocess.Popen([ISPH2, "run", CASE] + COARSE +
                             ["--until", "100", "--set", "output.checkpoint_interval=0", "--out",
                              out], env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             text=True)
        wait_for(ckpt)
        wait_for_rows(os.path.join(out, "diagnostics.csv"), 3)  # a few steps are done
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
        if p.returncode != code:
            fail("%s: exit code %d, expected %d\n%s" % (sig.name, p.returncode, code, err))
        step = checkpoint_step(ckpt)
        last_row = csv_without_timings(os.path.join(out, "diagnostics.csv"))[-1]
        if step == 0 or step != int(float(last_row[0])):
            fail("%s: checkpoint at step %d, the run's last step was %s" %
                 (sig.name, step, last_row[0]))
        if "checkpoint.h5" not in err:
            fail("%s: the message does not say where the state is:\n%s" % (sig.name, err))
        print("%s: exit %d, checkpoint of the last step (%d) written" % (sig.name, code, step))


def changed():
    out = os.path.join(OUT, "changed")
    ckpt = os.path.join(out, "checkpoint.h5")
    run(["--until", "0.02", "--out", out])
    p = run(["--until", "0.04", "--restart", ckpt, "--set", "physics.viscosity=2e-6"], expect=2)
    for part in ("physics.viscosity = 2e-06 (checkpoint: 1e-06)", "--force", ckpt):
        if part not in p.stderr:
            fail("the refusal does not name '%s':\n%s" % (part, p.stderr))
    p = run(["--until", "0.04", "--restart", ckpt, "--set", "resolution.h_over_dx=1.5"], expect=2)
    if "resolution.h_over_dx = 1.5 added" not in p.stderr:
        fail("the refusal does not name the added key:\n" + p.stderr)
    p = run(["--until", "0.04", "--restart", ckpt, "--set", "physics.viscosity=2e-6", "--force"])
    if "warning: --force" not in p.stderr or checkpoint_step(ckpt) != 80:
        fail("--force did not continue to step 80 with a warning:\n" + p.stderr)
    # time.end and [output] are not part of the comparison.
    run(["--until", "0.05", "--restart", ckpt, "--set", "physics.viscosity=2e-6", "--set",
         "output.interval=0.02"])
    p = run(["--restart", os.path.join(out, "case.toml")], expect=2)
    if "case.toml: cannot restart from it" not in p.stderr:
        fail("a non-checkpoint --restart is not named:\n" + p.stderr)
    print("changed case refused, --force and time.end/[output] changes accepted")


{"identity": identity, "sigkill": sigkill, "signals": signals, "changed": changed}[MODE]()
