"""The hydrostatic foundation a run's sheet has, from its spheres as built.

usage: sheet_foundation.py OUTPUT_DIR [--level 15.5] [--rho-w 1025]

The hydrostatic water (docs/theory.md) floats each sphere by its own
submerged cap, V_cap = pi s^2 (3 r - s) / 3, so water fills the sheet's
pores: a sheet raised or lowered by w changes its buoyancy by rho_w g
times the change of the caps' volume, not by rho_w g w as a continuous
sheet does (the Winkler foundation of beam theory, k = rho_w g). This
prints, for the spheres of particles_00000.vtu and the sheet's as-built
plan (rasterised on cells of one diameter, as fragment_sizes.py), the
submerged volume per unit plan area as the sheet is raised by w (w < 0:
lowered), and the secant foundation k(w) / (rho_w g) from w = 0, the
stiffness a floating beam of the sheet bends on. Beam theory's breaking
length scales as k^(-1/4), so k / (rho_w g) = 0.66 puts the sheet's break
(0.66)^(-1/4) = 1.11 times farther out than the continuum's. With the
solid volume per area, the mass per area at Particles' densities is
printed beside the continuum's (docs/validation.md, "What stops the
JZ20-2 period", item 2)."""
import os
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import numpy as np

from command_line import option
from fragment_sizes import plan_area_per_sphere
from plot_snapshot_breaks import read_vtu

SHIFTS_M = [-0.20, -0.10, -0.05, -0.02, -0.01, 0.01, 0.02, 0.05, 0.10, 0.20, 0.30]


def submerged_volume(z, r, level):
    """Total submerged cap volume of spheres of radius r at heights z."""
    s = np.clip(r - (z - level), 0.0, 2.0 * r)
    return float((np.pi * s * s * (3.0 * r - s) / 3.0).sum())


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    run = sys.argv[1]
    level = option("--level", 15.5)
    rho_w = option("--rho-w", 1025.0)
    first = read_vtu(os.path.join(run, "particles_00000.vtu"))
    p, radius = first["points"].astype(float), first["radius"].astype(float)
    if np.ptp(radius) > 1e-9:
        sys.exit("sheet_foundation: the spheres differ in size; this tool takes one radius")
    r = float(radius[0])
    area = plan_area_per_sphere(p, 2.0 * r) * len(p)
    v0 = submerged_volume(p[:, 2], r, level) / area
    solid = len(p) * 4.0 / 3.0 * np.pi * r ** 3 / area
    print(f"{run}: {len(p)} spheres of D = {2 * r:.4f} m on {area:.1f} m^2 of plan; level {level} m")
    print(f"  solid volume per plan area {solid:.4f} m, submerged as built {v0:.4f} m "
          f"({100 * v0 / solid:.0f}%): it floats {rho_w * v0:.0f} kg/m^2")
    print("  raised by w (m)   submerged per area (m)   k(w) / (rho_w g), secant from 0")
    for w in SHIFTS_M:
        v = submerged_volume(p[:, 2] + w, r, level) / area
        print(f"  {w:+8.2f}          {v:8.4f}                 {(v0 - v) / w:6.3f}")


if __name__ == "__main__":
    main()
