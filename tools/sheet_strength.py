#!/usr/bin/env python3
"""Measure the strengths a field case's ice sheet really has, in floe's lab.

floe calibrates a field case's particles on the paper's lab specimens at
L = h (docs/calibration.md): an L x L section whose sphere centres fill the
box, L/D = 2.6 for JZ20-2. The sheet itself is built with its own layers
(Ice/Thickness = (n - 1) D sqrt(2/3) + D, 3 layers for both field cases) and
is loaded in the plane as well as in bending. This script builds specimens
of the sheet's own section from the case's calibrated particles and
measures:

  - in-plane direct tension (Scene/Test = uniaxial tension) along the HCP
    rows (x) and across them (y): the strength a wedge's splitting loads;
  - three-point bending of a wide beam of the sheet's layers (20/3 h span,
    as the calibration's beam), its peak moment per unit width M/b, and the
    flexural strength 6 (M/b) / h^2 on the ice's thickness h, against the
    case's target (the mean over DEM densities 700, 800, 900 kg/m^3: a
    single bending run's peak moves by +-6% with the node mass alone,
    tests/integration/lab_sph_test.cc);
  - the calibration's own beam (narrow, its centres filling an h x h box,
    the stress on that box), for reference: it is the specimen the
    calibration fits to the target.

Every stress is given on the ice's section: the width is the lattice's own
(rows x row spacing) and the thickness is h. The calibration's convention
(the box that holds the centres) is printed beside it.

Usage: sheet_strength.py CASE.prm [--set S/E=V ...] [--floe PATH] [--json]
(the --set overrides go to the case, e.g. Ice/Moment contribution=0.5 to
see what another calibration gives). About a minute for a field case.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def prm_value(text, entry):
    """The value of the last 'set ENTRY = value' in a .prm (comments off)."""
    m = re.findall(r"^\s*set\s+" + re.escape(entry) + r"\s*=\s*([^#\n]+)", text, re.M)
    if not m:
        sys.exit(f"sheet_strength: no '{entry}' in the case")
    return m[-1].strip()


def calibration(floe, case, sets):
    """The case's calibrated particle set, as `floe info` prints it."""
    cmd = [floe, "info", case] + [a for s in sets for a in ("--set", s)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    m = re.search(r"ice calibration \(.*?\): E ([\d.e+-]+) MPa, b_c ([\d.e+-]+) MPa, "
                  r"z ([\d.e+-]+), b_n ([\d.e+-]+) MPa, b_s ([\d.e+-]+) MPa, beta ([\d.e+-]+)",
                  out.stdout + out.stderr)
    if not m:
        sys.exit("sheet_strength: `" + " ".join(cmd) + "` printed no ice calibration "
                 "(the case needs subsection Ice with Calibration = floe):\n" + out.stderr)
    E, bc, z, bn, bs, beta = (float(v) for v in m.groups())
    return {"Particles/Young's modulus": E * 1e6, "Bonds/Bond modulus": bc * 1e6,
            "Bonds/Stiffness ratio": z, "Bonds/Normal strength": bn * 1e6,
            "Bonds/Shear strength": bs * 1e6, "Bonds/Moment contribution": beta}


def run(floe, case, overrides, work):
    cmd = [floe, "run", case, "--json"]
    for k, v in overrides.items():
        cmd += ["--set", f"{k}={v}"]
    cmd += ["--set", f"Output/Directory={work}", "--set", "Output/Progress=false",
            "--set", "Output/Snapshot interval=0"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("sheet_strength: " + " ".join(cmd) + " failed:\n" + out.stderr)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit(__doc__)
    case = args[0]
    sets = [args[i + 1] for i, a in enumerate(args) if a == "--set"]
    floe = next((args[i + 1] for i, a in enumerate(args) if a == "--floe"),
                os.path.join(ROOT, "build", "floe"))
    text = open(case).read()
    for s in sets:  # the overrides the geometry reads
        k, v = s.split("=", 1)
        text += f"\nset {k.split('/')[-1]} = {v}\n"
    h = float(prm_value(text, "Thickness"))
    D = float(prm_value(text, "Particle diameter"))
    rho_sph = float(prm_value(text, "SPH density"))
    sigma_f = float(prm_value(text, "Flexural strength"))
    micro = calibration(floe, case, sets)

    layer = D * math.sqrt(2.0 / 3.0)
    n_layers = round((h - D) / layer) + 1
    t_box = (n_layers - 1) * layer * (1 + 1e-6) + 1e-9  # as Ice/Thickness builds it
    row = D * math.sqrt(3.0) / 2.0  # row spacing across the rows (y); D along them (x)
    base = dict(micro)
    base.update({"Specimen/Particle diameter": D, "Particles/SPH density": rho_sph,
                 "Particles/DEM density": float(prm_value(text, "DEM density"))})
    tension_case = os.path.join(ROOT, "cases", "lab-tension", "case.prm")
    bending_case = os.path.join(ROOT, "cases", "lab-bending", "case.prm")
    rows = []
    with tempfile.TemporaryDirectory(prefix="floe-sheet-") as work:
        # Direct tension: 32 D long, 19 rows (or 17 columns) wide. The box
        # takes in the B layer's offset (row / 3 across the rows, D / 2 along
        # them), so every layer has the same rows and each row stands for
        # one row spacing of the sheet's width.
        for axis in ("x", "y"):
            n_across = 19 if axis == "x" else 17
            spacing, offset = (row, row / 3.0) if axis == "x" else (D, D / 2.0)
            width = ((n_across - 1) * spacing + offset) * (1 + 1e-6)
            length = 32 * D
            size = (length, width) if axis == "x" else (width, length)
            o = dict(base)
            o.update({"Loading/Tension axis": axis,
                      "Specimen/Size": f"{size[0]}, {size[1]}, {t_box}",
                      "Loading/Maximum displacement": 0.002 * length})
            r = run(floe, tension_case, o, os.path.join(work, "t" + axis))
            b = n_across * spacing
            rows.append({"test": "tension along the rows (x)" if axis == "x"
                         else "tension across the rows (y)",
                         "peak_load_N": r["peak_load_N"],
                         "strength_on_h_Pa": r["peak_load_N"] / (b * h),
                         "strength_on_box_Pa": r["tensile_strength_Pa"]})
        # Bending: the calibration's beam (its centres in an h x h box, the
        # stress on that box) and a wide beam of the sheet's layers (19 rows).
        span = 20.0 / 3.0 * h
        for name, wide in (("bending, the calibration's h x h beam", False),
                           ("bending, a wide beam of the sheet's layers", True)):
            width = (18 * row + row / 3.0) * (1 + 1e-6) if wide else h
            thick = t_box if wide else h
            b = 19 * row if wide else h
            loads, box = [], []
            for rho in (700.0, 800.0, 900.0):
                o = dict(base)
                o.update({"Particles/DEM density": rho,
                          "Specimen/Size": f"{28.0 / 3.0 * h}, {width}, {thick}",
                          "Loading/Span": span, "Loading/Roller radius": D,
                          "Loading/Indenter radius": D,
                          "Loading/Maximum displacement": 0.005 * span})
                r = run(floe, bending_case, o, os.path.join(work, f"b{len(rows)}-{rho:.0f}"))
                loads.append(r["peak_load_N"])
                box.append(r["flexural_strength_Pa"])
            F = sum(loads) / len(loads)
            M_per_b = F * span / 4.0 / b
            rows.append({"test": name, "peak_load_N": F,
                         "peak_loads_N": loads,
                         "moment_per_width_Nm_per_m": M_per_b,
                         "strength_on_h_Pa": 6.0 * M_per_b / h ** 2,
                         "strength_on_box_Pa": sum(box) / len(box)})
    result = {"case": case, "h_m": h, "D_m": D, "layers": n_layers, "micro": micro,
              "flexural_target_Pa": sigma_f,
              "target_moment_per_width_Nm_per_m": sigma_f * h * h / 6.0, "tests": rows}
    if "--json" in args:
        print(json.dumps(result))
        return
    print(f"{case}: h = {h} m, D = {D} m, {n_layers} layers; calibrated b_c "
          f"{micro['Bonds/Bond modulus'] / 1e6:.4g} MPa, z {micro['Bonds/Stiffness ratio']}, "
          f"b_n {micro['Bonds/Normal strength'] / 1e6:.4g} MPa, b_s "
          f"{micro['Bonds/Shear strength'] / 1e6:.4g} MPa, beta {micro['Bonds/Moment contribution']}")
    print(f"target: flexural strength {sigma_f / 1e6:.3g} MPa "
          f"(M/b = sigma_f h^2 / 6 = {sigma_f * h * h / 6e3:.3g} kN m/m)")
    print(f"{'test':46s} {'peak (kN)':>10s} {'on h (MPa)':>11s} {'box (MPa)':>10s} {'on h / sigma_f':>14s}")
    for r in rows:
        ratio = r["strength_on_h_Pa"] / sigma_f
        print(f"{r['test']:46s} {r['peak_load_N'] / 1e3:10.2f} {r['strength_on_h_Pa'] / 1e6:11.4f} "
              f"{r['strength_on_box_Pa'] / 1e6:10.4f} {ratio:14.2f}")


if __name__ == "__main__":
    main()
