#!/usr/bin/env python3
"""Writes scenes/torus.obj, the closed mesh of the `torus_drop` scene's falling ring of water.

A torus of major radius R and minor radius r about the y axis (y is up), tilted by TILT degrees
about the x axis, centred at the origin (the scene moves it with `offset`). The quad grid of
N_MAJOR x N_MINOR vertices wraps around in both directions, so every edge is shared by exactly
two triangles: the mesh is closed. Usage: tools/make_torus_obj.py [OUT]
"""
import math
import sys

R, r = 0.08, 0.03
N_MAJOR, N_MINOR = 48, 20
TILT = 30.0


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/torus.obj"
    c, s = math.cos(math.radians(TILT)), math.sin(math.radians(TILT))
    lines = [
        f"# torus R = {R} m, r = {r} m, {N_MAJOR} x {N_MINOR} vertices, tilted {TILT} deg about x",
        "# written by tools/make_torus_obj.py",
    ]
    for i in range(N_MAJOR):
        u = 2 * math.pi * i / N_MAJOR
        for j in range(N_MINOR):
            v = 2 * math.pi * j / N_MINOR
            x = (R + r * math.cos(v)) * math.cos(u)
            y = r * math.sin(v)
            z = (R + r * math.cos(v)) * math.sin(u)
            y, z = c * y - s * z, s * y + c * z
            lines.append(f"v {x:.6f} {y:.6f} {z:.6f}")
    index = lambda i, j: (i % N_MAJOR) * N_MINOR + (j % N_MINOR) + 1
    for i in range(N_MAJOR):
        for j in range(N_MINOR):
            a, b = index(i, j), index(i + 1, j)
            cc, d = index(i + 1, j + 1), index(i, j + 1)
            lines.append(f"f {a} {d} {cc}")
            lines.append(f"f {a} {cc} {b}")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
