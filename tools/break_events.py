"""A run's bond failures grouped into events, from its series.h5.

usage: break_events.py OUTPUT_DIR [--gap 0.1]
       break_events.py OUTPUT_DIR --bin 0.1 --burst 300 [--large 700]

Failures less than GAP seconds apart belong to one event. Each event is
printed with its time span, its number of broken bonds and the median and
range of x (the bonds' positions at failure, along the drift). This is how
docs/validation.md ("A ramp") tells a bending failure near the structure
from a far break.

With --bin, a sheet that never stops breaking (so that GAP joins everything
into a few long events) is read as bursts instead: the bonds lost per BIN
seconds are printed, neighbouring bins with at least BURST bonds each make
one burst, and each burst is printed with its span, its bonds and its
busiest bin, followed by the intervals between the busiest bins of
successive bursts (docs/validation.md, "A front cut to a cusp", the zigzag
carried on to 12 s). With --large, the same intervals between the bursts
that hold at least LARGE bonds, and their median: the burst period that
the zigzag's further packings are judged on."""
import os
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import h5py
import numpy as np

from command_line import option


def intervals(times):
    return [b - a for a, b in zip(times, times[1:])]


def bursts(t, width, threshold, large):
    """Print bonds per bin, then the runs of bins holding >= threshold bonds."""
    edges = width * np.arange(int(t.max() // width) + 2)  # the last edge lies past t.max()
    counts, _ = np.histogram(t, bins=edges)
    for k in range(0, len(counts), 10):
        print(f"{edges[k]:6.2f} s: " + " ".join(f"{c:4d}" for c in counts[k:k + 10]))
    peaks, sizes = [], []
    k = 0
    while k < len(counts):
        if counts[k] < threshold:
            k += 1
            continue
        end = k
        while end + 1 < len(counts) and counts[end + 1] >= threshold:
            end += 1
        busiest = k + int(np.argmax(counts[k:end + 1]))
        peaks.append(edges[busiest] + 0.5 * width)
        sizes.append(int(counts[k:end + 1].sum()))
        print(f"burst {edges[k]:.2f}-{edges[end + 1]:.2f} s: {counts[k:end + 1].sum()} bonds, "
              f"busiest bin at {peaks[-1]:.2f} s ({counts[busiest]} bonds)")
        k = end + 1
    if not peaks:
        print(f"no bin of {width} s holds {threshold} bonds or more")
    elif len(peaks) > 1:
        print("intervals between the bursts' busiest bins: "
              + ", ".join(f"{d:.2f}" for d in intervals(peaks)) + " s")
    if large is not None:
        big = [p for p, n in zip(peaks, sizes) if n >= large]
        print(f"{len(big)} bursts of {large} bonds or more, busiest bins at "
              + (", ".join(f"{p:.2f}" for p in big) or "-") + " s")
        if len(big) >= 3:
            d = intervals(big)
            print("their intervals " + ", ".join(f"{x:.2f}" for x in d)
                  + f" s; burst period (median) {np.median(d):.2f} s")
        else:
            print("burst period: fewer than three such bursts")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    gap = option("--gap", 0.1)
    with h5py.File(os.path.join(sys.argv[1], "series.h5"), "r") as h:
        b = h["bond_breaks"]
        t, x = b["time"][()], b["x"][()]
    order = np.argsort(t, kind="stable")
    t, x = t[order], x[order]
    if "--bin" in sys.argv:
        width = option("--bin", 0.0)
        threshold = option("--burst", 300, int)
        large = option("--large", None, int)
        if width <= 0 or threshold < 1 or (large is not None and large < 1):
            sys.exit("break_events: --bin must be > 0 s, --burst and --large at least 1 bond")
        if len(t):
            bursts(t, width, threshold, large)
        return
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or t[i] - t[i - 1] > gap:
            s = slice(start, i)
            print(f"t {t[start]:.3f}-{t[i - 1]:.3f} s: {i - start:5d} bonds, "
                  f"x median {np.median(x[s]):.2f} m, range {x[s].min():.2f} .. {x[s].max():.2f} m")
            start = i


if __name__ == "__main__":
    main()
