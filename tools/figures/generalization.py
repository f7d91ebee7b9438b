#!/usr/bin/env python3
"""Figs 53-56 as images: generalization of reaching (left arm, right arm) and pushing (left, right).

Reads the figure data `cogil experiment 1a --out DIR` writes (DIR/1a_demonstrations.csv,
1a_paths.csv, 1a_scores.csv) and draws each figure's 2x2 panels as the dissertation does: upper
left the recorded hand paths of the demonstrations (starts as stars, targets as circles), upper
right, lower left and lower right the generalization scores of the pre-condition, the internal
constraints and the post-result (Table 1's features), beside the scores Tables 25-26 print.

Writes OUT/fig53_reaching_left.png, fig54_reaching_right.png, fig55_pushing_left.png and
fig56_pushing_right.png.
"""

import argparse
import os
import pathlib
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import tables  # noqa: E402

FILES = {"53": "fig53_reaching_left.png", "54": "fig54_reaching_right.png",
         "55": "fig55_pushing_left.png", "56": "fig56_pushing_right.png"}
GROUPS = ["pre-condition", "internal constraint", "post-result"]
ARM_COLOURS = {"right": "#1f77b4", "left": "#ff7f0e"}
BAR_COLOUR = "#4c72b0"
# Eqs 42-45: a feature is common when its score passes 0.5.
THRESHOLD = 0.5
DPI = 100


def read(directory):
    """The figure data by figure number: its set, demonstrations, paths and scores."""
    demonstrations = tables.grouped(tables.read(directory, "1a_demonstrations"), "figure")
    paths = tables.grouped(tables.read(directory, "1a_paths"), "figure", "file")
    scores = tables.grouped(tables.read(directory, "1a_scores"), "figure")
    figures = {}
    for (figure,), rows in demonstrations.items():
        figures[figure] = {
            "set": rows[0]["set"],
            "demonstrations": rows,
            "paths": {d["file"]: paths[(figure, d["file"])] for d in rows},
            "scores": scores[(figure,)],
        }
    return figures


def box_edges(position, size):
    """The 12 edges of a box standing on its footprint centre `position`."""
    (x, y, z), (sx, sy, sz) = position, size
    xs, ys, zs = (x - sx / 2, x + sx / 2), (y - sy / 2, y + sy / 2), (z, z + sz)
    corners = [(a, b, c) for a in xs for b in ys for c in zs]
    return [(p, q) for i, p in enumerate(corners) for q in corners[i + 1:]
            if sum(u != v for u, v in zip(p, q)) == 1]


def draw_paths(ax, data):
    demonstrations = data["demonstrations"]
    pushing = any(tables.xyz(d, "target start ") != tables.xyz(d, "target end ")
                  for d in demonstrations)
    extent = []
    boxes = {(tables.xyz(d, "target start "), tables.xyz(d, "target size "))
             for d in demonstrations}
    for position, size in sorted(boxes):
        for p, q in box_edges(position, size):
            ax.plot(*zip(p, q), color="0.6", linewidth=0.6)
            extent += [p, q]
    for d in demonstrations:
        points = [tables.xyz(p) for p in data["paths"][d["file"]]]
        extent += points
        colour = ARM_COLOURS[d["arm"]]
        ax.plot(*zip(*points), color=colour, linewidth=1, gid=f"path {d['file']}")
        ax.plot(*[[v] for v in tables.xyz(d, "hand start ")], marker="*", markersize=9,
                color=colour, linestyle="none")
        if pushing:
            ax.plot(*[[v] for v in tables.xyz(d, "target start ")], marker="o", markersize=6,
                    markerfacecolor="white", markeredgecolor="k", linestyle="none")
        ax.plot(*[[v] for v in tables.xyz(d, "target end ")], marker="o", markersize=6,
                color="k", linestyle="none")
    # One scale in x and y; z stretched to half their extent at least (a push is a flat slab).
    rx, ry, rz = (max(v) - min(v) for v in zip(*extent))
    ax.set_box_aspect((rx, ry, max(rz, max(rx, ry) / 2)))
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(5))
    ax.view_init(elev=25, azim=-150)  # from behind the robot's right shoulder
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("y (cm)")
    ax.set_zlabel("z (cm)")
    ax.set_title("Recorded hand trajectories", fontsize=10)
    arms = sorted({d["arm"] for d in demonstrations})
    handles = [plt.Line2D([], [], color=ARM_COLOURS[a], label=f"{a} arm") for a in arms]
    handles.append(plt.Line2D([], [], marker="*", color="0.3", linestyle="none", label="start"))
    if pushing:
        handles.append(plt.Line2D([], [], marker="o", markerfacecolor="white",
                                  markeredgecolor="k", linestyle="none", label="box at start"))
    handles.append(plt.Line2D([], [], marker="o", color="k", linestyle="none",
                              label="box at end" if pushing else "target"))
    handles.append(plt.Line2D([], [], color="0.6", linewidth=0.6, label="box"))
    ax.legend(handles=handles, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, 0.02), ncol=3)


def draw_scores(ax, rows, group):
    rows = [r for r in rows if r["group"] == group]
    features = [int(r["feature"]) for r in rows]
    scores = [float(r["score"]) for r in rows]
    printed = [float(r["dissertation"]) if r["dissertation"] else 0.0 for r in rows]
    width = 0.38
    bars = ax.bar([f - width / 2 for f in features], scores, width, color=BAR_COLOUR,
                  label="this run", gid=f"scores {group}")
    for bar, r in zip(bars, rows):
        if r["stored"] == "1":
            bar.set_edgecolor("k")
            bar.set_linewidth(1.5)
            ax.annotate("stored", (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                        ha="center", va="bottom", fontsize=7)
    ax.bar([f + width / 2 for f in features], printed, width, color="0.8", edgecolor="0.5",
           label="Tables 25-26")
    ax.axhline(THRESHOLD, color="0.4", linestyle="--", linewidth=0.8)
    ax.set_ylim(0, 1.1)
    ax.set_xticks(features)
    ax.set_xticklabels([f"{f}: " + textwrap.fill(r["common feature"], 22)
                        for f, r in zip(features, rows)], fontsize=6.5)
    ax.set_ylabel("score")
    ax.set_title(f"Generalization scores: {group}", fontsize=10)
    ax.legend(fontsize=7, loc="upper right")


def build(figure, data):
    """The 2x2 figure (a matplotlib Figure) of one set."""
    fig = plt.figure(figsize=(12, 9), dpi=DPI)
    fig.suptitle(f"Fig. {figure}: generalization of {data['set']} "
                 f"({len(data['demonstrations'])} demonstrations)", fontsize=13)
    draw_paths(fig.add_subplot(2, 2, 1, projection="3d"), data)
    for i, group in enumerate(GROUPS):
        draw_scores(fig.add_subplot(2, 2, i + 2), data["scores"], group)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    return fig


def draw(directory, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for figure, data in sorted(read(directory).items()):
        fig = build(figure, data)
        written.append(os.path.join(out_dir, FILES[figure]))
        fig.savefig(written[-1], dpi=DPI)
        plt.close(fig)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", help="the --out folder of cogil experiment 1a")
    parser.add_argument("--out", default="out/figures", help="folder for the images")
    args = parser.parse_args()
    print("\n".join(draw(args.data, args.out)))


if __name__ == "__main__":
    main()
