#!/usr/bin/python3
"""Draws the paper's Fig. 5: a hand's feedback force over time, one curve per run.

Reads the CSV logs a HandForceLogger writes (time, then <hand>.fx, .fy, .fz
[, .mx, .my, .mz] per hand) and writes one PNG.

    tools/plot-hand-forces.py --run success=out/success/hand_forces.csv \\
        --run failure=out/failure/hand_forces.csv --hand left --component fz \\
        --output out/fig5.png

Needs Debian's python3-matplotlib (tools/install-deps.sh installs it). The PNG
is written to a temporary file and renamed, so a failed run leaves none.
"""

import argparse
import csv
import sys

import plotting  # tools/plotting.py

TOOL = "plot-hand-forces"


def fail(message):
    plotting.fail(TOOL, message)


def read_log(path, column):
    """The (times, values) of one column of a force log."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows or not rows[0] or rows[0][0] != "time":
        fail(f"{path}:1: not a hand force log (the first column must be 'time')")
    header = rows[0]
    if column not in header:
        fail(f"{path}:1: no column '{column}'; the log has {', '.join(header[1:])}")
    index = header.index(column)
    times, values = [], []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            fail(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        try:
            times.append(float(row[0]))
            values.append(float(row[index]))
        except ValueError:
            fail(f"{path}:{line}: not a number")
    if not times:
        fail(f"{path}: the log has no rows")
    return times, values


def parse_run(text):
    label, sep, path = text.partition("=")
    if not sep or not label or not path:
        raise argparse.ArgumentTypeError(f"expected LABEL=FILE, got '{text}'")
    return label, path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=parse_run, action="append", required=True, metavar="LABEL=CSV",
                        help="a run's force log, with its label in the legend (repeat for each run)")
    parser.add_argument("--hand", default="left", help="the hand's label in the logs (default: left)")
    parser.add_argument("--component", default="fz", choices=["fx", "fy", "fz", "mx", "my", "mz"],
                        help="force (N) or moment (N m) component (default: fz, the paper's vertical force)")
    parser.add_argument("--output", required=True, help="PNG file to write")
    parser.add_argument("--title", default="Vertical force applied to the ring (paper's Fig. 5)")
    args = parser.parse_args()

    column = f"{args.hand}.{args.component}"
    curves = [(label, read_log(path, column)) for label, path in args.run]

    plt = plotting.pyplot(TOOL)

    unit = "N" if args.component.startswith("f") else "N m"
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, (times, values) in curves:
        ax.plot(times, values, label=label, linewidth=1.2)
    ax.axhline(0.0, color="0.6", linewidth=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"{column} = K (x - x_ref) ({unit})")
    ax.set_title(args.title)
    ax.grid(True, linewidth=0.3)
    ax.legend()
    fig.tight_layout()

    plotting.save_png(TOOL, fig, args.output, dpi=120)


if __name__ == "__main__":
    main()
