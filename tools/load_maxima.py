#!/usr/bin/env python3
"""The largest horizontal ice load of field runs averaged over longer and
longer windows, as a markdown table: how much of a run's maximum is a spike
of a few milliseconds and how much a load the ice holds.

    python3 tools/load_maxima.py RUN_DIR [RUN_DIR ...] [--windows 1,5,10,20,50,100,200]
                                 [--labels "A;B;..."]

Each RUN_DIR holds the ice_load.csv a field run writes (Coupling/Ice load
CSV = true). The load is the sum over the contact groups of the interval
mean of Fx (<group>_Fx_mean_N, the impulse over each series interval divided
by its length, so that no impact falls between samples), and each window's
maximum is that of its moving mean over w consecutive intervals (w times
Output/Series interval). The 1-interval column is the maximum that
`Field reference/Load record = interval mean` reports; for one window the
run's summary prints the same quantity as "held for ..." (`Field
reference/Hold time`, analysis::LoadAnalysis::held_maximum), so this script
is for tables over several windows and runs. The drift is taken along +x,
as in every field case here."""
import csv
import os
import sys


def read_load(run_dir):
    """Times and the summed Fx interval means of RUN_DIR/ice_load.csv."""
    path = os.path.join(run_dir, "ice_load.csv")
    if not os.path.exists(path):
        sys.exit(f"{path}: no such file (run the case with Coupling/Ice load CSV = true)")
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        columns = [i for i, name in enumerate(header) if name.endswith("_Fx_mean_N")]
        if not columns:
            sys.exit(f"{path}: no '<group>_Fx_mean_N' column (the run was made by a floe "
                     "that did not record the interval mean: rerun it)")
        t, load = [], []
        for row in reader:
            t.append(float(row[0]))
            load.append(sum(float(row[i]) for i in columns))
    return t, load


def windowed_maximum(t, load, w):
    """Largest moving mean over w consecutive samples, and its centre time."""
    if len(load) < w:
        return float("nan"), float("nan")
    running = sum(load[:w])
    best, at = running, 0
    for i in range(w, len(load)):
        running += load[i] - load[i - w]
        if running > best:
            best, at = running, i - w + 1
    return best / w, 0.5 * (t[at] + t[at + w - 1])


def main():
    args = sys.argv[1:]
    if not args or args[0] in ("-h", "--help"):
        sys.exit(__doc__)
    windows = [1, 5, 10, 20, 50, 100, 200]
    labels = None
    if "--windows" in args:
        k = args.index("--windows")
        windows = [int(w) for w in args[k + 1].split(",")]
        del args[k:k + 2]
    if "--labels" in args:
        k = args.index("--labels")
        labels = args[k + 1].split(";")
        del args[k:k + 2]
    if labels is not None and len(labels) != len(args):
        sys.exit(f"--labels names {len(labels)} runs, but {len(args)} RUN_DIRs are given")
    rows = []
    interval = None
    for k, d in enumerate(args):
        t, load = read_load(d)
        if interval is None and len(t) > 1:
            interval = t[1] - t[0]
        maxima = [windowed_maximum(t, load, w) for w in windows]
        rows.append((labels[k] if labels else os.path.basename(os.path.normpath(d)), maxima))
    ms = [f"{w * interval * 1e3:.0f} ms" for w in windows]
    print("| run | " + " | ".join(ms) + " | at (1st / last window) |")
    print("|---|" + "---|" * (len(windows) + 1))
    for name, maxima in rows:
        cells = " | ".join(f"{m / 1e3:.1f}" for m, _ in maxima)
        print(f"| {name} | {cells} | {maxima[0][1]:.3f} / {maxima[-1][1]:.3f} s |")
    print(f"\nkN; the largest mean of the horizontal ice load over each window "
          f"(series interval {interval * 1e3:g} ms).")


if __name__ == "__main__":
    main()
