"""The ramp statistics tests' results, plotted from their log.

usage: plot_ramp_statistics.py TEST_LOG OUTPUT_PREFIX

TEST_LOG is the output of
  FLOE_TEST_VERBOSE=1 ./tests/floe_ramp_period_tests --gtest_filter='*FailureStatistics*'
(tests/integration/ramp_failure_period_test.cc). For each statistics test in
it, OUTPUT_PREFIX-<test>.png shows
  - each placement's failures in time (one row a placement),
  - the pooled intervals between failures over L_b/v, with the test's bands
    (50% for a failure neither missed nor doubled, 30% for the median),
  - the placements' mean power spectrum of the load against period, with
    L_b/v and its 30% band.
L_b/v is the one the test printed (from its virtual bending test), not a
number of this script's. If the test ran with FLOE_TEST_KEEP_RUNS and the
kept folders it names are still there, OUTPUT_PREFIX-<test>-loads.png
shows each placement's load along the drift (the sum of the contact
groups' Fx in series.h5, as the test takes it) with its failures marked."""
import os
import re
import sys

from plot_common import matplotlib, plt
import matplotlib.ticker  # noqa: E402,F401  (the spectrum's period axis)
from plot_ice_load import load_history

import numpy as np


def parse_blocks(text):
    """One dict per '[ RUN ]' block of a statistics test."""
    blocks = []
    for chunk in re.split(r"^\[ RUN      \] ", text, flags=re.M)[1:]:
        name = chunk.splitlines()[0].strip()
        if "FailureStatistics" not in name:
            continue
        b = {"name": name.split(".")[-1], "placements": [], "intervals": [], "kept": [],
             "frequency": [], "power": [], "T_b": None, "passed": "[       OK ]" in chunk}
        lines = chunk.splitlines()
        k = 0
        while k < len(lines):
            line = lines[k]
            m = re.match(r"\[ placement \] Specimen/Position = (.*), load spectrum's period (\S+) s", line)
            if m:
                times = []
                k += 1
                while k < len(lines) and lines[k].startswith("  t = "):
                    times.append(float(lines[k].split()[2]))
                    k += 1
                b["placements"].append((m.group(1), times))
                continue
            m = re.match(r"\[ kept      \] .* -> (.*)$", line)
            if m:
                b["kept"].append(m.group(1).strip())
            m = re.match(r"\[ pooled    \] \d+ intervals \(s\):(.*)", line)
            if m:
                b["intervals"] = [float(x) for x in m.group(1).split()]
            if line.startswith("[ spectrum  ]"):
                k += 1
                while k < len(lines) and re.match(r"\s+[-0-9.e+]+, [-0-9.e+]+$", lines[k]):
                    f, p = lines[k].split(",")
                    b["frequency"].append(float(f))
                    b["power"].append(float(p))
                    k += 1
                continue
            m = re.search(r"median interval \(s\)\s+measured \S+\s+expected (\S+)", line)
            if m:
                b["T_b"] = float(m.group(1))
            k += 1
        blocks.append(b)
    return blocks


def plot_block(b, path):
    T_b = b["T_b"]
    if T_b is None:
        print(f"{b['name']}: skipped, the log has no 'median interval' line (the test did not"
              " finish, or ran without FLOE_TEST_VERBOSE=1)", file=sys.stderr)
        return
    fig, (ax_t, ax_h, ax_s) = plt.subplots(1, 3, figsize=(15, 4.2))

    for row, (position, times) in enumerate(b["placements"]):
        ax_t.plot(times, [row] * len(times), "o", color="C0")
    ax_t.set_yticks(range(len(b["placements"])))
    ax_t.set_yticklabels([position for position, _ in b["placements"]], fontsize=7)
    ax_t.set_xlim(left=0)
    ax_t.set_ylim(-0.5, len(b["placements"]) - 0.3)
    ax_t.set_xlabel("time of failure (s)")
    ax_t.set_ylabel("Specimen/Position (m)")
    ax_t.set_title("strip failures in each run")

    r = np.array(b["intervals"]) / T_b
    ax_h.hist(r, bins=np.arange(0, 2.6, 0.1), color="C0", edgecolor="k")
    ax_h.axvspan(0.5, 1.5, color="C2", alpha=0.12, label="within 50% (≥ 2/3 asked)")
    ax_h.axvspan(0.7, 1.3, color="C2", alpha=0.2, label="within 30% (median asked)")
    if len(r):
        ax_h.axvline(np.median(r), color="C3", label=f"median {np.median(r):.2f}")
    ax_h.set_xlabel("interval / (L_b/v)")
    ax_h.set_ylabel("intervals")
    ax_h.set_title(f"{len(r)} pooled intervals, L_b/v = {T_b:.2f} s")
    ax_h.legend(fontsize=8)

    f = np.array(b["frequency"])
    p = np.array(b["power"])
    if len(f):
        ax_s.plot(1.0 / f, p / p.max(), color="C0")
        ax_s.axvline(1.0 / f[np.argmax(p)], color="C3", label=f"peak {1.0 / f[np.argmax(p)]:.2f} s")
    ax_s.axvspan(0.7 * T_b, 1.3 * T_b, color="C2", alpha=0.2, label="L_b/v ± 30%")
    ax_s.axvline(T_b, color="C2")
    ax_s.set_xscale("log")
    ax_s.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax_s.xaxis.set_minor_formatter(matplotlib.ticker.ScalarFormatter())
    ax_s.tick_params(axis="x", which="minor", labelsize=7)
    ax_s.set_xlabel("period (s)")
    ax_s.set_ylabel("mean power / its maximum")
    ax_s.set_title("mean power spectrum of the load")
    ax_s.legend(fontsize=8)

    fig.suptitle(f"{b['name']}: {'passed' if b['passed'] else 'failed'}")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    print(path)


def plot_loads(b, path):
    """Each kept run's load along the drift, its failures marked."""
    if not b["kept"] or not all(os.path.exists(os.path.join(d, "series.h5")) for d in b["kept"]):
        return
    n = len(b["kept"])
    fig, axes = plt.subplots(n, 1, figsize=(12, 1.9 * n), sharex=True, squeeze=False)
    for ax, directory, (position, times) in zip(axes[:, 0], b["kept"], b["placements"]):
        t, load_kN, _, _ = load_history(directory, {})  # along +x, the ramp's drift
        ax.plot(t, load_kN, lw=0.5, color="C0")
        for f in times:
            ax.axvline(f, color="C3", lw=0.8)
        ax.set_ylabel("Fx (kN)")
        ax.set_title(f"Specimen/Position = {position} (red: the strip's failures)", fontsize=8)
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=70)
    print(path)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        blocks = parse_blocks(f.read())
    if not blocks:
        sys.exit(f"{sys.argv[1]}: no statistics test in this log")
    for b in blocks:
        plot_block(b, f"{sys.argv[2]}-{b['name']}.png")
        if b["T_b"] is not None:
            plot_loads(b, f"{sys.argv[2]}-{b['name']}-loads.png")


if __name__ == "__main__":
    main()
