"""Shared by the plot helpers in tools/: loading matplotlib and writing a PNG
so that a failed run leaves none."""

import os
import sys
import tempfile


def fail(tool, message):
    print(f"{tool}: error: {message}", file=sys.stderr)
    sys.exit(1)


def pyplot(tool):
    """matplotlib.pyplot on the Agg back end, or a clear error."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail(tool, "matplotlib is missing: install Debian's python3-matplotlib (tools/install-deps.sh)")
    return plt


def save_png(tool, fig, path, dpi):
    """Writes fig to path through a temporary file in the same folder and a rename."""
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        fail(tool, f"{path}: the folder {directory} does not exist")
    handle, temporary = tempfile.mkstemp(suffix=".png", dir=directory)
    os.close(handle)
    # mkstemp makes the file private (0600); give it the mode a plain open would.
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(temporary, 0o666 & ~umask)
    try:
        fig.savefig(temporary, dpi=dpi)
        os.replace(temporary, path)
    except Exception as e:  # no half-written PNG on any failure
        os.unlink(temporary)
        fail(tool, f"{path}: {e}")
    print(f"wrote {path}")
