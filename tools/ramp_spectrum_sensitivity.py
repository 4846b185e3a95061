"""How the ramp statistics test's mean power spectrum depends on the load's
short spikes: the test's own spectrum (tests/integration/
ramp_failure_period_test.cc, from each run's first contact, Hann window,
its grid), then the same after a moving mean or a clip of the load, of the
load's interval mean where series.h5 records it (<group>_Fx_mean), and
each run's own peak. An after-the-fact look, not a test.

usage: ramp_spectrum_sensitivity.py TEST_LOG [F0 DF]
       ramp_spectrum_sensitivity.py --runs T_B F0 DF DIR...

TEST_LOG is a statistics test's log run with FLOE_TEST_VERBOSE=1 and
FLOE_TEST_KEEP_RUNS (the kept folders must still be there); F0 and DF are
the test's grid (default 0.3 Hz and 1/28 Hz, the 1 m/s test's), up to 5 Hz.
--runs takes the run folders themselves (floe run outputs of the ramp) and
L_b/v = T_B (s)."""
import os
import sys

from plot_ice_load import load_history
from plot_ramp_statistics import parse_blocks

import numpy as np


def amplitude_spectrum(t, f, frequency):
    """analysis/ice_load_analysis.cc's Hann-windowed amplitude spectrum."""
    dt = 0.5 * (np.r_[t[1:], t[-1]] - np.r_[t[0], t[:-1]])
    mean = np.sum(f * dt) / np.sum(dt)
    w = 0.5 * (1 - np.cos(2 * np.pi * (t - t[0]) / (t[-1] - t[0]))) * dt
    x = w * (f - mean)
    phase = 2 * np.pi * np.outer(frequency, t - t[0])
    return 2 * np.hypot(np.cos(phase) @ x, np.sin(phase) @ x) / w.sum()


def report(name, T_b, placements, frequency):
    """Print the variants' mean spectrum peaks and each run's own peak for
    the runs in `placements`, a list of (Specimen/Position, folder)."""
    def first_contact(t, load):
        k0 = int(np.argmax(load != 0))
        return t[k0:], load[k0:]

    # kN along +x, the ramp's drift
    runs = [first_contact(*load_history(d, {})[:2]) for _, d in placements]
    print(f"{name}: L_b/v = {T_b:.3f} s")

    def mean_power(series):
        return sum(amplitude_spectrum(t, load, frequency) ** 2 for t, load in series) / len(series)

    def moving_mean(width):
        def apply(t, load):
            n = max(1, int(round(width / np.median(np.diff(t)))))
            return np.convolve(load, np.ones(n) / n, mode="same")
        return apply

    transforms = [("the load as recorded (the test's)", lambda t, load: load)]
    transforms += [(f"moving mean over {w} s", moving_mean(w)) for w in (0.01, 0.05, 0.1, 0.2)]
    transforms += [(f"clipped at {c:.0f} kN", lambda t, load, c=c: np.minimum(load, c))
                   for c in (20, 30, 50)]
    variants = [(n, [(t, f(t, load)) for t, load in runs]) for n, f in transforms]
    if all(has_interval_mean(d) for _, d in placements):
        # from the sampled record's first contact, as the test does
        mean = [load_history(d, {"load_record": "interval mean"})[:2] for _, d in placements]
        variants.append(("the interval mean (<group>_Fx_mean)",
                         [(tm[-len(t):], fm[-len(t):]) for (t, _), (tm, fm) in zip(runs, mean)]))
    for variant, series in variants:
        p = mean_power(series)
        i = int(np.argmax(p))
        others = [j for j in np.argsort(p)[::-1] if abs(j - i) > 2][:2]
        print(f"  {variant:36s} peak {1 / frequency[i]:5.2f} s ({1 / frequency[i] / T_b - 1:+.1%});"
              " next: " + ", ".join(f"{1 / frequency[j]:.2f} s ({p[j] / p[i]:.2f})" for j in others))
    near = int(np.argmin(abs(frequency - 1 / T_b)))
    for (position, _), (t, load) in zip(placements, runs):
        a = amplitude_spectrum(t, load, frequency) ** 2
        i = int(np.argmax(a))
        print(f"  run at {position}: {t[-1] - t[0]:.2f} s from first contact, peak"
              f" {1 / frequency[i]:.2f} s, power at L_b/v {a[near] / a[i]:.2f} of it")


def has_interval_mean(directory):
    import h5py

    with h5py.File(os.path.join(directory, "series.h5"), "r") as h:
        return any(k.endswith("_Fx_mean") for k in h["series"].keys())


def main():
    args = sys.argv[1:]
    by_folder = bool(args) and args[0] == "--runs"
    if (by_folder and len(args) < 5) or (not by_folder and len(args) not in (1, 3)):
        sys.exit(__doc__)
    if by_folder:
        T_b, f0, df = (float(x) for x in args[1:4])
    else:
        f0, df = (float(args[1]), float(args[2])) if len(args) == 3 else (0.3, 1 / 28)
    bins = int(round((5.0 - f0) / df)) + 1
    frequency = f0 + (5.0 - f0) * np.arange(bins) / (bins - 1)
    if by_folder:
        report("runs", T_b, [(d, d) for d in args[4:]], frequency)
        return
    with open(args[0]) as f:
        blocks = [b for b in parse_blocks(f.read()) if b["T_b"] is not None and b["kept"]]
    if not blocks:
        sys.exit(f"{args[0]}: no finished statistics test with kept runs")
    for b in blocks:
        placements = [(position, d) for (position, _), d in zip(b["placements"], b["kept"])]
        report(b["name"], b["T_b"], placements, frequency)


if __name__ == "__main__":
    main()
