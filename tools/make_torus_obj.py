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


def torus(big, small, tilt, n_major=N_MAJOR, n_minor=N_MINOR):
    """The vertices (x, y, z) and triangles (0-based, wound outwards) of the torus above."""
    c, s = math.cos(math.radians(tilt)), math.sin(math.radians(tilt))
    verts = []
    for i in range(n_major):
        u = 2 * math.pi * i / n_major
        for j in range(n_minor):
            v = 2 * math.pi * j / n_minor
            x = (big + small * math.cos(v)) * math.cos(u)
            y = small * math.sin(v)
            z = (big + small * math.cos(v)) * math.sin(u)
            y, z = c * y - s * z, s * y + c * z
            verts.append((x, y, z))
    index = lambda i, j: (i % n_major) * n_minor + (j % n_minor)
    faces = []
    for i in range(n_major):
        for j in range(n_minor):
            a, b = index(i, j), index(i + 1, j)
            cc, d = index(i + 1, j + 1), index(i, j + 1)
            faces += [(a, d, cc), (a, cc, b)]
    return verts, faces


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/torus.obj"
    verts, faces = torus(R, r, TILT)
    lines = [
        f"# torus R = {R} m, r = {r} m, {N_MAJOR} x {N_MINOR} vertices, tilted {TILT} deg about x",
        "# written by tools/make_torus_obj.py",
    ]
    lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in verts]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
