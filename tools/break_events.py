"""A run's bond failures grouped into events, from its series.h5.

usage: break_events.py OUTPUT_DIR [--gap 0.1]

Failures less than GAP seconds apart belong to one event. Each event is
printed with its time span, its number of broken bonds and the median and
range of x (the bonds' positions at failure, along the drift). This is how
docs/validation.md ("A ramp") tells a bending failure near the structure
from a far break."""
import os
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import h5py
import numpy as np


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    gap = float(sys.argv[sys.argv.index("--gap") + 1]) if "--gap" in sys.argv else 0.1
    with h5py.File(os.path.join(sys.argv[1], "series.h5"), "r") as h:
        b = h["bond_breaks"]
        t, x = b["time"][()], b["x"][()]
    order = np.argsort(t, kind="stable")
    t, x = t[order], x[order]
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or t[i] - t[i - 1] > gap:
            s = slice(start, i)
            print(f"t {t[start]:.3f}-{t[i - 1]:.3f} s: {i - start:5d} bonds, "
                  f"x median {np.median(x[s]):.2f} m, range {x[s].min():.2f} .. {x[s].max():.2f} m")
            start = i


if __name__ == "__main__":
    main()
