#!/usr/bin/env python3
"""Plot a `floe study` (what accuracy costs in time): maximum ice load and
period against the varied value, with the measurement and its +-25% band,
and the wall time of each run; from DIR/study.csv, written to DIR/study.png.
Usage: plot_study.py STUDY_DIR [--title T] [--labels "A;B;..."]
--labels names the values on the axis (one per run, in the study's order),
for values too long to read there, such as lists of Scene/Effects.
A study with --seeds (replicas over the packing's seed) is drawn per value:
each run as a point, each value's mean with its standard error as a bar
(from study_means.csv); --labels then names the values, not the runs."""
import csv
import os
import sys

from plot_common import output_dir_and_title, periodic, plt  # noqa: E402


def main():
    d, title = output_dir_and_title(__doc__)
    path = os.path.join(d, "study.csv")
    if not os.path.exists(path):
        sys.exit(f"plot_study: {path} not found; run floe study first")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if int(rows[0].get("seed") or 0) > 0:
        return plot_replicas(d, title, rows)
    def number(v):
        try:
            return float(v)
        except ValueError:
            return None

    by_diameter = all(number(r["value"]) is not None and
                      abs(float(r["diameter_m"]) - number(r["value"])) < 1e-12 for r in rows)
    x = list(range(len(rows)))
    labels = [f"{float(r['diameter_m']) * 1e3:.1f} mm" if by_diameter
              else (r["value"] if len(r["value"]) <= 16 else r["value"][:14] + "..") for r in rows]
    if "--labels" in sys.argv:
        labels = [s.strip() for s in sys.argv[sys.argv.index("--labels") + 1].split(";")]
        if len(labels) != len(rows):
            sys.exit(f"plot_study: --labels gives {len(labels)} names for the {len(rows)} runs "
                     f"of {path}; give one per run, separated by ';'")
    P = float(rows[0]["measured_max_load_N"]) / 1e3
    T = float(rows[0]["measured_period_s"])
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), dpi=120)
    ax = axes[0]
    ax.plot(x, [float(r["max_load_N"]) / 1e3 for r in rows], "o-", label="floe maximum")
    if "held_max_N" in rows[0]:  # study.csv files written before floe reported it lack it
        ms = float(rows[0]["hold_time_s"]) * 1e3
        ax.plot(x, [float(r["held_max_N"]) / 1e3 for r in rows], "^-", label=f"floe, held {ms:.0f} ms")
    ax.plot(x, [float(r["mean_peak_N"]) / 1e3 for r in rows], "s--", label="floe mean peak")
    if P > 0:
        ax.axhline(P, color="k", ls="--", label=f"measured {P:.1f} kN")
        ax.axhspan(0.75 * P, 1.25 * P, color="k", alpha=0.08, label="+-25%")
    ax.set_ylabel("ice load (kN)")
    ax = axes[1]
    has_period = [periodic(r["peaks"]) for r in rows]
    ax.plot(x, [float(r["period_peaks_s"]) if p else float("nan") for r, p in zip(rows, has_period)],
            "o-", label="floe, peaks")
    ax.plot(x, [float(r["period_spectrum_s"]) if p else float("nan") for r, p in zip(rows, has_period)],
            "s--", label="floe, spectrum")
    for k, (r, p) in enumerate(zip(rows, has_period)):
        if not p:
            ax.text(k, 0.15 * T if T > 0 else 0.3, f"not periodic\n({r['peaks']} peaks)",
                    ha="center", fontsize=7)
    if T > 0:
        ax.axhline(T, color="k", ls="--", label=f"measured {T:.2f} s")
        ax.axhspan(0.75 * T, 1.25 * T, color="k", alpha=0.08, label="+-25%")
    ax.set_ylabel("load period (s)")
    ax = axes[2]
    ax.bar(x, [float(r["wall_s"]) / 60 for r in rows], color="tab:gray")
    for k, r in enumerate(rows):
        ax.text(k, float(r["wall_s"]) / 60, f"{int(r['particles'])} p", ha="center", va="bottom",
                fontsize=7)
    ax.set_ylabel("wall time (min)")
    for ax in axes:
        ax.set_xticks(x)
        ax.set_xticklabels(labels, fontsize=8, rotation=20)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    fig.suptitle(title or f"floe study: {os.path.basename(os.path.normpath(d))}", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "study.png"))
    print(f"plot_study: wrote {d}/study.png")


def plot_replicas(d, title, rows):
    """Each value's runs as points, their mean +- standard error as a bar."""
    with open(os.path.join(d, "study_means.csv")) as f:
        means = list(csv.DictReader(f))
    values = [m["value"] for m in means]
    labels = [v if len(v) <= 16 else v[:14] + ".." for v in values]
    labels = [v or "case" for v in labels]
    if "--labels" in sys.argv:
        labels = [s.strip() for s in sys.argv[sys.argv.index("--labels") + 1].split(";")]
        if len(labels) != len(values):
            sys.exit(f"plot_study: --labels gives {len(labels)} names for the {len(values)} "
                     f"values of {d}/study_means.csv; give one per value, separated by ';'")
    P = float(rows[0]["measured_max_load_N"]) / 1e3
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8), dpi=120)
    ax = axes[0]
    for key, mean_key, se_key, marker, name in (("max_load_N", "max_mean_N", "max_se_N", "o", "maximum"),
                                               ("held_max_N", "held_mean_N", "held_se_N", "^", "held")):
        for k, v in enumerate(values):
            ys = [float(r[key]) / 1e3 for r in rows if r["value"] == v]
            ax.plot([k] * len(ys), ys, marker, color="tab:gray", alpha=0.6, ms=4)
        ax.errorbar(range(len(values)), [float(m[mean_key]) / 1e3 for m in means],
                    yerr=[float(m[se_key]) / 1e3 for m in means], fmt=marker + "-", capsize=4,
                    label=f"{name}: mean +- standard error")
    if P > 0:
        ax.axhline(P, color="k", ls="--", label=f"measured {P:.1f} kN")
        ax.axhspan(0.75 * P, 1.25 * P, color="k", alpha=0.08, label="+-25%")
    ax.set_ylabel("ice load (kN)")
    ax.legend(fontsize=7)
    ax = axes[1]
    walls = [[float(r["wall_s"]) / 60 for r in rows if r["value"] == v] for v in values]
    ax.bar(range(len(values)), [sum(w) / len(w) for w in walls], color="tab:gray")
    ax.set_ylabel("wall time per run (min)")
    for ax in axes:
        ax.set_xticks(range(len(values)))
        ax.set_xticklabels(labels, fontsize=8, rotation=20)
        ax.grid(alpha=0.3)
    runs = ", ".join(sorted({r["seed"] for r in rows}, key=int))
    fig.suptitle(title or f"floe study: {os.path.basename(os.path.normpath(d))} (seeds {runs})",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "study.png"))
    print(f"plot_study: wrote {d}/study.png")


if __name__ == "__main__":
    main()
