#!/usr/bin/python3
"""Draws snapshot frames of a run from its VTK time series, as PNG files.

Each snapshot shows the object's points and edges (a VTKExporter .pvd series)
in two orthographic views, from above (x-y) and from the side (x-z), with an
optional upright cylinder obstacle, like the paper's Figs. 3 and 4.

    tools/plot-snapshots.py out/success/ring.pvd --times 0 1 2 3 4.5 \\
        --cylinder 0 0 -0.03 0.025 0.06 --highlight 10 30 --output out/success/snapshots.png

Until the off-screen OpenGL renderer lands this is the snapshot path of the
main job. Needs Debian's python3-matplotlib. The PNG is written to a
temporary file and renamed, so a failed run leaves none.
"""

import argparse
import os
import sys

import plotting  # tools/plotting.py

TOOL = "plot-snapshots"
import xml.etree.ElementTree as ElementTree


def fail(message):
    plotting.fail(TOOL, message)


def read_series(pvd):
    """[(time, file)] of a ParaView collection."""
    try:
        root = ElementTree.parse(pvd).getroot()
    except (OSError, ElementTree.ParseError) as e:
        fail(f"{pvd}: {e}")
    frames = []
    for d in root.iter("DataSet"):
        try:
            frames.append((float(d.get("timestep")), os.path.join(os.path.dirname(pvd), d.get("file"))))
        except (TypeError, ValueError):
            fail(f"{pvd}: a DataSet without a numeric timestep and a file")
    if not frames:
        fail(f"{pvd}: no frames")
    return frames


def read_frame(vtu):
    """(points as [(x, y, z)], edges as [(i, j)]) of an ASCII VTK unstructured grid."""
    try:
        root = ElementTree.parse(vtu).getroot()
    except (OSError, ElementTree.ParseError) as e:
        fail(f"{vtu}: {e}")
    arrays = {a.get("Name"): a.text.split() for a in root.iter("DataArray") if a.text is not None}
    if "Points" not in arrays:
        fail(f"{vtu}: no Points array")
    values = [float(v) for v in arrays["Points"]]
    points = [tuple(values[i:i + 3]) for i in range(0, len(values), 3)]
    edges = []
    if "connectivity" in arrays and "offsets" in arrays:
        connectivity = [int(v) for v in arrays["connectivity"]]
        start = 0
        for end in (int(v) for v in arrays["offsets"]):
            cell = connectivity[start:end]
            if len(cell) == 2:
                edges.append((cell[0], cell[1]))
            start = end
    return points, edges


def nearest(frames, t):
    return min(frames, key=lambda f: abs(f[0] - t))


def draw(ax, points, edges, highlight, view, cylinder):
    a, b = (0, 1) if view == "top" else (0, 2)
    if cylinder:
        import matplotlib.patches as patches
        cx, cy, cz, r, h = cylinder
        if view == "top":
            ax.add_patch(patches.Circle((cx, cy), r, color="0.8"))
        else:
            ax.add_patch(patches.Rectangle((cx - r, cz - h / 2), 2 * r, h, color="0.8"))
    for i, j in edges:
        ax.plot([points[i][a], points[j][a]], [points[i][b], points[j][b]], color="tab:red", linewidth=1.5)
    ax.plot([p[a] for p in points], [p[b] for p in points], ".", color="tab:red", markersize=3)
    for k in highlight:
        if k < len(points):
            ax.plot(points[k][a], points[k][b], "o", color="tab:blue", markersize=5)
    ax.set_aspect("equal")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("series", help="a VTKExporter .pvd file")
    parser.add_argument("--times", type=float, nargs="+", required=True, help="snapshot times (s)")
    parser.add_argument("--cylinder", type=float, nargs=5, metavar=("CX", "CY", "CZ", "R", "H"),
                        help="an upright (z) cylinder to draw: centre, radius, height (m)")
    parser.add_argument("--highlight", type=int, nargs="*", default=[], help="points to mark (e.g. grasped nodes)")
    parser.add_argument("--output", required=True, help="PNG file to write")
    parser.add_argument("--title", default="")
    args = parser.parse_args()

    frames = read_series(args.series)
    chosen = [nearest(frames, t) for t in args.times]
    shots = [(t, read_frame(f)) for t, f in chosen]
    plt = plotting.pyplot(TOOL)

    fig, axes = plt.subplots(2, len(shots), figsize=(2.6 * len(shots), 5.2), squeeze=False)
    xs = [p[0] for _, (pts, _) in shots for p in pts]
    ys = [p[1] for _, (pts, _) in shots for p in pts]
    zs = [p[2] for _, (pts, _) in shots for p in pts]
    if args.cylinder:
        cx, cy, cz, r, h = args.cylinder
        xs += [cx - r, cx + r]
        ys += [cy - r, cy + r]
        zs += [cz + h / 2, min(zs) - 0.2 * r]
    pad = 0.05 * max(max(xs) - min(xs), max(ys) - min(ys), 1e-9)
    for c, (t, (points, edges)) in enumerate(shots):
        for row, view in enumerate(("top", "side")):
            ax = axes[row][c]
            draw(ax, points, edges, args.highlight, view, args.cylinder)
            ax.set_xlim(min(xs) - pad, max(xs) + pad)
            ax.set_ylim((min(ys) - pad, max(ys) + pad) if view == "top" else (min(zs) - pad, max(zs) + pad))
            ax.tick_params(labelsize=6)
            ax.set_title(f"t = {t:g} s, {'from above' if view == 'top' else 'side (x-z)'}", fontsize=8)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()

    plotting.save_png(TOOL, fig, args.output, dpi=110)


if __name__ == "__main__":
    main()
