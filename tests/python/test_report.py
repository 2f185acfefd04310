"""The main job's page on tiny runs (scripts/main_job.py --tiny --no-render): it must write
report.html with non-empty plots, and report.py must fail, naming the file, when the
reference is missing and, naming the plot, when a run's data would leave a plot empty.

  test_report.py BIN_DIR SOURCE_DIR WORK_DIR
"""
import os
import shutil
import subprocess
import sys

PLOTS = ("dam_break.png", "martin_moyce.png", "rotating_square.png", "solitary_crest.png")


def report(source, out, *extra):
    return subprocess.run(["/usr/bin/python3", os.path.join(source, "pvpython", "report.py"),
                           "--out", out] + list(extra), capture_output=True, text=True)


def expect_failure(result, words, what):
    if result.returncode == 0 or not all(w in result.stderr for w in words):
        sys.exit("FAIL: %s: exit code %d, stderr %r (expected an error naming %s)" % (
            what, result.returncode, result.stderr, words))
    print("ok: %s: %s" % (what, result.stderr.strip()))


def main():
    bin_dir, source, work = sys.argv[1:4]
    out = os.path.join(work, "tiny")
    shutil.rmtree(work, ignore_errors=True)
    subprocess.run(["/usr/bin/python3", os.path.join(source, "scripts", "main_job.py"),
                    "--tiny", "--no-render", "--bin", bin_dir, "--out", out], check=True)
    page = os.path.join(out, "report.html")
    text = open(page).read()
    for name in PLOTS:
        path = os.path.join(out, "plots", name)
        if not os.path.isfile(path) or os.path.getsize(path) < 10000:
            sys.exit("FAIL: %s missing or nearly empty" % path)
        if "plots/" + name not in text:
            sys.exit("FAIL: %s does not show %s" % (page, name))
    for run in ("dam_break/isph2", "rotating_square/isph2_without_detL",
                "solitary_wave/conventional"):
        if not os.path.isfile(os.path.join(out, "runs", run, "view.py")):
            sys.exit("FAIL: no ParaView script for %s" % run)
    print("ok: report.html with %d plots" % len(PLOTS))

    missing = os.path.join(work, "no_such_reference.csv")
    expect_failure(report(source, out, "--reference", missing), [missing],
                   "missing reference")

    # A run whose observables.csv has only its header: the plot would be empty.
    broken = os.path.join(work, "broken")
    shutil.copytree(out, broken)
    obs = os.path.join(broken, "runs", "rotating_square", "conventional", "diagnostics.csv")
    with open(obs) as f:
        header = f.readline()
    with open(obs, "w") as f:
        f.write(header)
    expect_failure(report(source, broken), ["rotating_square.png", "conventional"],
                   "empty plot")
    return 0


if __name__ == "__main__":
    sys.exit(main())
