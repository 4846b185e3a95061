#!/usr/bin/env python3
"""Calibrate the bonds of a random-packed ice sheet (Specimen/Lattice = random)
on specimens of the sheet's own section.

floe's lab calibration (floe calibrate) fits HCP specimens of L = h, which a
random packing cannot fill: a 0.32 m box holds only 2.6 spheres of 121.6 mm
across, and a random packing of it jams far below the sheet's fraction.
This script measures instead what the field's sheet is loaded by, on
specimens as thick as the sheet and 2 m wide, built by the same random
packing (Packing fraction, Bond gap and seed as the case sets them):

  - the in-plane modulus E from direct tension along x and y (Scene/Test =
    uniaxial tension, 32 D long), on the sheet's section (width + D) x h;
  - the flexural strength from three-point bending of a 2 m wide beam of the
    sheet (20/3 h span, the calibration's), 6 (M/b) / h^2 with b = width + D,
    as the mean over DEM densities 700, 800, 900 kg/m^3 (the node mass
    moves a single beam's peak by a few per cent).

Both scale linearly: E with the bond modulus b_c (in tension only the bonds
carry load), the strength with b_n and b_s together (brittle bonds, the
same stiffness). So the script scales b_c to the case's Ice/Compressive
modulus and b_n, b_s to its Ice/Flexural strength, remeasures, and repeats
until both are within 2% (at most 4 rounds). The stiffness ratio z, the
ratio b_s/b_n and the bonds' moment contribution beta are kept (--z,
--shear-ratio, --beta; beta 0 by default, as floe's HCP calibration); the
compressive strength is not fitted (the lab's compression specimen cannot be
random at this D). A larger beta makes the bonds' bending moments count in
their failure: the beam then needs stronger bonds for the same sigma_f, and
the sheet is stronger in its plane for the same bending strength.

Usage: calibrate_random_sheet.py CASE.prm [--set S/E=V ...] [--z Z]
       [--shear-ratio R] [--beta B] [--floe PATH] [--json]
Prints the --set lines that give a run these bonds (with Ice/Calibration =
none). About a minute.
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sheet_strength import ROOT, prm_value, run  # noqa: E402

WIDTH = 2.0  # m across the specimens: about 16 D at 121.6 mm


def measure(floe, base, h, D, work, tag):
    """E (tension, mean of x and y) and sigma_f (wide beam) on (W + D) x h."""
    t_box = float(base["Specimen/Size"].split(",")[2])
    length = 32 * D
    E, st = [], []
    for axis in ("x", "y"):
        o = dict(base)
        size = (length, WIDTH) if axis == "x" else (WIDTH, length)
        o.update({"Loading/Tension axis": axis,
                  "Specimen/Size": f"{size[0]}, {size[1]}, {t_box}",
                  "Loading/Maximum displacement": 0.002 * length})
        r = run(floe, os.path.join(ROOT, "cases", "lab-tension", "case.prm"), o,
                os.path.join(work, f"{tag}-t{axis}"))
        # floe reports E_t and sigma_t on the box that holds the centres.
        box = WIDTH * t_box
        E.append(r["tensile_modulus_Pa"] * box / ((WIDTH + D) * h))
        st.append(r["peak_load_N"] / ((WIDTH + D) * h))
    span = 20.0 / 3.0 * h
    loads = []
    for rho in (700.0, 800.0, 900.0):
        o = dict(base)
        o.update({"Particles/DEM density": rho,
                  "Specimen/Size": f"{28.0 / 3.0 * h}, {WIDTH}, {t_box}",
                  "Loading/Span": span, "Loading/Roller radius": D,
                  "Loading/Indenter radius": D, "Loading/Maximum displacement": 0.005 * span})
        r = run(floe, os.path.join(ROOT, "cases", "lab-bending", "case.prm"), o,
                os.path.join(work, f"{tag}-b{rho:.0f}"))
        loads.append(r["peak_load_N"])
    M_per_b = sum(loads) / len(loads) * span / 4.0 / (WIDTH + D)
    return {"E_Pa": sum(E) / 2, "E_x_Pa": E[0], "E_y_Pa": E[1],
            "tension_x_Pa": st[0], "tension_y_Pa": st[1],
            "flexural_Pa": 6.0 * M_per_b / h ** 2, "beam_peaks_N": loads}


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        sys.exit(__doc__)
    case = args[0]
    sets = [args[i + 1] for i, a in enumerate(args) if a == "--set"]

    def option(name, default):
        return next((args[i + 1] for i, a in enumerate(args) if a == name), default)

    floe = option("--floe", os.path.join(ROOT, "build", "floe"))
    text = open(case).read()
    for s in sets:
        k, v = s.split("=", 1)
        text += f"\nset {k.split('/')[-1]} = {v}\n"

    def value(entry, default=None):
        try:
            return prm_value(text, entry)
        except SystemExit:
            if default is None:
                raise
            return default

    h = float(value("Thickness"))
    D = float(value("Particle diameter"))
    E_target = float(value("Compressive modulus"))
    sf_target = float(value("Flexural strength"))
    z = float(option("--z", value("Stiffness ratio", "0.64")))
    shear_ratio = float(option("--shear-ratio", "2.78"))
    beta = float(option("--beta", "0"))
    if not 0.0 <= beta <= 1.0:
        sys.exit(f"calibrate_random_sheet.py: --beta {beta} is outside 0..1 "
                 "(Bonds/Moment contribution)")
    layer = D * (2.0 / 3.0) ** 0.5
    n_layers = round((h - D) / layer) + 1
    t_box = (n_layers - 1) * layer * (1 + 1e-6) + 1e-9  # as the sheet's Size
    base = {"Specimen/Particle diameter": D, "Specimen/Lattice": "random",
            "Specimen/Packing fraction": value("Packing fraction", "0.55"),
            "Specimen/Bond gap": value("Bond gap", "0.1"),
            "Specimen/Packing seed": value("Packing seed", "1"),
            "Specimen/Size": f"1, 1, {t_box}",
            "Particles/Young's modulus": E_target,
            "Particles/SPH density": float(value("SPH density")),
            "Particles/DEM density": float(value("DEM density")),
            "Bonds/Stiffness ratio": z, "Bonds/Moment contribution": beta}
    # Start: the HCP calibration's order of magnitude for a random packing.
    bc, bn = 1.25 * E_target, 0.83 * sf_target
    rounds = []
    with tempfile.TemporaryDirectory(prefix="floe-random-") as work:
        for k in range(4):
            base.update({"Bonds/Bond modulus": bc, "Bonds/Normal strength": bn,
                         "Bonds/Shear strength": shear_ratio * bn})
            m = measure(floe, base, h, D, work, f"r{k}")
            m.update({"b_c_Pa": bc, "b_n_Pa": bn, "b_s_Pa": shear_ratio * bn})
            rounds.append(m)
            eE, ef = m["E_Pa"] / E_target - 1, m["flexural_Pa"] / sf_target - 1
            print(f"round {k}: b_c {bc / 1e6:.1f} MPa, b_n {bn / 1e6:.4f} MPa, b_s "
                  f"{shear_ratio * bn / 1e6:.4f} MPa -> E {m['E_Pa'] / 1e6:.0f} MPa ({100 * eE:+.1f}%), "
                  f"sigma_f {m['flexural_Pa'] / 1e6:.4f} MPa ({100 * ef:+.1f}%), tension x/y "
                  f"{m['tension_x_Pa'] / 1e6:.3f}/{m['tension_y_Pa'] / 1e6:.3f} MPa",
                  file=sys.stderr, flush=True)
            if abs(eE) < 0.02 and abs(ef) < 0.02:
                break
            bc *= E_target / m["E_Pa"]
            bn *= sf_target / m["flexural_Pa"]
    last = rounds[-1]
    converged = abs(last["E_Pa"] / E_target - 1) < 0.02 and abs(last["flexural_Pa"] / sf_target - 1) < 0.02
    if "--json" in args:
        print(json.dumps({"case": case, "converged": converged, "rounds": rounds}))
    else:
        print(("converged" if converged else "NOT converged (4 rounds)") + "; run with:")
        print(" ".join(f'--set "{k}={v}"' for k, v in (
            ("Ice/Calibration", "none"), ("Specimen/Lattice", "random"),
            ("Particles/Young's modulus", f"{E_target:g}"),
            ("Bonds/Bond modulus", f"{last['b_c_Pa']:.4g}"), ("Bonds/Stiffness ratio", f"{z:g}"),
            ("Bonds/Normal strength", f"{last['b_n_Pa']:.4g}"),
            ("Bonds/Shear strength", f"{last['b_s_Pa']:.4g}"),
            ("Bonds/Moment contribution", f"{beta:g}"))))
    if not converged:
        sys.exit(1)


if __name__ == "__main__":
    main()
