#!/usr/bin/env python3
"""Fails when a file of src/ includes a header of a layer it may not use
(docs/architecture.md, section 2). Usage: layering_check.py SRC_DIR"""
import os
import re
import sys

BASE = ["particles", "kernels", "neighbours", "operators", "surface"]
ALLOWED = {
    "particles": [],
    "kernels": [],
    "neighbours": ["particles"],
    "operators": ["particles", "kernels", "neighbours"],
    "surface": ["particles", "kernels", "neighbours", "operators"],
    "pointcloud": BASE,
    "settings": BASE,
    "pressure": BASE + ["settings"],
    "physics": BASE + ["settings", "pressure"],
    "cases": BASE + ["settings", "pressure", "physics"],
    "solver": BASE + ["settings", "pressure", "physics", "cases"],
    "io": ["particles"],
    "app": None,  # everything
}


def main():
    src = sys.argv[1]
    bad = []
    for layer in sorted(os.listdir(src)):
        folder = os.path.join(src, layer)
        if not os.path.isdir(folder):
            continue
        if layer not in ALLOWED:
            bad.append("%s/: a folder docs/architecture.md does not place" % layer)
            continue
        for name in sorted(os.listdir(folder)):
            if not name.endswith((".hpp", ".cpp")):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = re.match(r'\s*#include "([a-z_]+)/', line)
                    if not m or m.group(1) == layer or ALLOWED[layer] is None:
                        continue
                    if m.group(1) not in ALLOWED[layer]:
                        bad.append("src/%s/%s:%d includes %s/ (a higher layer)"
                                   % (layer, name, number, m.group(1)))
    for b in bad:
        print(b)
    print("layering: %d include(s) against docs/architecture.md" % len(bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
