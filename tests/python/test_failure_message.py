"""A numerical failure through ISPH2Step is the command line's failure: the same message
and the same last good state. Runs `isph2 run` and the VTK classes on the same case: the
dam break at dx = 2 cm with a CFL coefficient of 0.04, so that the run fails mid-run, when
the surge front passes 2 m/s (about t = 0.1 s), through the CFL check.

    test_failure_message.py ISPH2_EXECUTABLE CASE_FILE OUT_DIR
"""
import os
import subprocess
import sys

import isph2
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

SETS = ["resolution.dx=0.02", "time.cfl=0.04"]
UNTIL = 0.5


def cli_failure(exe, case, out):
    cmd = [exe, "run", case, "--until", str(UNTIL), "--out", out]
    for s in SETS:
        cmd += ["--set", s]
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    lines = [l[len("isph2: "):] for l in r.stderr.splitlines()
             if l.startswith("isph2: numerical failure")]
    return r.returncode, (lines[0] if lines else None)


def vtk_failure(case):
    source = isph2.vtkISPH2Source()
    source.SetCaseFile(case)
    for s in SETS:
        source.AddSetting(s)
    step = isph2.vtkISPH2Step()
    step.SetInputConnection(source.GetOutputPort())
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        errors.append(message)

    step.AddObserver("ErrorEvent", on_error)
    step.UpdateTimeStep(UNTIL)
    state = step.GetOutput()
    return errors, state.GetFieldData().GetArray("step").GetValue(0)


def main():
    exe, case, out = sys.argv[1:4]
    code, message = cli_failure(exe, case, out)
    assert code == 3 and message, ("the command line run was meant to fail", code, message)
    errors, last_good = vtk_failure(case)
    assert len(errors) == 1, errors
    assert message in errors[0], (message, errors[0])
    failed_step = int(message.split(" at step ")[1].split(",")[0])
    assert last_good == failed_step - 1, (last_good, failed_step)
    print("same failure: %s; last good step %d" % (message, last_good))
    return 0


if __name__ == "__main__":
    sys.exit(main())
