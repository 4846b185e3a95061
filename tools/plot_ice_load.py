#!/usr/bin/env python3
"""Plot a floe field run (an ice sheet against a structure): the ice-load
history along the drift with its peaks, the measured maximum and period
drawn on it, and its amplitude spectrum; from <dir>/series.h5 and the
analysis floe wrote beside it (<dir>/ice_load_analysis.json,
<dir>/ice_load_spectrum.csv; `floe analyse CASE` rewrites them). With
Loading/Rubble clearing the mass cleared so far (<dir>/rubble_cleared.csv)
is drawn on a right axis. Writes <dir>/ice_load.png and <dir>/ice_load_spectrum.png.
Usage: plot_ice_load.py OUTPUT_DIR [--title T]"""
import csv
import json
import os
import sys

from plot_common import output_dir_and_title, periodic, plt  # noqa: E402


def load_history(d, analysis):
    """Time and the summed ice load along the drift (kN), vertical (kN): the
    record the analysis used (Field reference/Load record: the sampled
    force, or its mean over each series interval)."""
    import h5py

    mean = "_mean" if analysis.get("load_record") == "interval mean" else ""
    with h5py.File(os.path.join(d, "series.h5"), "r") as h:
        s = h["series"]
        t = s["time"][()]
        groups = sorted({k[:-3] for k in s.keys() if k.endswith("_Fx")})
        fx = sum(s[g + "_Fx" + mean][()] for g in groups)
        fy = sum(s[g + "_Fy" + mean][()] for g in groups)
        fz = sum(s[g + "_Fz" + mean][()] for g in groups)
    drift = [float(x) for x in analysis.get("drift", [1.0, 0.0, 0.0])]
    along = (fx * drift[0] + fy * drift[1] + fz * drift[2]) / 1e3
    return t, along, fz / 1e3, groups


def plot_cleared_mass(d, ax):
    """With Loading/Rubble clearing: the mass cleared so far (rubble_cleared.csv), on a right axis."""
    path = os.path.join(d, "rubble_cleared.csv")
    if not os.path.exists(path):
        return
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    t, mass, total = [0.0], [0.0], 0.0
    for r in rows:
        total += float(r["mass_kg"])
        t += [float(r["time_s"])] * 2
        mass += [mass[-1], total / 1e3]
    right = ax.twinx()
    right.plot(t, mass, color="tab:blue", lw=1.0, alpha=0.7)
    right.set_ylabel("rubble cleared (t)", color="tab:blue")
    right.tick_params(axis="y", colors="tab:blue")


def main():
    d, title = output_dir_and_title(__doc__)
    path = os.path.join(d, "ice_load_analysis.json")
    if not os.path.exists(path):
        sys.exit(f"plot_ice_load: {path} not found; run floe run (or floe analyse) on the case first")
    with open(path) as f:
        a = json.load(f)
    t, along, fz, groups = load_history(d, a)

    fig, ax = plt.subplots(figsize=(8.0, 4.4), dpi=120)
    ax.plot(t, along, lw=0.5, color="0.55", label="floe: horizontal (" + " + ".join(groups) + ")")
    ax.plot(t, -fz, lw=0.5, color="tab:green", alpha=0.6, label="floe: vertical (downward)")
    peaks = [a["peaks"][k] for k in sorted(a["peaks"], key=int)]
    if peaks:
        ax.plot([p["time_s"] for p in peaks], [p["load_N"] / 1e3 for p in peaks], "v",
                color="tab:red", label=f"load peaks (mean {a['mean_peak_N'] / 1e3:.1f} kN)")
    failures = [a["failure_events"][k] for k in sorted(a.get("failure_events", {}), key=int)]
    for k, e in enumerate(failures):
        # The sheet's failures ahead of the structure (analysis/failure_events.h).
        ax.axvline(e["start_s"], color="tab:orange", lw=1.0, alpha=0.8,
                   label=(f"sheet failures ({len(failures)}"
                          + (f", period {a['period_failures_s']:.2f} s)" if len(failures) >= 3 else ")"))
                   if k == 0 else None)
    ax.axhline(a["max_load_N"] / 1e3, color="tab:red", lw=0.8, ls=":",
               label=f"floe maximum {a['max_load_N'] / 1e3:.1f} kN")
    if a.get("held_max_N", 0) > 0:
        # The largest mean over Field reference/Hold time (a spike of a few
        # ms can make the maximum; this is the load the ice holds).
        ax.axhline(a["held_max_N"] / 1e3, color="tab:red", lw=0.8, ls="-", alpha=0.5,
                   label=f"held for {a['hold_time_s'] * 1e3:.0f} ms {a['held_max_N'] / 1e3:.1f} kN")
    if a.get("measured_max_load_N", 0) > 0:
        ax.axhline(a["measured_max_load_N"] / 1e3, color="k", lw=1.0, ls="--",
                   label=f"measured maximum {a['measured_max_load_N'] / 1e3:.1f} kN")
    T = a.get("measured_period_s", 0)
    if T > 0 and peaks:
        # The measured period as a ruler of ticks from the first load peak.
        t0 = peaks[0]["time_s"]
        k = 0
        while t0 + k * T <= t[-1]:
            ax.axvline(t0 + k * T, color="k", lw=0.6, ls=":", alpha=0.7,
                       label=f"measured period {T:.2f} s" if k == 0 else None)
            k += 1
    if a.get("iso") == "cone":
        ax.axhline(a["iso_croasdale_H_N"] / 1e3, color="tab:purple", lw=0.8, ls="-.",
                   label=f"ISO 19906 Croasdale {a['iso_croasdale_H_N'] / 1e3:.0f} kN")
    if a.get("iso") == "vertical":
        ax.axhline(a["iso_crushing_N"] / 1e3, color="tab:purple", lw=0.8, ls="-.",
                   label=f"ISO 19906 crushing {a['iso_crushing_N'] / 1e3:.0f} kN")
    plot_cleared_mass(d, ax)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("ice load (kN)")
    periods = (f"period {a['period_peaks_s']:.2f} s (peaks), {a['period_spectrum_s']:.2f} s (spectrum)"
               if periodic(len(peaks)) else f"not periodic ({len(peaks)} load peaks)")
    ax.set_title(title or f"{os.path.basename(os.path.normpath(d))}: {periods}", fontsize=10)
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "ice_load.png"))
    plt.close(fig)

    with open(os.path.join(d, "ice_load_spectrum.csv")) as f:
        rows = list(csv.DictReader(f))
    fr = [float(r["frequency_Hz"]) for r in rows]
    am = [float(r["amplitude_N"]) / 1e3 for r in rows]
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=120)
    ax.plot(fr, am, color="tab:blue", lw=1.0, label="floe (Hann window, from the first contact)")
    if a["period_spectrum_s"] > 0:
        ratio = a.get("spectrum_peak_ratio", 0)  # runs before 2026-12-24 lack it
        stands = f", {ratio:.2f} x the next peak" if ratio > 0 else ""
        edge = ", at the band's end" if a.get("spectrum_peak_at_band_edge") else ""
        ax.axvline(1.0 / a["period_spectrum_s"], color="tab:blue", ls=":",
                   label=f"floe dominant {1.0 / a['period_spectrum_s']:.3f} Hz{stands}{edge}")
    if T > 0:
        ax.axvline(1.0 / T, color="k", ls="--", label=f"measured {1.0 / T:.3f} Hz ({T:.2f} s)")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("amplitude (kN)")
    ax.set_title("ice-load amplitude spectrum", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "ice_load_spectrum.png"))
    plt.close(fig)
    plot_breaks(d)
    print(f"plot_ice_load: wrote {d}/ice_load.png, {d}/ice_load_spectrum.png and {d}/ice_breaks.png")


def plot_breaks(d):
    """Where and when bonds broke, in plan view: the failure mode at a glance
    (circumferential cracks for bending on a cone, a line along the drift for
    splitting, a band at the front for crushing)."""
    import h5py

    with h5py.File(os.path.join(d, "series.h5"), "r") as h:
        if "bond_breaks" not in h or len(h["bond_breaks"]["time"]) == 0:
            return
        b = h["bond_breaks"]
        t, x, y, mode = b["time"][()], b["x"][()], b["y"][()], b["mode"][()]
    fig, ax = plt.subplots(figsize=(6.4, 5.6), dpi=90)
    for m, marker, name in ((1, "o", "tension"), (2, "^", "shear")):
        s = mode == m
        if s.any():
            sc = ax.scatter(x[s], y[s], c=t[s], s=4, marker=marker, cmap="viridis",
                            vmin=t.min(), vmax=t.max(), label=f"{name} ({int(s.sum())})")
    fig.colorbar(sc, ax=ax, label="time of failure (s)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m), along the drift")
    ax.set_ylabel("y (m)")
    ax.set_title("broken bonds (plan view)", fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "ice_breaks.png"))
    plt.close(fig)


if __name__ == "__main__":
    main()
