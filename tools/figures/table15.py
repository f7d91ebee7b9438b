#!/usr/bin/env python3
"""Table 15 as a chart: the errors of Experiment 1A's executed pushes beside the printed ones.

Reads `cogil experiment 1a --out DIR`'s DIR/1a_table15.csv (a row per push "1-L1" ... "1-R4",
then "average" and "dissertation") and draws one panel per column of Table 15: reaching error,
pushing DTW distance, overall error by the encoders, overall error by the box (standing in for
the Kinect column). Each push has this run's bar and the dissertation's bar; the last pair is the
average.

Writes OUT/table15_dtw.png.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import tables  # noqa: E402

FILE = "table15_dtw.png"
COLUMNS = [("reaching", "reaching error"), ("pushing DTW", "pushing: DTW distance"),
           ("overall (encoder)", "overall error (encoders)"),
           ("overall (box)", "overall error (box; Table 15: Kinect)")]
COLOURS = {"run": "#1f77b4", "printed": "#ff7f0e"}
DPI = 100


def printed_cells(text):
    return [float(v) for v in text.split(",")] if text.strip() else [float("nan")] * 4


def read(directory):
    """{"pushes": [...], "run": {column: [values]}, "printed": {column: [values]}}, the average
    last in each list."""
    rows = tables.read(directory, "1a_table15")
    pushes = [r for r in rows if r["push"] not in ("average", "dissertation")]
    average = next(r for r in rows if r["push"] == "average")
    ordered = pushes + [average]
    printed = [printed_cells(r["Table 15"]) for r in ordered]
    return {
        "pushes": [r["push"] for r in pushes] + ["average"],
        "run": {c: [float(r[c]) for r in ordered] for c, _ in COLUMNS},
        "printed": {c: [p[k] for p in printed] for k, (c, _) in enumerate(COLUMNS)},
    }


def build(data):
    fig, axes = plt.subplots(2, 2, figsize=(12, 8), dpi=DPI)
    fig.suptitle("Table 15: Experiment 1A's executed pushes against the dissertation's (cm)",
                 fontsize=12)
    x = np.arange(len(data["pushes"]))
    for ax, (column, title) in zip(axes.flat, COLUMNS):
        ax.bar(x - 0.2, data["run"][column], 0.4, color=COLOURS["run"], label="this run",
               gid=f"run {column}")
        ax.bar(x + 0.2, data["printed"][column], 0.4, color=COLOURS["printed"],
               label="dissertation", gid=f"printed {column}")
        ax.axvline(len(x) - 1.5, color="0.6", linewidth=0.8)
        ax.set_xticks(x, data["pushes"], fontsize=8)
        ax.set_ylabel("cm")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return fig


def draw(directory, out_dir):
    return tables.save(build(read(directory)), out_dir, FILE)


if __name__ == "__main__":
    tables.command_line(__doc__.splitlines()[0], "1a", draw)
