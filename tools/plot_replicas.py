#!/usr/bin/env python3
"""Plot replicas of a field run side by side: the horizontal ice load of
several runs that differ only in the packing's seed, one panel per group
(a sheet width, a model), each run one line with its maximum marked, and
the group's mean maximum drawn across the panel. An optional band (the
registered acceptance interval of a test, in kN) is shaded on every panel.
Each run directory is a `floe run` output (series.h5 and
ice_load_analysis.json; `floe analyse` rewrites the latter).

    python3 tools/plot_replicas.py OUT.png --group "LABEL" DIR [DIR ...]
                                   [--group "LABEL" DIR ...] [--band LO,HI]
                                   [--title T]

For the replicas of one `floe study --seeds`, tools/plot_study.py draws
the study's table; this script is for runs made one by one (the registered
width test in docs/validation.md)."""
import json
import os
import statistics
import sys

from plot_common import plt  # noqa: E402
from plot_ice_load import load_history  # noqa: E402


def parse(args):
    groups, band, title, out = [], None, None, None
    k = 0
    while k < len(args):
        a = args[k]
        if a == "--group":
            if k + 1 >= len(args):
                sys.exit("--group needs a label")
            groups.append((args[k + 1], []))
            k += 2
        elif a == "--band":
            try:
                lo, hi = (float(v) for v in args[k + 1].split(","))
            except (IndexError, ValueError):
                sys.exit("--band takes two numbers in kN, LO,HI (--band 130.4,144.2)")
            band = (lo, hi)
            k += 2
        elif a == "--title":
            title = args[k + 1]
            k += 2
        elif out is None:
            out = a
            k += 1
        elif groups:
            groups[-1][1].append(a)
            k += 1
        else:
            sys.exit(f"{a}: a run directory comes after a --group LABEL")
    if out is None or not groups or any(not dirs for _, dirs in groups):
        sys.exit(__doc__)
    return out, groups, band, title


def main():
    out, groups, band, title = parse(sys.argv[1:])
    fig, axes = plt.subplots(len(groups), 1, figsize=(8, 2.8 * len(groups)), sharex=True,
                             squeeze=False)
    for ax, (label, dirs) in zip(axes[:, 0], groups):
        maxima = []
        for d in dirs:
            f = os.path.join(d, "ice_load_analysis.json")
            if not os.path.exists(f):
                sys.exit(f"{f}: no such file (run `floe analyse` on the case of {d})")
            with open(f) as fh:
                a = json.load(fh)
            t, fx = load_history(d, a)[:2]
            name = os.path.basename(os.path.normpath(d))
            # floe study names its replicas VALUE-seedN: the seed says which
            if "-seed" in name:
                name = "seed " + name.rsplit("-seed", 1)[1]
            line, = ax.plot(t, fx, lw=0.6, label=f"{name}: {a['max_load_N'] / 1e3:.1f} kN")
            ax.plot([a["time_of_max_s"]], [a["max_load_N"] / 1e3], "o", color=line.get_color())
            maxima.append(a["max_load_N"] / 1e3)
        if band:
            ax.axhspan(band[0], band[1], color="0.85", zorder=0, label="registered band")
        mean = statistics.mean(maxima)
        ax.axhline(mean, color="k", ls="--", lw=0.8, label=f"mean maximum {mean:.1f} kN")
        top = max(maxima + ([band[1]] if band else []))
        ax.set_ylim(0, 1.35 * top)  # room for the legend above the loads
        ax.set_ylabel("horizontal load (kN)")
        ax.set_title(label, fontsize=10)
        ax.legend(fontsize=7, loc="upper left", ncol=2)
    axes[-1, 0].set_xlabel("time (s)")
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"written: {out}")


if __name__ == "__main__":
    main()
