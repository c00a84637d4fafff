#!/usr/bin/python3
"""Writes the visual surface of scenes/examples/soft_block_visual.xml: a rounded
block (a superellipsoid |x/a|^m + |y/b|^m + |z/c|^m = 1, m = 8) as quads, in
an OBJ file, or a Gmsh 2.2 file when the output ends in .msh (for the loaders
every build has), finer than the block's tetrahedra, slightly inside them so that a
BarycentricMapping finds every vertex in a tetrahedron.

The surface is the boundary of an nx x ny x nz grid of the box [-1, 1]^3
(vertices shared between faces), each vertex pushed along its direction from
the centre onto the superellipsoid. Quads are counter-clockwise seen from
outside. Deterministic: the same arguments give the same bytes.

    tools/make-rounded-block-obj.py --size 0.4 0.1 0.1 --divisions 40 10 10 \
        --inset 0.97 --output scenes/examples/data/rounded_block.obj   (or .msh)
"""
import argparse


def surface_grid(n):
    """Vertices (integer grid coordinates) and outward quads of the box grid's boundary."""
    index, vertices, quads = {}, [], []

    def vertex(p):
        if p not in index:
            index[p] = len(vertices)
            vertices.append(p)
        return index[p]

    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3  # (u, v, axis) is right-handed
        for side in (0, n[axis]):
            for i in range(n[u]):
                for j in range(n[v]):
                    corners = []
                    for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0, 0, 0]
                        p[axis], p[u], p[v] = side, i + du, j + dv
                        corners.append(vertex(tuple(p)))
                    # u x v is +axis: counter-clockwise from outside on the far side, reversed on the near one.
                    quads.append(corners if side else corners[::-1])
    return vertices, quads


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=float, nargs=3, required=True, help="the block's extents (m)")
    parser.add_argument("--origin", type=float, nargs=3, default=[0, 0, 0], help="the block's lowest corner (m)")
    parser.add_argument("--divisions", type=int, nargs=3, required=True)
    parser.add_argument("--exponent", type=float, default=8)
    parser.add_argument("--inset", type=float, default=0.97, help="scale about the centre, < 1: inside the block")
    parser.add_argument("--output", required=True)
    args = parser.parse_args()
    n, m = args.divisions, args.exponent
    vertices, quads = surface_grid(n)
    points = []
    for p in vertices:
        s = [2.0 * p[k] / n[k] - 1 for k in range(3)]
        norm = sum(abs(x) ** m for x in s) ** (1 / m)
        points.append("%.6f %.6f %.6f" % tuple(
            args.origin[k] + 0.5 * args.size[k] * (1 + args.inset * s[k] / norm) for k in range(3)))
    if args.output.endswith(".msh"):
        lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", str(len(points))]
        lines += ["%d %s" % (i + 1, p) for i, p in enumerate(points)]
        lines += ["$EndNodes", "$Elements", str(len(quads))]
        lines += ["%d 3 2 0 1 %s" % (k + 1, " ".join(str(i + 1) for i in q)) for k, q in enumerate(quads)]
        lines.append("$EndElements")
    else:
        lines = ["# rounded block: superellipsoid exponent %g, %d vertices, %d quads (tools/make-rounded-block-obj.py)"
                 % (m, len(vertices), len(quads))]
        lines += ["v " + p for p in points]
        lines += ["f " + " ".join(str(i + 1) for i in q) for q in quads]
    with open(args.output, "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
