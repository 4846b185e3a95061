#!/usr/bin/env python3
"""Sweep one micro-parameter of a floe virtual-lab case and tabulate the
macro result: the measured sweeps of docs/lab.md (paper Figs 4, 6, 9, 12, 15).

usage: lab_sweep.py --replot NAME
       lab_sweep.py TEST CASE PARAMS VALUES... [--set S/E=V ...] [--floe PATH]
                    [--out NAME] [--scale S] [--label L]
  TEST    uniaxial | bending
  PARAMS  one entry, or several joined by ',' that all take each value
          (e.g. "Bonds/Normal strength,Bonds/Shear strength")
  --out   writes docs/figures/NAME.png and NAME.json (default: no files)
  --scale divide the values by S for the table/plot axis (e.g. 1e6 for MPa)

Each point runs `floe lab TEST CASE --set PARAM=VALUE --json` and reads the
JSON it prints; the table (Markdown) goes to stdout with the wall time of
every run beside it."""
import json
import os
import subprocess
import sys


import debian_python  # noqa: E402,F401  (re-executes under Debian's python3 if needed)
import tempfile


def plot(name, test, label, scale, rows):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    uni = test == "uniaxial"
    keys = ["compressive_modulus_Pa", "compressive_strength_Pa"] if uni else ["flexural_modulus_Pa", "flexural_strength_Pa"]
    names = {"compressive_modulus_Pa": "E_c (MPa)", "compressive_strength_Pa": "σ_c (MPa)",
             "flexural_modulus_Pa": "E_b (MPa)", "flexural_strength_Pa": "σ_b (MPa)"}
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), dpi=110)
    xs = [r["value"] / scale for r in rows]
    for ax, k in zip(axes, keys):
        ax.plot(xs, [r[k] / 1e6 for r in rows], "o-")
        ax.set_xlabel(label)
        ax.set_ylabel(names[k])
        ax.grid(alpha=0.3)
        ax.set_ylim(bottom=0)
    fig.suptitle(f"floe {test}: {label} sweep")
    fig.tight_layout()
    fig.savefig(f"docs/figures/{name}.png")


def main():
    args = sys.argv[1:]
    if args[:1] == ["--replot"]:
        # Redraw docs/figures/NAME.png from its NAME.json.
        name = args[1]
        with open(f"docs/figures/{name}.json") as f:
            d = json.load(f)
        plot(name, d["test"], d.get("label", d["params"][0]), d.get("scale", 1.0), d["rows"])
        return
    opts = {"--set": [], "--floe": ["build/floe"], "--out": [None], "--scale": ["1"], "--label": [None]}
    rest = []
    k = 0
    while k < len(args):
        if args[k] in opts:
            opts[args[k]].append(args[k + 1])
            k += 2
        else:
            rest.append(args[k])
            k += 1
    if len(rest) < 4:
        sys.exit(__doc__)
    test, case, params, values = rest[0], rest[1], rest[2].split(","), rest[3:]
    floe = opts["--floe"][-1]
    scale = float(opts["--scale"][-1])
    label = opts["--label"][-1] or params[0]
    rows = []
    for v in values:
        with tempfile.TemporaryDirectory() as tmp:
            cmd = [floe, "lab", test, case, "--json", "--set", f"Output/Directory={tmp}",
                   "--set", "Output/Progress=false", "--set", "Output/Snapshot interval=0"]
            for s in opts["--set"]:
                cmd += ["--set", s]
            for p in params:
                cmd += ["--set", f"{p}={v}"]
            res = subprocess.run(cmd, capture_output=True, text=True)
            if res.returncode != 0:
                sys.exit(f"lab_sweep: {' '.join(cmd)} failed:\n{res.stderr}")
            r = json.loads(res.stdout.strip().splitlines()[-1])
            r["value"] = float(v)
            rows.append(r)
            print(f"  {label} = {float(v) / scale:g}: done in {r['wall_time_s']:.1f} s", file=sys.stderr)
    uni = test == "uniaxial"
    keys = (["compressive_modulus_Pa", "compressive_strength_Pa", "poissons_ratio"] if uni
            else ["flexural_modulus_Pa", "flexural_strength_Pa"])
    names = {"compressive_modulus_Pa": "E_c (MPa)", "compressive_strength_Pa": "σ_c (MPa)",
             "poissons_ratio": "ν", "flexural_modulus_Pa": "E_b (MPa)",
             "flexural_strength_Pa": "σ_b (MPa)"}
    print(f"| {label} | " + " | ".join(names[k] for k in keys) + " | broken bonds | steps | wall time (s) |")
    print("|---" * (len(keys) + 4) + "|")
    for r in rows:
        cells = [f"{r[k] / 1e6:.4g}" if k.endswith("_Pa") else f"{r[k]:.3f}" for k in keys]
        print(f"| {r['value'] / scale:g} | " + " | ".join(cells) +
              f" | {int(r['broken_bonds'])} | {int(r['steps'])} | {r['wall_time_s']:.1f} |")
    out = opts["--out"][-1]
    if out:
        os.makedirs("docs/figures", exist_ok=True)
        with open(f"docs/figures/{out}.json", "w") as f:
            json.dump({"test": test, "case": case, "params": params, "set": opts["--set"],
                       "label": label, "scale": scale, "rows": rows}, f, indent=1)
        plot(out, test, label, scale, rows)


if __name__ == "__main__":
    main()
