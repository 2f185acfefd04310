"""Runs the Martin & Moyce dam break briefly with both schemes and checks that
plot_observables.py writes non-empty PNG files of the requested plots."""
import os
import subprocess
import sys


def main():
    isph2, source, out = sys.argv[1:4]
    runs = []
    for scheme in ("isph2", "conventional"):
        directory = os.path.join(out, scheme)
        subprocess.run([isph2, "run", os.path.join(source, "cases", "dam_break_mm2.toml"),
                        "--scheme", scheme, "--set", "resolution.dx=0.02", "--until", "0.05",
                        "--out", directory], check=True, stdout=subprocess.DEVNULL)
        runs += ["--run", "%s=%s" % (scheme, directory)]
    plots = os.path.join(out, "plots")
    subprocess.run(["/usr/bin/python3", os.path.join(source, "pvpython", "plot_observables.py"),
                    "--out", plots] + runs, check=True)
    for name in ("energy.png", "dam_break_front.png"):
        path = os.path.join(plots, name)
        assert os.path.isfile(path) and os.path.getsize(path) > 10000, path
    print("plots written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
