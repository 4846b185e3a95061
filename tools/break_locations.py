"""Where a run's bonds failed, measured from the cone's surface, and how
much of the ice near the cone rode up or went under, from its checkpoint.h5
and snapshots.

usage: break_locations.py OUTPUT_DIR [--after T] [--frame K]
                          [--cone R_BOTTOM,Z_BOTTOM,ANGLE,R_LEG] [--level Z]
                          [--side K1,K2,... [--out FILE.png]]

Each failure in checkpoint.h5's bonds/events is taken at its bond's
midpoint when it failed, and its normal distance to the structure is the
distance to the cone (an upward-breaking cone of bottom radius R_BOTTOM at
height Z_BOTTOM, ANGLE degrees from horizontal, narrowing to the leg of
radius R_LEG) or, above the cone, to the leg. The defaults are
meshes/jz20-2-cone.geo's (2.0 m, 14.5 m, 60 degrees, 0.85 m) and its
waterline, --level 15.5 m. Printed: the share of the failures (those after
--after T seconds if given) in bands of distance, in particle diameters D
and in metres, and the share more than 0.2 m above the level. With
--frame K, the spheres of particles_0000K.vtu within 4 m of the cone's
axis, and how many of them lie more than 0.3 m above the level and more
than 0.5 m below it. With --side, a side view of the spheres within 0.4 m
of the drift's centre line (|y| < 0.4 m) in each of those snapshots, coloured
by the bonds each has lost, with the cone and the level drawn (FILE.png,
default OUTPUT_DIR/side_view.png). docs/validation.md ("What stops the JZ20-2 period")
reads the cusped sheets' crushed core with it."""
import os
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import h5py
import numpy as np

from command_line import option
from plot_snapshot_breaks import read_vtu

SIDE_HALF_WIDTH_M = 0.4  # the side view's slice either side of y = 0


def cone_top(r_bottom, z_bottom, angle_deg, r_leg):
    """The height where the cone meets the leg (m)."""
    return z_bottom + (r_bottom - r_leg) * np.tan(np.radians(angle_deg))


def distance_to_structure(p, r_bottom, z_bottom, angle_deg, r_leg):
    """Normal distance of points p (n, 3) from the cone-and-leg surface (m)."""
    a = np.radians(angle_deg)
    rho, z = np.hypot(p[:, 0], p[:, 1]), p[:, 2]
    z_top = cone_top(r_bottom, z_bottom, angle_deg, r_leg)
    r_cone = np.clip(r_bottom - (z - z_bottom) / np.tan(a), r_leg, r_bottom)
    return np.where(z < z_top, (rho - r_cone) * np.sin(a), rho - r_leg)


def cone_option(tool):
    """The --cone R_BOTTOM,Z_BOTTOM,ANGLE,R_LEG option (JZ20-2's cone by default)."""
    cone = option("--cone", [2.0, 14.5, 60.0, 0.85], lambda v: [float(c) for c in v.split(",")])
    if len(cone) != 4:
        sys.exit(f"{tool}: --cone takes R_BOTTOM,Z_BOTTOM,ANGLE,R_LEG")
    return cone


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    run = sys.argv[1]
    after = option("--after", None)
    frame = option("--frame", None, int)
    cone = cone_option("break_locations")
    level = option("--level", 15.5)
    side = option("--side", None, lambda v: [int(k) for k in v.split(",")])
    path = os.path.join(run, "checkpoint.h5")
    if not os.path.exists(path):
        sys.exit(f"break_locations: {path} not found; run with Checkpoint/Interval > 0")
    with h5py.File(path, "r") as checkpoint:
        events = checkpoint["bonds/events"]
        position, time = events["position"][:], events["time"][:]
        D = 2.0 * float(checkpoint["particles/radius"][:].mean())
        t_checkpoint = float(checkpoint["simulation/time"][0])
    if after is not None:
        position = position[time > after]
    if len(position) == 0:
        sys.exit("break_locations: no failures to place")
    d = distance_to_structure(position, *cone)
    edges = [-np.inf, D, 2 * D, 4 * D, 1.0, 2.0, 4.0, np.inf]
    names = ["< 1 D", "1-2 D", "2-4 D", f"{4 * D:.2f}-1 m", "1-2 m", "2-4 m", "> 4 m"]
    counts, _ = np.histogram(d, edges)
    span = f"after {after:g} s" if after is not None else f"to {t_checkpoint:.2f} s"
    print(f"{run}: {len(d)} failures {span}, D = {D:.4f} m; distance from the structure's surface:")
    for name, c in zip(names, counts):
        print(f"  {name:>10}: {100.0 * c / len(d):5.1f}%")
    print(f"  more than 0.2 m above the level: {100.0 * np.mean(position[:, 2] > level + 0.2):.1f}%")
    if side is not None:
        draw_side_view(run, side, cone, level, option("--out", os.path.join(run, "side_view.png"), str))
    if frame is not None:
        p = read_vtu(os.path.join(run, f"particles_{frame:05d}.vtu"))["points"].astype(float)
        near = np.hypot(p[:, 0], p[:, 1]) < 4.0
        z = p[near, 2]
        print(f"  frame {frame}: {near.sum()} spheres within 4 m of the axis, "
              f"{(z > level + 0.3).sum()} more than 0.3 m above the level, "
              f"{(z < level - 0.5).sum()} more than 0.5 m below it")


def draw_side_view(run, frames, cone, level, out):
    """Side views (x, z) of the centre slice of the given snapshots."""
    from plot_common import plt
    r_bottom, z_bottom, angle_deg, r_leg = cone
    z_top = cone_top(*cone)
    first = read_vtu(os.path.join(run, "particles_00000.vtu"))["intact_bonds"]
    fig, axes = plt.subplots(len(frames), 1, figsize=(9.0, 2.6 * len(frames)), dpi=80, squeeze=False)
    for ax, k in zip(axes[:, 0], frames):
        snapshot = read_vtu(os.path.join(run, f"particles_{k:05d}.vtu"))
        p, lost = snapshot["points"], first - snapshot["intact_bonds"]
        m = np.abs(p[:, 1]) < SIDE_HALF_WIDTH_M
        sc = ax.scatter(p[m, 0], p[m, 2], s=4, c=lost[m], cmap="inferno_r", vmin=0, vmax=6)
        ax.plot([-r_bottom, -r_leg, -r_leg], [z_bottom, z_top, z_top + 1.0], color="tab:blue")
        ax.axhline(level, color="tab:cyan", lw=0.6)
        ax.set_xlim(-8.0, 0.0)
        ax.set_ylim(z_bottom - 0.5, z_top + 0.7)
        ax.set_aspect("equal")
        ax.set_title(f"snapshot {k}: |y| < {SIDE_HALF_WIDTH_M} m", fontsize=9)
        ax.set_ylabel("z (m)")
    axes[-1, 0].set_xlabel("x (m), along the drift")
    fig.colorbar(sc, ax=axes[:, 0].tolist(), label="bonds lost per sphere", shrink=0.6)
    fig.savefig(out, bbox_inches="tight")
    print(f"break_locations: wrote {out}")


if __name__ == "__main__":
    main()
