#!/usr/bin/env python3
"""Plot a floe virtual-lab run: stress-strain (uniaxial compression or
tension) or load-deflection (bending) from <dir>/curve.csv, with the fitted elastic line and the peak,
written to <dir>/curve.png.  Usage: plot_lab.py OUTPUT_DIR [--title T]"""
import csv
import json
import os
import sys


from plot_common import output_dir_and_title, plt  # noqa: E402


def main():
    d, title = output_dir_and_title(__doc__)
    path = os.path.join(d, "curve.csv")
    if not os.path.exists(path):
        sys.exit(f"plot_lab: {path} not found; run floe lab first")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    bending = "deflection_m" in rows[0]
    x = [float(r["deflection_m" if bending else "strain"]) * (1e3 if bending else 1) for r in rows]
    y = [float(r["load_N"]) / 1e3 if bending else float(r["stress_Pa"]) / 1e6 for r in rows]
    results = {}
    try:
        import h5py

        with h5py.File(os.path.join(d, "series.h5"), "r") as h:
            results = {k: float(v[()]) for k, v in h["results"].items()}
    except Exception:  # h5py missing or run unfinished: plot the curve only
        pass
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120)
    ax.plot(x, y, lw=1.2, label="floe")
    k = max(range(len(y)), key=lambda i: y[i])
    ax.plot([x[k]], [y[k]], "o", color="C3", label=f"peak {y[k]:.3g} {'kN' if bending else 'MPa'}")
    if bending:
        ax.set_xlabel("indenter displacement (mm)")
        ax.set_ylabel("load (kN)")
        lab = []
        if "flexural_modulus" in results:
            lab.append(f"E_b = {results['flexural_modulus'] / 1e6:.0f} MPa")
        if "flexural_strength" in results:
            lab.append(f"σ_b = {results['flexural_strength'] / 1e6:.3g} MPa")
    else:
        ax.set_xlabel("axial strain")
        ax.set_ylabel("stress (MPa)")
        lab = []
        for kind, sym in (("compressive", "c"), ("tensile", "t")):
            if f"{kind}_modulus" in results:
                E = results[f"{kind}_modulus"] / 1e6
                lab.append(f"E_{sym} = {E:.0f} MPa")
                xs = [0, x[k]]
                ax.plot(xs, [E * v for v in xs], "--", lw=0.8, color="gray", label=f"E_{sym} line")
            if f"{kind}_strength" in results:
                lab.append(f"σ_{sym} = {results[f'{kind}_strength'] / 1e6:.3g} MPa")
    ax.set_ylim(bottom=min(0, min(y)), top=1.15 * y[k])
    ax.set_title(title or (", ".join(lab) if lab else d))
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    out = os.path.join(d, "curve.png")
    fig.savefig(out)
    fracture = plot_fracture(d, bending, int(results.get("tension_axis", 2)))
    if "--json" in sys.argv:
        print(json.dumps({"plot": out, "fracture": fracture, **results}))
    else:
        print(f"plot written to {out}" + (f", fracture picture to {fracture}" if fracture else ""))


def plot_fracture(d, bending, axis=2):
    """Side view of the final specimen, each sphere coloured by its intact
    bonds (12 in the interior of an undamaged lattice): cracks show as the
    spheres that lost theirs. A tension specimen pulled along x or y
    (axis 0 or 1) is drawn lying along that axis. Returns the PNG path, or
    None."""
    try:
        import h5py

        with h5py.File(os.path.join(d, "series.h5"), "r") as h:
            f = h["final"]
            x, y, z, nb = (f[k][()] for k in ("x", "y", "z", "intact_bonds"))
    except Exception:
        return None
    lying = bending or axis < 2
    if axis == 1:  # pulled along y: look along x
        x, y = y, x
    fig, ax = plt.subplots(figsize=(10, 2.4) if lying else (3.6, 6), dpi=120)
    # front half only, so the picture shows a section rather than the surface
    front = y <= (y.min() + y.max()) / 2
    sc = ax.scatter(x[front], z[front], c=nb[front], s=6, cmap="viridis", vmin=0, vmax=12)
    ax.set_aspect("equal")
    ax.set_xlabel("y (m)" if axis == 1 else "x (m)")
    ax.set_ylabel("z (m)")
    fig.colorbar(sc, ax=ax, label="intact bonds")
    ax.set_title("final state (front half)")
    fig.tight_layout()
    out = os.path.join(d, "fracture.png")
    fig.savefig(out)
    return out


if __name__ == "__main__":
    main()
