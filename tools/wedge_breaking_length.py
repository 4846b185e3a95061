#!/usr/bin/env python3
"""Where a floating ice wedge breaks under a load at its tip (Nevel's
truncated-wedge problem), by Euler-Bernoulli beam elements.

A wedge of thickness h whose width grows from b0 at its tip as
b(x) = b0 + 2 x tan(theta/2), on the water's elastic foundation
k = rho_w g per unit area (flexural rigidity D = E h^3 / (12 (1 - nu^2)) per
unit width), loaded by a vertical force at its free tip. The radial
bending stress is 6 M / (b h^2) with M = D b w''; the wedge breaks across
where that stress is largest. theta = 0 is the floating beam, whose answer
pi sqrt(2)/4 L_c (docs/iso.md) checks the elements. The wedges cut by the
radial cracks in front of a cone have b0 about the cone's contact width,
and theta the angle between two radial cracks.

Each case is N cubic Hermite elements over a length of LAMBDA L_c (--elements,
default 800, and --length, default 6), the far end clamped
(the deflection has decayed there), the foundation's consistent matrix,
the stress at element midpoints. numpy only.

Usage: wedge_breaking_length.py [--h M] [--E PA] [--nu NU] [--rho-w KG/M3]
       [--b0 M,M,...] [--theta DEG,DEG,...] [--elements N] [--length LAMBDA]
Defaults: JZ20-2's h = 0.32 m and E = 1 GPa, nu 0.3, rho_w 1025, b0 0.5, 1,
2, 4 m, theta 0 to 120 degrees. Prints, for each b0 and theta, the distance
from the tip at which the wedge breaks.
"""
import sys

import numpy as np

G = 9.81


def element_matrices(he):
    """Hermite beam element: bending stiffness per unit EI, foundation mass
    matrix per unit k b (consistent)."""
    kb = np.array([[12, 6 * he, -12, 6 * he], [6 * he, 4 * he * he, -6 * he, 2 * he * he],
                   [-12, -6 * he, 12, -6 * he], [6 * he, 2 * he * he, -6 * he, 4 * he * he]]) / he ** 3
    kf = np.array([[156, 22 * he, 54, -13 * he], [22 * he, 4 * he * he, 13 * he, -3 * he * he],
                   [54, 13 * he, 156, -22 * he], [-13 * he, -3 * he * he, -22 * he, 4 * he * he]]) * he / 420
    return kb, kf


def breaking_distance(b0, theta_deg, D, k, h, lc, length=6.0, n=800):
    """Distance from the tip of the largest radial bending stress (m)."""
    t = np.tan(np.radians(theta_deg) / 2)
    x = np.linspace(0.0, length * lc, n + 1)
    he = x[1] - x[0]
    kb, kf = element_matrices(he)
    xm = 0.5 * (x[:-1] + x[1:])
    b = b0 + 2 * xm * t
    K = np.zeros((2 * (n + 1), 2 * (n + 1)))
    for e in range(n):
        idx = slice(2 * e, 2 * e + 4)
        K[idx, idx] += D * b[e] * kb + k * b[e] * kf
    f = np.zeros(2 * (n + 1))
    f[0] = 1.0  # the tip load; the answer is linear in it
    free = 2 * (n + 1) - 2  # the far end clamped
    u = np.zeros(2 * (n + 1))
    u[:free] = np.linalg.solve(K[:free, :free], f[:free])
    # w'' at the element midpoint (xi = 1/2) from the Hermite shape functions
    d2 = np.array([0.0, -he, 0.0, he]) / he ** 2
    curvature = np.array([d2 @ u[2 * e:2 * e + 4] for e in range(n)])
    stress = 6 * D * curvature / h ** 2  # 6 M / (b h^2), M = D b w''
    return xm[np.argmax(np.abs(stress))]


def main():
    args = sys.argv[1:]
    if "-h" in args or "--help" in args:
        sys.exit(__doc__)

    def option(name, default):
        return next((args[i + 1] for i, a in enumerate(args) if a == name), default)

    h = float(option("--h", "0.32"))
    E = float(option("--E", "1e9"))
    nu = float(option("--nu", "0.3"))
    rho_w = float(option("--rho-w", "1025"))
    b0s = [float(v) for v in option("--b0", "0.5,1,2,4").split(",")]
    thetas = [float(v) for v in option("--theta", "0,22.5,30,45,60,90,120").split(",")]
    n = int(option("--elements", "800"))
    length = float(option("--length", "6"))
    D = E * h ** 3 / (12 * (1 - nu ** 2))
    k = rho_w * G
    lc = (D / k) ** 0.25
    print(f"h {h} m, E {E:g} Pa, nu {nu}: L_c = {lc:.3f} m; beam pi sqrt(2)/4 L_c = "
          f"{np.pi * np.sqrt(2) / 4 * lc:.3f} m")
    print("breaking distance from the tip (m), wedge angle theta (deg) across:")
    print("b0 (m)  " + " ".join(f"{t:>6g}" for t in thetas))
    for b0 in b0s:
        row = [breaking_distance(b0, t, D, k, h, lc, length, n) for t in thetas]
        print(f"{b0:6g}  " + " ".join(f"{r:6.2f}" for r in row))


if __name__ == "__main__":
    main()
