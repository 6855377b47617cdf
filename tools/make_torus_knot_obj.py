#!/usr/bin/env python3
"""Writes scenes/torus_knot.obj, the closed mesh the `honey_over_model` scene pours honey over.

A (p, q) = (2, 3) torus knot (a trefoil) on a torus of radii R and r, as a tube of radius T swept
along the curve with a rotation-minimising (parallel-transported) frame, closed up by turning the
frame's last ring onto its first. The N_ALONG x N_AROUND quad grid wraps in both directions, so
every edge is shared by exactly two triangles, wound outwards: the mesh is closed. y is up; the
knot lies about the y axis centred at the origin (the scene places it with `translate`).
Usage: tools/make_torus_knot_obj.py [OUT]
"""
import math
import sys

P, Q = 2, 3
R, r, T = 0.07, 0.03, 0.018
N_ALONG, N_AROUND = 360, 20


def curve(t: float):
    phi = P * t
    rho = R + r * math.cos(Q * t)
    return (rho * math.cos(phi), r * math.sin(Q * t), rho * math.sin(phi))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    return scale(a, 1.0 / math.sqrt(dot(a, a)))


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/torus_knot.obj"
    ts = [2 * math.pi * i / N_ALONG for i in range(N_ALONG)]
    pts = [curve(t) for t in ts]
    tangents = [unit(sub(pts[(i + 1) % N_ALONG], pts[i - 1])) for i in range(N_ALONG)]
    # Parallel transport of a normal along the closed curve.
    n = unit(cross(tangents[0], (0.0, 1.0, 0.0)))
    normals = []
    for i in range(N_ALONG):
        t = tangents[i]
        n = unit(sub(n, scale(t, dot(n, t))))
        normals.append(n)
    # The twist the transport leaves at the seam, spread evenly along the curve.
    end = unit(sub(normals[-1], scale(tangents[0], dot(normals[-1], tangents[0]))))
    b0 = cross(tangents[0], normals[0])
    twist = math.atan2(dot(end, b0), dot(end, normals[0]))
    lines = [
        f"# ({P}, {Q}) torus knot: R = {R} m, r = {r} m, tube {T} m, {N_ALONG} x {N_AROUND} vertices",
        "# written by tools/make_torus_knot_obj.py",
    ]
    for i in range(N_ALONG):
        t, nn = tangents[i], normals[i]
        b = cross(t, nn)
        shift = -twist * i / N_ALONG
        for j in range(N_AROUND):
            a = 2 * math.pi * j / N_AROUND + shift
            off = add(scale(nn, T * math.cos(a)), scale(b, T * math.sin(a)))
            x, y, z = add(pts[i], off)
            lines.append(f"v {x:.6f} {y:.6f} {z:.6f}")
    for i in range(N_ALONG):
        for j in range(N_AROUND):
            a = i * N_AROUND + j + 1
            b = ((i + 1) % N_ALONG) * N_AROUND + j + 1
            c = ((i + 1) % N_ALONG) * N_AROUND + (j + 1) % N_AROUND + 1
            d = i * N_AROUND + (j + 1) % N_AROUND + 1
            lines.append(f"f {a} {b} {c}")
            lines.append(f"f {a} {c} {d}")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
