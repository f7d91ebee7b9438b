#!/usr/bin/env python3
"""Fig. 73 as images: the yo-yo motions Experiment 2 generates.

Reads `cogil experiment 2 --out DIR`'s figure data and draws two figures of 2x2 panels (the path
in space upper left, then x, y and z over time, as Figs 70 and 73 do):

- OUT/fig73_yoyo_motion.png: each demonstrated yo-yo motion (2_yoyo_paths.csv, dashed) and the
  learned DMP's from the same start to the same goal (solid; Table 17 compares them), starts as
  stars, goals as circles (2_yoyo_goals.csv);
- OUT/fig73_sequences.png: the motion planned for "play the yo-yo" with the yo-yo at three
  locations (circles; 2_sequence_paths.csv), reaching, grasping and yo-yo motion one after the
  other, each behavior drawn over 100 timing steps as Fig. 73 counts them.
"""

import argparse
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import tables  # noqa: E402

MOTION_FILE = "fig73_yoyo_motion.png"
SEQUENCE_FILE = "fig73_sequences.png"
COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]
STEPS = 100  # timing steps per behavior (Fig. 73)
DPI = 100


def read(directory):
    paths = tables.grouped(tables.read(directory, "2_yoyo_paths"), "yo-yo motion", "trajectory")
    goals = tables.read(directory, "2_yoyo_goals")
    sequences = tables.grouped(tables.read(directory, "2_sequence_paths"), "location")
    return {"paths": paths, "goals": goals, "sequences": sequences}


def four_panels(title):
    fig = plt.figure(figsize=(12, 9), dpi=DPI)
    fig.suptitle(title, fontsize=13)
    space = fig.add_subplot(2, 2, 1, projection="3d")
    space.set_xlabel("x (cm)")
    space.set_ylabel("y (cm)")
    space.set_zlabel("z (cm)")
    axes = [fig.add_subplot(2, 2, i + 2) for i in range(3)]
    for ax, axis in zip(axes, "xyz"):
        ax.set_ylabel(f"{axis} (cm)")
    return fig, space, axes


def build_motion(data):
    fig, space, axes = four_panels("Fig. 73: the learned DMP's yo-yo motions (solid) against the "
                                   "demonstrations (dashed)")
    for i, goal in enumerate(data["goals"]):
        motion = goal["yo-yo motion"]
        colour = COLOURS[i % len(COLOURS)]
        for kind, style in (("demonstrated", "--"), ("generated", "-")):
            rows = data["paths"][(motion, kind)]
            points = [tables.xyz(r) for r in rows]
            times = [float(r["t"]) for r in rows]
            label = f"yo-yo motion {motion}" if kind == "generated" else None
            space.plot(*zip(*points), style, color=colour, linewidth=1, label=label,
                       gid=f"{kind} {motion}")
            for ax, values in zip(axes, zip(*points)):
                ax.plot(times, values, style, color=colour, linewidth=1)
        space.plot(*[[v] for v in tables.xyz(goal, "start ")], "*", color=colour, markersize=9)
        space.plot(*[[v] for v in tables.xyz(goal, "goal ")], "o", color=colour, markersize=6)
    space.set_title("Hand paths (stars: starts, circles: goals)", fontsize=10)
    space.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.02), ncol=3)
    for ax in axes:
        ax.set_xlabel("t (s)")
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    return fig


def steps_of(rows):
    """Each row's timing step: behavior k of the sequence spans steps 100 k to 100 (k + 1)."""
    behaviors = tables.grouped(rows, "behavior")
    steps = []
    for k, members in enumerate(behaviors.values()):
        t = [float(r["t"]) for r in members]
        span = (t[-1] - t[0]) or 1.0
        steps.extend(STEPS * (k + (v - t[0]) / span) for v in t)
    return [b for (b,) in behaviors], steps


def build_sequences(data):
    fig, space, axes = four_panels("Fig. 73: the motion generated for \"play the yo-yo\" at three "
                                   "locations")
    names = []
    for i, ((location,), rows) in enumerate(data["sequences"].items()):
        colour = COLOURS[i % len(COLOURS)]
        points = [tables.xyz(r) for r in rows]
        yoyo = tables.xyz(rows[0], "yo-yo ")
        space.plot(*zip(*points), color=colour, linewidth=1, gid=f"sequence {location}",
                   label=f"yo-yo at ({yoyo[0]:g}, {yoyo[1]:g})")
        space.plot(*[[v] for v in yoyo], "o", color=colour, markersize=7)
        names, steps = steps_of(rows)
        for ax, values in zip(axes, zip(*points)):
            ax.plot(steps, values, color=colour, linewidth=1)
    space.set_title("Hand paths (circles: the yo-yo)", fontsize=10)
    space.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.02), ncol=3)
    for ax in axes:
        ax.set_xlabel("timing step")
        for k, name in enumerate(names):
            ax.axvspan(STEPS * k, STEPS * (k + 1), color="0.92" if k % 2 else "0.98", zorder=0)
            ax.text(STEPS * (k + 0.5), 1.01, name, transform=ax.get_xaxis_transform(),
                    ha="center", va="bottom", fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    return fig


def draw(directory, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    data = read(directory)
    written = []
    for build, name in ((build_motion, MOTION_FILE), (build_sequences, SEQUENCE_FILE)):
        fig = build(data)
        written.append(os.path.join(out_dir, name))
        fig.savefig(written[-1], dpi=DPI)
        plt.close(fig)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", help="the --out folder of cogil experiment 2")
    parser.add_argument("--out", default="out/figures", help="folder for the images")
    args = parser.parse_args()
    print("\n".join(draw(args.data, args.out)))


if __name__ == "__main__":
    main()
