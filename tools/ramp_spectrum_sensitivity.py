"""How the ramp statistics test's mean power spectrum depends on the load's
short spikes: the test's own spectrum (tests/integration/
ramp_failure_period_test.cc, from each run's first contact, Hann window,
its grid), then the same after a moving mean or a clip of the load, and
each run's own peak. An after-the-fact look, not a test.

usage: ramp_spectrum_sensitivity.py TEST_LOG [F0 DF]

TEST_LOG is a statistics test's log run with FLOE_TEST_VERBOSE=1 and
FLOE_TEST_KEEP_RUNS (the kept folders must still be there); F0 and DF are
the test's grid (default 0.3 Hz and 1/28 Hz, the 1 m/s test's), up to 5 Hz."""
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


def main():
    if len(sys.argv) not in (2, 4):
        sys.exit(__doc__)
    f0, df = (float(sys.argv[2]), float(sys.argv[3])) if len(sys.argv) == 4 else (0.3, 1 / 28)
    bins = int(round((5.0 - f0) / df)) + 1
    frequency = f0 + (5.0 - f0) * np.arange(bins) / (bins - 1)
    with open(sys.argv[1]) as f:
        blocks = [b for b in parse_blocks(f.read()) if b["T_b"] is not None and b["kept"]]
    if not blocks:
        sys.exit(f"{sys.argv[1]}: no finished statistics test with kept runs")
    for b in blocks:
        T_b = b["T_b"]
        runs = []
        for directory in b["kept"]:
            t, load, _, _ = load_history(directory, {})  # kN along +x, the ramp's drift
            k0 = int(np.argmax(load != 0))
            runs.append((t[k0:], load[k0:]))
        print(f"{b['name']}: L_b/v = {T_b:.3f} s")

        def mean_power(transform):
            return sum(amplitude_spectrum(t, transform(t, load), frequency) ** 2
                       for t, load in runs) / len(runs)

        def moving_mean(width):
            def apply(t, load):
                n = max(1, int(round(width / np.median(np.diff(t)))))
                return np.convolve(load, np.ones(n) / n, mode="same")
            return apply

        variants = [("the load as recorded (the test's)", lambda t, load: load)]
        variants += [(f"moving mean over {w} s", moving_mean(w)) for w in (0.01, 0.05, 0.1, 0.2)]
        variants += [(f"clipped at {c:.0f} kN", lambda t, load, c=c: np.minimum(load, c))
                     for c in (20, 30, 50)]
        for name, transform in variants:
            p = mean_power(transform)
            i = int(np.argmax(p))
            others = [j for j in np.argsort(p)[::-1] if abs(j - i) > 2][:2]
            print(f"  {name:36s} peak {1 / frequency[i]:5.2f} s ({1 / frequency[i] / T_b - 1:+.1%});"
                  " next: " + ", ".join(f"{1 / frequency[j]:.2f} s ({p[j] / p[i]:.2f})" for j in others))
        near = int(np.argmin(abs(frequency - 1 / T_b)))
        for (position, _), (t, load) in zip(b["placements"], runs):
            a = amplitude_spectrum(t, load, frequency) ** 2
            i = int(np.argmax(a))
            print(f"  run at {position}: {t[-1] - t[0]:.2f} s from first contact, peak"
                  f" {1 / frequency[i]:.2f} s, power at L_b/v {a[near] / a[i]:.2f} of it")


if __name__ == "__main__":
    main()
