"""Where a run's sheet has lost bonds, from its ParaView snapshots.

usage: plot_snapshot_breaks.py OUTPUT_DIR --frames 5,16 [--out FILE.png] [--title T]
                               [--window X0,X1,Y0,Y1] [--grid STEP]

For each frame k, the spheres of particles_0000k.vtu that hold fewer intact
bonds than in particles_00000.vtu, drawn at their positions in frame 0 (so
the cracks show where they cut the intact sheet) and coloured by the bonds
each has lost; the structure's waterline circle (Field reference/Waterline
diameter, --radius R, default 1.4225 m for JZ20-2) at the origin. Unlike
plot_ice_load.py's ice_breaks.png (from series.h5) this works on a run that
was stopped before it wrote its series. --window draws only that part of
the plane (m); --grid STEP puts grid lines every STEP m, to read off where a
crack lies (docs/validation.md, "A front cut to a cusp")."""
import base64
import os
import re
import sys
import zlib

import plot_common
from plot_common import plt

import numpy as np


def read_vtu(path):
    """The binary (zlib, deal.II's layout) DataArrays of a .vtu by name."""
    text = open(path, "rb").read().decode("latin1")
    arrays = {}
    for m in re.finditer(r"<DataArray([^>]*)>([^<]*)</DataArray>", text):
        attrs, data = m.group(1), m.group(2).strip()
        if "ascii" in attrs:
            continue
        name = re.search(r'Name="([^"]*)"', attrs)
        name = name.group(1) if name else "points"
        kind = re.search(r'type="([^"]*)"', attrs).group(1)
        comps = re.search(r'NumberOfComponents="(\d+)"', attrs)
        dtype = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "Int64": "<i8",
                 "UInt8": "<u1", "UInt32": "<u4", "UInt64": "<u8"}[kind]
        # deal.II writes a 24-character base64 header (one block) before the data.
        a = np.frombuffer(zlib.decompress(base64.b64decode(data[24:])), dtype=dtype)
        arrays[name] = a.reshape(-1, int(comps.group(1))) if comps else a
    return arrays


def main():
    d, title = plot_common.output_dir_and_title(__doc__)
    if "--frames" not in sys.argv:
        sys.exit(__doc__)
    frames = [int(k) for k in sys.argv[sys.argv.index("--frames") + 1].split(",")]
    out = sys.argv[sys.argv.index("--out") + 1] if "--out" in sys.argv else os.path.join(d, "snapshot_breaks.png")
    radius = float(sys.argv[sys.argv.index("--radius") + 1]) if "--radius" in sys.argv else 1.4225
    window = ([float(v) for v in sys.argv[sys.argv.index("--window") + 1].split(",")]
              if "--window" in sys.argv else None)
    if window is not None and len(window) != 4:
        sys.exit("plot_snapshot_breaks: --window takes X0,X1,Y0,Y1 (m)")
    grid = float(sys.argv[sys.argv.index("--grid") + 1]) if "--grid" in sys.argv else 0.0
    first = read_vtu(os.path.join(d, "particles_00000.vtu"))
    x0 = first["points"]
    size = (6.0, 5.2) if window is not None else (4.6, 3.6)
    fig, axes = plt.subplots(1, len(frames), figsize=(size[0] * len(frames), size[1]), dpi=80,
                             squeeze=False)
    for ax, k in zip(axes[0], frames):
        lost = first["intact_bonds"] - read_vtu(os.path.join(d, f"particles_{k:05d}.vtu"))["intact_bonds"]
        hit = lost > 0
        ax.scatter(x0[~hit, 0], x0[~hit, 1], s=0.2, c="0.82")
        sc = ax.scatter(x0[hit, 0], x0[hit, 1], s=1.2, c=lost[hit], cmap="inferno_r", vmin=0, vmax=6)
        ax.add_patch(plt.Circle((0, 0), radius, fill=False, color="tab:blue"))
        ax.set_aspect("equal")
        if window is not None:
            ax.set_xlim(window[0], window[1])
            ax.set_ylim(window[2], window[3])
        if grid > 0:
            lo, hi = ax.get_xlim()
            ax.set_xticks(np.arange(np.floor(lo / grid) * grid, hi + 1e-9, grid))
            lo, hi = ax.get_ylim()
            ax.set_yticks(np.arange(np.floor(lo / grid) * grid, hi + 1e-9, grid))
            ax.tick_params(labelsize=6)
            ax.grid(True, lw=0.3)
        ax.set_xlabel("x (m), along the drift")
        ax.set_title(f"snapshot {k}: {int(round(lost.sum() / 2))} bonds lost", fontsize=9)
    axes[0][0].set_ylabel("y (m)")
    fig.colorbar(sc, ax=list(axes[0]), label="bonds lost per sphere", shrink=0.8)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.savefig(out)
    print(f"plot_snapshot_breaks: wrote {out}")


if __name__ == "__main__":
    main()
