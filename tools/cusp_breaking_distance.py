"""Where a sheet whose front is cut to a cusp (Specimen/Cusp) breaks across it.

usage: cusp_breaking_distance.py OUTPUT_DIR --cusp X,Y,ANGLE [--spacing S] [--band 0.25]
                                 [--cover 0.8] [--skip 0.3] [--until T]

Each broken bond of series.h5's break table is placed at the midpoint of its
two spheres as built (particles_00000.vtu, the sheet before it moved), so
distances are in the sheet's own frame. The distance behind the apex,
d = (x_apex - x) along the drift, is cut into bands BAND m deep; across each
band the cusp's width, 2 d tan(ANGLE/2), is cut into cells BAND m wide. A
band is crossed, face to face, once breaks lie in at least COVER of its
cells. With --spacing (Specimen/Cusp spacing, a zigzag front) the width is
at most S, the cusp's own base, centred on its apex. The script prints, in time order, the first band crossed beyond SKIP
m of the apex (the tip's own crushing at the contact), and at the end of the
record (or at T) every crossed band and the depth that holds 95% of the
breaks (docs/validation.md, "A front cut to a cusp")."""
import math
import os
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import h5py
import numpy as np

from command_line import option
from plot_snapshot_breaks import read_vtu


def main():
    if len(sys.argv) < 2 or "--cusp" not in sys.argv:
        sys.exit(__doc__)
    d = sys.argv[1]
    x0, y0, angle = (float(v) for v in sys.argv[sys.argv.index("--cusp") + 1].split(","))
    band, cover, skip = option("--band", 0.25), option("--cover", 0.8), option("--skip", 0.3)
    until = option("--until", math.inf)
    spacing = option("--spacing", 0.0)
    built = read_vtu(os.path.join(d, "particles_00000.vtu"))["points"]
    with h5py.File(os.path.join(d, "series.h5"), "r") as h:
        b = h["bond_breaks"]
        t, i, j = b["time"][()], b["i"][()].astype(int), b["j"][()].astype(int)
    keep = t <= until
    t, i, j = t[keep], i[keep], j[keep]
    order = np.argsort(t, kind="stable")
    t, i, j = t[order], i[order], j[order]
    gap = np.linalg.norm(built[i] - built[j], axis=1)
    if len(gap) and gap.max() > 0.5:
        sys.exit(f"cusp_breaking_distance: a broken bond spans {gap.max():.2f} m as built: "
                 "the break table's indices do not match particles_00000.vtu")
    mid = 0.5 * (built[i] + built[j])
    depth = x0 - mid[:, 0]
    across = mid[:, 1] - y0
    half = math.tan(math.radians(0.5 * angle))
    n_bands = int(math.ceil(max(depth.max(initial=0.0), band) / band))
    seen = {}  # band -> set of cells holding a break
    first = None
    for k in range(len(t)):
        if depth[k] < 0:
            continue
        bk = int(depth[k] // band)
        width = 2.0 * (bk + 0.5) * band * half
        if spacing > 0:
            width = min(width, spacing)
            if abs(across[k]) > 0.5 * width:
                continue
        cells = max(1, int(round(width / band)))
        ck = min(cells - 1, max(0, int((across[k] + 0.5 * width) // band)))
        seen.setdefault(bk, set()).add(ck)
        if first is None and bk * band >= skip and len(seen[bk]) >= cover * cells:
            first = (t[k], bk)
    print(f"{len(t)} broken bonds up to t = {t[-1] if len(t) else 0:.4f} s; apex ({x0}, {y0}), "
          f"interior angle {angle} deg; bands {band} m, crossed at {cover:.0%} of their cells")
    if first is None:
        print("no band beyond %.2f m of the apex is crossed face to face" % skip)
    else:
        print(f"first band crossed face to face: {first[1] * band:.2f}-{(first[1] + 1) * band:.2f} m "
              f"behind the apex, at t = {first[0]:.4f} s")
    crossed = []
    for bk in range(n_bands):
        width = 2.0 * (bk + 0.5) * band * half
        if spacing > 0:
            width = min(width, spacing)
        cells = max(1, int(round(width / band)))
        if len(seen.get(bk, ())) >= cover * cells:
            crossed.append(bk)
    print("bands crossed at the end: " + (", ".join(f"{bk * band:.2f}-{(bk + 1) * band:.2f}"
                                                 for bk in crossed) or "none") + " m")
    inside = depth[depth >= 0]
    if len(inside):
        print(f"95% of the breaks lie within {np.percentile(inside, 95):.2f} m of the apex "
              f"(median {np.median(inside):.2f} m)")


if __name__ == "__main__":
    main()
