"""What the ice on the structure's face is made of, snapshot by snapshot.

usage: face_ice.py OUTPUT_DIR --frames K1,K2,... [--near 0.25] [--axis 4]
                   [--small 50] [--cone R_BOTTOM,Z_BOTTOM,ANGLE,R_LEG]

For each snapshot particles_K.vtu, the spheres whose surface lies within
--near metres of the cone-and-leg surface (and whose centre lies within
--axis metres of the structure's axis) are sorted by what they belong to,
with the bonds intact at the snapshot's time (checkpoint.h5's bonds, less
those whose failure event came at or before it, as fragment_sizes.py
--time counts them): the sheet (the largest piece), pieces of --small
spheres or more, and smaller pieces and loose spheres. It prints each
share, the share of spheres that have lost three bonds or more since the
sheet was built, and the sizes of the pieces other than the sheet that
touch the face. docs/validation.md ("Clearing the rubble") uses it to
show which ice the clearing left between the face and the sheet: the
registered clearing keeps pieces of --small spheres or more."""
import os
import re
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import h5py
import numpy as np

from break_locations import cone_option, distance_to_structure
from command_line import option
from fragment_sizes import intact_bonds, piece_labels
from plot_snapshot_breaks import read_vtu


def snapshot_times(run):
    """{file name: time} from particles.pvd."""
    text = open(os.path.join(run, "particles.pvd")).read()
    return {f: float(t) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)}


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    run = sys.argv[1]
    frames = option("--frames", None, lambda v: [int(k) for k in v.split(",")])
    near = option("--near", 0.25)
    axis = option("--axis", 4.0)
    small = option("--small", 50, int)
    cone = cone_option("face_ice")
    if frames is None:
        sys.exit("face_ice: give --frames K1,K2,... (snapshot numbers)")
    path = os.path.join(run, "checkpoint.h5")
    if not os.path.exists(path):
        sys.exit(f"face_ice: {path} not found; run with Checkpoint/Interval > 0")
    times = snapshot_times(run)
    built = read_vtu(os.path.join(run, "particles_00000.vtu"))["intact_bonds"]
    with h5py.File(path, "r") as checkpoint:
        t_checkpoint = float(checkpoint["simulation/time"][0])
        radius = checkpoint["particles/radius"][:]
        bonds_at = {}
        for k in frames:
            name = f"particles_{k:05d}.vtu"
            if name not in times:
                sys.exit(f"face_ice: {name} is not in {run}/particles.pvd")
            if times[name] > t_checkpoint + 1e-9:
                sys.exit(f"face_ice: {name} ({times[name]:.3f} s) is after the checkpoint ({t_checkpoint:.3f} s)")
            bonds_at[k] = intact_bonds(checkpoint, times[name])
    n = len(radius)
    print(f"{run}: spheres within {near:g} m of the face and {axis:g} m of the axis")
    for k in frames:
        name = f"particles_{k:05d}.vtu"
        snapshot = read_vtu(os.path.join(run, name))
        p = snapshot["points"].astype(float)
        if len(p) != n:
            sys.exit(f"face_ice: {name} and checkpoint.h5 hold different spheres")
        lost = built - snapshot["intact_bonds"]
        i, j = bonds_at[k]
        label = piece_labels(i, j, n)
        size = np.bincount(label)
        piece = size[label]
        sheet = label == np.argmax(size)
        on_face = (distance_to_structure(p, *cone) - radius < near) & (np.hypot(p[:, 0], p[:, 1]) < axis)
        m = on_face.sum()
        if m == 0:
            print(f"  t = {times[name]:6.2f} s: none")
            continue
        large = on_face & ~sheet & (piece >= small)
        touching = np.unique(label[large])
        sizes = sorted(size[touching].tolist(), reverse=True)
        print(f"  t = {times[name]:6.2f} s: {m} spheres; the sheet {100 * sheet[on_face].mean():5.1f}%, "
              f"pieces of {small}+ {100 * large.sum() / m:5.1f}%, "
              f"smaller {100 * (on_face & (piece < small)).sum() / m:5.1f}%; "
              f"lost 3+ bonds {100 * (lost[on_face] >= 3).mean():5.1f}%; "
              f"pieces of {small}+ touching: {sizes[:12]}{' ...' if len(sizes) > 12 else ''}")


if __name__ == "__main__":
    main()
