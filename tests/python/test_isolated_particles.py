"""scripts/isolated_particles.py on a run it can be checked against: the coarse lattice tank at
rest has no isolated fluid particle at 2 dx, and every one of them is isolated at a distance
below the lattice spacing.

    test_isolated_particles.py ISPH2 SCRIPT CASE OUT_DIR
"""
import subprocess
import sys

isph2, script, case, out = sys.argv[1:5]
subprocess.run([isph2, "run", case, "--set", "resolution.dx=0.05", "--until", "0.05",
                "--out", out], check=True, stdout=subprocess.DEVNULL)


def counts(dx):
    text = subprocess.run([sys.executable, script, out + "/particles.h5", "--dx", str(dx)],
                          check=True, capture_output=True, text=True).stdout
    rows = [line.split(", ") for line in text.strip().splitlines()[1:]]
    return [(int(r[1]), int(r[2])) for r in rows]


at_spacing = counts(0.05)    # nearest neighbour 0.05 m, within 2 dx = 0.1 m
below_spacing = counts(0.02) # 2 dx = 0.04 m: nobody has a neighbour that near
assert at_spacing and all(isolated == 0 for isolated, _ in at_spacing), at_spacing
assert all(isolated == fluid > 0 for isolated, fluid in below_spacing), below_spacing
print("isolated particles: %s at 2 x spacing, %s below it" % (at_spacing[-1], below_spacing[-1]))
