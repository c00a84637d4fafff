#!/usr/bin/python3
"""Writes scenes/examples/meshes/organ.obj: a smooth liver-like lobe (our own
shape, not SOFA's liver), the visual surface of scenes/examples/soft_organ.xml.

An icosphere subdivided `--level` times (level 4: 2562 vertices, 5120
triangles) is shaped into a wedge: an ellipsoid whose thickness and height
grow from the thin left lobe to the thick right one, with a shallow notch on
top. Per-vertex normals (of the shape, by finite differences of the map) and
spherical texture coordinates are written too. Deterministic: the same
arguments give the same bytes."""

import argparse
import math


def icosphere(level):
    t = (1 + math.sqrt(5)) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [normalized(v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                va, vb = verts[a], verts[b]
                verts.append(normalized(tuple((x + y) / 2 for x, y in zip(va, vb))))
                middle[key] = len(verts) - 1
            return middle[key]

        new = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    return verts, faces


def normalized(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def shape(p):
    """The unit sphere point p on the lobe (m)."""
    x, y, z = p
    s = 0.5 * (x + 1)                     # 0 at the thin left end, 1 at the thick right end
    thickness = 0.35 + 0.65 * s           # along z
    depth = 0.6 + 0.4 * s                 # along y
    notch = 1 - 0.12 * math.exp(-((x - 0.1) / 0.18) ** 2) * max(z, 0)
    return (0.12 * x, 0.07 * y * depth, 0.045 * z * thickness * notch + 0.01 * x * x)


def normal(p):
    """The outward normal of the shaped surface at the sphere point p."""
    x, y, z = p
    # Two tangents of the sphere, mapped by central differences.
    a = normalized((-y, x, 0)) if abs(z) < 0.9 else normalized((0, -z, y))
    b = (p[1] * a[2] - p[2] * a[1], p[2] * a[0] - p[0] * a[2], p[0] * a[1] - p[1] * a[0])
    h = 1e-5
    ta = [(u - v) / (2 * h) for u, v in zip(shape(normalized(tuple(q + h * w for q, w in zip(p, a)))),
                                              shape(normalized(tuple(q - h * w for q, w in zip(p, a)))))]
    tb = [(u - v) / (2 * h) for u, v in zip(shape(normalized(tuple(q + h * w for q, w in zip(p, b)))),
                                              shape(normalized(tuple(q - h * w for q, w in zip(p, b)))))]
    n = (ta[1] * tb[2] - ta[2] * tb[1], ta[2] * tb[0] - ta[0] * tb[2], ta[0] * tb[1] - ta[1] * tb[0])
    n = normalized(n)
    return n if sum(u * v for u, v in zip(n, p)) > 0 else tuple(-u for u in n)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--level", type=int, default=4)
    parser.add_argument("--output", default="scenes/examples/meshes/organ.obj")
    args = parser.parse_args()
    verts, faces = icosphere(args.level)
    with open(args.output, "w", encoding="ascii", newline="\n") as out:
        out.write("# organ.obj: written by tools/make-organ-mesh.py --level %d\n" % args.level)
        for p in verts:
            out.write("v %.6f %.6f %.6f\n" % shape(p))
        for p in verts:
            out.write("vn %.6f %.6f %.6f\n" % normal(p))
        for p in verts:
            u = 0.5 + math.atan2(p[1], p[0]) / (2 * math.pi)
            v = 0.5 + math.asin(max(-1.0, min(1.0, p[2]))) / math.pi
            out.write("vt %.6f %.6f\n" % (u, v))
        out.write("g organ\n")
        for a, b, c in faces:
            out.write("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % (a + 1, a + 1, a + 1, b + 1, b + 1, b + 1, c + 1, c + 1, c + 1))


if __name__ == "__main__":
    main()
