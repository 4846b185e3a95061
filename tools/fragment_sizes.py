"""The pieces a run's sheet has broken into, from its checkpoint.h5.

usage: fragment_sizes.py OUTPUT_DIR [--time T] [--min 2]

The spheres joined by intact bonds form connected pieces; the largest is
the sheet, the others are the pieces broken off it. The bonds are those of
the checkpoint (bonds/i, bonds/j). Without --time they are taken as they
are at the checkpoint (bonds/intact); with --time T, every bond whose
failure (bonds/events) came after T counts as intact, so the same
checkpoint gives the pieces at any earlier time.

Each piece is measured in the sheet as built (particles_00000.vtu), where
its size is the length that broke off: its plan area is its spheres times
the sheet's plan area per sphere (the sheet's as-built plan rasterised on
cells of one mean diameter: finer cells fall between the spheres, coarser
ones add the edges), and its length is the square root of that area;
its extent along the drift (x) and across (y) is also printed for the
largest. The table gives, per class of length, the pieces and their share
of the ice broken off (loose spheres included, by count of spheres), and
the median length by that share: half the broken-off ice lies in pieces
shorter than it, and the same without pieces of 4 m or more (parts of the
sheet that long radial cracks split off). Pieces with fewer than --min spheres are counted as loose
spheres. This is how docs/validation.md ("A front cut to a cusp") compares
what leaves floe's sheet with the field's pieces about one breaking length
(1.04 m) long."""
import os
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import h5py
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from command_line import option
from plot_snapshot_breaks import read_vtu

CLASSES_M = [0.0, 0.25, 0.5, 1.0, 2.0, 4.0, np.inf]
SPLIT_M = 4.0  # a piece this long is a part of the sheet split off, not a broken piece


def intact_bonds(checkpoint, time):
    """The (i, j) of the bonds intact at `time` (None: at the checkpoint)."""
    bonds = checkpoint["bonds"]
    i, j = bonds["i"][:], bonds["j"][:]
    if time is None:
        keep = bonds["intact"][:] != 0
    else:
        keep = np.ones(len(i), dtype=bool)
        events = bonds["events"]
        broken = events["bond"][:][events["time"][:] <= time]
        keep[broken] = False
    return i[keep], j[keep]


def piece_labels(i, j, n):
    """Each of n spheres' piece: the connected components of the bonds (i, j)."""
    graph = coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    return connected_components(graph, directed=False)[1]


def plan_area_per_sphere(x0, cell):
    """The sheet's as-built plan area, rasterised on cells of `cell`, per sphere."""
    ix = np.floor((x0[:, 0] - x0[:, 0].min()) / cell).astype(np.int64)
    iy = np.floor((x0[:, 1] - x0[:, 1].min()) / cell).astype(np.int64)
    occupied = np.unique(ix * (iy.max() + 1) + iy).size
    return occupied * cell * cell / len(x0)


def median_by_share(lengths, weights):
    """The length below which half the weight (spheres) lies."""
    order = np.argsort(lengths, kind="stable")
    cumulative = np.cumsum(weights[order]) / weights.sum()
    return lengths[order][np.searchsorted(cumulative, 0.5)]


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    run = sys.argv[1]
    time = option("--time", None)
    smallest = option("--min", 2, int)
    path = os.path.join(run, "checkpoint.h5")
    if not os.path.exists(path):
        sys.exit(f"fragment_sizes: {path} not found; run with Checkpoint/Interval > 0")
    with h5py.File(path, "r") as checkpoint:
        t_checkpoint = float(checkpoint["simulation/time"][0])
        if time is not None and time > t_checkpoint:
            sys.exit(f"fragment_sizes: --time {time} is after the checkpoint ({t_checkpoint:.3f} s)")
        radius = checkpoint["particles/radius"][:]
        i, j = intact_bonds(checkpoint, time)
    n = len(radius)
    x0 = read_vtu(os.path.join(run, "particles_00000.vtu"))["points"].astype(float)
    if len(x0) != n:
        sys.exit("fragment_sizes: particles_00000.vtu and checkpoint.h5 hold different spheres")
    label = piece_labels(i, j, n)
    size = np.bincount(label)
    sheet = np.argmax(size)
    area = plan_area_per_sphere(x0, 2.0 * radius.mean())
    pieces = [k for k in np.argsort(-size) if k != sheet and size[k] >= smallest]
    loose = int(size[(size < smallest)].sum())
    off = n - size[sheet]
    print(f"{run}: t = {t_checkpoint if time is None else time:.3f} s, {n} spheres, "
          f"{len(i)} intact bonds; plan area {area * 1e4:.1f} cm^2 per sphere")
    print(f"  the sheet: {size[sheet]} spheres; broken off: {off} ({100 * off / n:.1f}%), "
          f"{len(pieces)} pieces of {smallest} spheres or more and {loose} loose spheres")
    lengths = np.sqrt(size[pieces] * area) if pieces else np.zeros(0)
    counts = np.concatenate([np.full(loose, 1), size[pieces]]).astype(float)
    length_of = np.concatenate([np.full(loose, np.sqrt(area)), lengths])
    print("  length (m)     pieces   share of the broken-off ice")
    for lo, hi in zip(CLASSES_M[:-1], CLASSES_M[1:]):
        inside = (length_of >= lo) & (length_of < hi)
        n_pieces = int(inside[loose:].sum())  # loose spheres are not pieces
        label_hi = f"{hi:.2f}" if np.isfinite(hi) else "   - "
        share = counts[inside].sum() / max(off, 1)
        print(f"  {lo:4.2f} .. {label_hi}   {n_pieces:6d}   {100 * share:5.1f}%")
    if off > 0:
        median = median_by_share(length_of, counts)
        print(f"  median length by share: {median:.2f} m (the field's breaking length 1.04 m)")
        floe_part = length_of >= SPLIT_M
        if floe_part.any() and not floe_part.all():
            median = median_by_share(length_of[~floe_part], counts[~floe_part])
            print(f"  without the {int(floe_part.sum())} piece(s) of {SPLIT_M:g} m or more "
                  f"(parts of the sheet split off by long cracks): {median:.2f} m")
    for k, length in zip(pieces[:5], lengths):
        member = x0[label == k]
        print(f"  piece of {size[k]} spheres: {length:.2f} m; as built "
              f"x {member[:, 0].min():.2f} .. {member[:, 0].max():.2f} m, "
              f"y {member[:, 1].min():.2f} .. {member[:, 1].max():.2f} m")


if __name__ == "__main__":
    main()
