#!/usr/bin/env python3
"""Writes scenes/wave_tank_water.obj, the `wave_tank` scene's water at rest as a closed mesh.

The water fills the tank from the paddle's face to the slope, DEPTH deep: a prism along z over a
quadrilateral in x-y whose right side runs parallel to the slope, MARGIN off its surface. The
reef (`scenes/torus.obj` turned flat, scaled by TORUS_SCALE and moved to TORUS_AT, as the scene
places it) is taken out of it with the same margin: a second, inward-wound shell, the torus
grown by MARGIN (same centre line, minor radius r + MARGIN). Leaving a margin keeps the fluid lattice from starting closer than about half a
spacing to a solid's lining, where it would be squeezed out at the first steps.
Usage: tools/make_wave_tank_water_obj.py [OUT]
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_torus_obj import torus  # noqa: E402

DEPTH = 0.165
PADDLE_FACE = -0.92
# The slope: the plate's upper surface runs from (SLOPE_FOOT, 0) along SLOPE_DIR.
SLOPE_FOOT = (0.3441, 0.0138)
SLOPE_DIR = (0.325, 0.14)
Z = 0.15
MARGIN = 0.009
# The torus of tools/make_torus_obj.py (R = 0.08 m, r = 0.03 m), untilted, scaled and moved as
# the scene places it.
TORUS_SCALE = 1.25
R, r = 0.08 * TORUS_SCALE, 0.03 * TORUS_SCALE
N_MAJOR, N_MINOR = 48, 20
TORUS_AT = (-0.2, 0.1025, 0.0)


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/wave_tank_water.obj"
    dx, dy = SLOPE_DIR
    length = math.hypot(dx, dy)
    nx, ny = -dy / length, dx / length
    # The line parallel to the slope's surface, MARGIN above it, at the floor and at DEPTH.
    fx, fy = SLOPE_FOOT[0] + MARGIN * nx, SLOPE_FOOT[1] + MARGIN * ny
    right_top = fx + (DEPTH - fy) * dx / dy
    right_bottom = fx - fy * dx / dy
    outline = [(PADDLE_FACE, 0.0), (right_bottom, 0.0), (right_top, DEPTH), (PADDLE_FACE, DEPTH)]
    verts, faces = [], []
    for x, y in outline:
        verts += [(x, y, -Z), (x, y, Z)]
    k = len(outline)
    # Sides (outward: the outline runs counter-clockwise seen from +z), then the two caps.
    for i in range(k):
        a, b = 2 * i, 2 * ((i + 1) % k)
        faces += [(a, b, b + 1), (a, b + 1, a + 1)]
    for i in range(1, k - 1):
        faces.append((0, 2 * (i + 1), 2 * i))
        faces.append((1, 2 * i + 1, 2 * (i + 1) + 1))
    # The grown torus, wound inwards.
    base = len(verts)
    ring, ring_faces = torus(R, r + MARGIN, 0.0, N_MAJOR, N_MINOR)
    verts += [(x + TORUS_AT[0], y + TORUS_AT[1], z + TORUS_AT[2]) for x, y, z in ring]
    faces += [(base + a, base + c, base + b) for a, b, c in ring_faces]
    lines = [
        f"# the wave_tank scene's water: {DEPTH} m deep, {MARGIN} m clear of the slope and of the reef",
        "# written by tools/make_wave_tank_water_obj.py",
    ]
    lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in verts]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"right side from x = {right_bottom:.4f} (floor) to {right_top:.4f} (surface)")


if __name__ == "__main__":
    main()
