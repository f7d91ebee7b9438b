#!/usr/bin/env python3
"""ctest: the figures of Experiments 1A (Figs 53-56), 1B (Figs 63-64) and 2 (Fig. 73).

Runs `cogil experiment ID --out WORK`, checks the figure data against the bundled demonstrations
and against what the figures show, draws the figures and checks what was drawn and written:

- 1a: each figure's demonstrations are those of its bundled set (and arm), each path is its file's
  samples, the stored features (the bars marked "stored") are Table 27's of the set (index.json)
  and the largest of their group, above 0.5; the scores are 1a.csv's; the 3-D panel has a path
  and a star per demonstration, the bars are the scores. Table 15's chart has a pair of bars
  per executed push and the average for each column, this run's the CSV's values (the average
  their mean) and the printed ones the dissertation's.
- 1b: every push point lies on the pushed face, both outcomes occur, the Gaussian is the mean and
  covariance of the successful points and its mean lies inside their convex hull; the ellipses
  are drawn around that mean.
- 2: a yo-yo motion per demonstrated sequence, each generated one starting at its start and ending
  near its goal (the demonstration's end) after as long; each planned sequence runs reaching,
  grasping, yo-yo motion, its reach ending at the yo-yo.

Every image must be a PNG of the figure's size showing the colours of its data.
"""

import argparse
import json
import math
import os
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import generalization  # noqa: E402
import matplotlib.colors  # noqa: E402
import matplotlib.image  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import push_points  # noqa: E402
import table15  # noqa: E402
import tables  # noqa: E402
import yoyo  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("COGIL_DATA", REPO / "data"))
# Figs 53-56: the bundled set and arm each one draws (None: both arms).
FIGURE_SETS = {"53": ("reaching", "left"), "54": ("reaching", "right"),
               "55": ("pushing_left", None), "56": ("pushing_right", None)}
GROUP_SIZES = {"pre-condition": 4, "internal constraint": 3, "post-result": 4}
GROUP_KEYS = {"pre-condition": "pre", "internal constraint": "internal", "post-result": "post"}
SCORE_COLUMNS = {"pre-condition": "pre", "internal constraint": "int", "post-result": "post"}
NEAR = 8.0  # cm: Table 2's "hand at the object"

failures = []


def expect(condition, message):
    if not condition:
        failures.append(message)
    return condition


def bundled(name):
    index = json.loads((DATA / "demos/index.json").read_text())
    entry = next(s for s in index["sets"] if s["name"] == name)
    files = {f"data/demos/{f}": json.loads((DATA / "demos" / f).read_text())
             for f in entry["files"]}
    return entry, files


def check_image(path, figure, colours):
    """A PNG of the figure's size on which every one of the data's `colours` covers 200 pixels
    (axes, labels and a 3-D panel's panes alone show none of them)."""
    expect(os.path.getsize(path) > 20000, f"{path}: {os.path.getsize(path)} bytes")
    image = matplotlib.image.imread(path)
    width, height = (round(v * figure.dpi) for v in figure.get_size_inches())
    expect(image.shape[:2] == (height, width), f"{path}: {image.shape} is not {height}x{width}")
    for colour in colours:
        target = np.array(matplotlib.colors.to_rgb(colour))
        pixels = int((np.abs(image[..., :3] - target).max(axis=-1) < 0.06).sum())
        expect(pixels >= 200, f"{path}: {pixels} pixels of {colour}")


def draw_and_check(build, args, path, colours):
    figure = build(*args)
    figure.savefig(path, dpi=figure.dpi)
    check_image(path, figure, colours)
    return figure


def check_1a(work):
    data = generalization.read(work)
    expect(sorted(data) == sorted(FIGURE_SETS), f"figures {sorted(data)}")
    by_label = {r["set"]: r for r in tables.read(work, "1a")}
    for figure, (name, arm) in FIGURE_SETS.items():
        if figure not in data:
            continue
        d = data[figure]
        entry, files = bundled(name)
        wanted = {f for f, demo in files.items() if arm is None or demo["arm"] == arm}
        drawn = [r["file"] for r in d["demonstrations"]]
        expect(len(drawn) == len(set(drawn)) and set(drawn) == wanted,
               f"Fig {figure}: demonstrations {sorted(drawn)}, the set has {sorted(wanted)}")
        for r in d["demonstrations"]:
            demo = files.get(r["file"])
            if not demo:
                continue
            samples, path = demo["samples"], d["paths"][r["file"]]
            expect(len(path) == len(samples), f"{r['file']}: {len(path)} of {len(samples)} samples")
            expect(all(tables.xyz(p) == tuple(s["hand"]) for p, s in zip(path, samples)),
                   f"{r['file']}: the path is not the file's hand positions")
            expect(tables.xyz(r, "hand start ") == tuple(samples[0]["hand"]),
                   f"{r['file']}: the star is not the first sample")
            expect(tables.xyz(r, "target end ") == tuple(demo["target"]["end"]),
                   f"{r['file']}: the circle is not the target's end")
        printed_row = by_label.get(d["set"], {})
        for group, size in GROUP_SIZES.items():
            rows = [s for s in d["scores"] if s["group"] == group]
            scores = [float(s["score"]) for s in rows]
            expect(len(rows) == size and all(0 <= s <= 1 for s in scores),
                   f"Fig {figure} {group}: scores {scores}")
            expect(scores == [float(printed_row.get(f"{SCORE_COLUMNS[group]}{k + 1}", "nan"))
                              for k in range(len(scores))],
                   f"Fig {figure} {group}: the bars are not 1a.csv's scores")
            stored = [int(s["feature"]) for s in rows if s["stored"] == "1"]
            expected = entry["expected"][GROUP_KEYS[group]]
            expect(stored == ([expected] if expected else []),
                   f"Fig {figure} {group}: stored {stored}, Table 27 has {expected}")
            if stored:
                best = scores[stored[0] - 1]
                expect(best >= 0.5 and best == max(scores),
                       f"Fig {figure} {group}: the stored feature scores {best} of {scores}")
            else:
                expect(max(scores) < 0.5, f"Fig {figure} {group}: nothing stored in {scores}")
        colours = {generalization.ARM_COLOURS[r["arm"]] for r in d["demonstrations"]}
        figure_ = draw_and_check(generalization.build, (figure, d),
                                 os.path.join(work, generalization.FILES[figure]),
                                 colours | {generalization.BAR_COLOUR})
        space, *bars = figure_.axes
        lines = [line for line in space.get_lines() if (line.get_gid() or "").startswith("path")]
        stars = [line for line in space.get_lines() if line.get_marker() == "*"]
        expect(len(lines) == len(drawn) and len(stars) == len(drawn),
               f"Fig {figure}: {len(lines)} paths and {len(stars)} stars for {len(drawn)}")
        for ax, group in zip(bars, GROUP_SIZES):
            heights = [p.get_height() for p in ax.patches if p.get_gid() == f"scores {group}"]
            want = [float(s["score"]) for s in d["scores"] if s["group"] == group]
            expect(heights == want, f"Fig {figure} {group}: bars {heights}, scores {want}")
        plt.close(figure_)
    check_table15(work)


def check_table15(work):
    data = table15.read(work)
    pushes = data["pushes"][:-1]
    expect(len(pushes) == 8 and len(set(pushes)) == 8, f"Table 15: pushes {pushes}")
    figure = draw_and_check(table15.build, (data,), os.path.join(work, table15.FILE),
                            set(table15.COLOURS.values()))
    for ax, (column, _) in zip(figure.axes, table15.COLUMNS):
        run = data["run"][column]
        expect(math.isclose(run[-1], sum(run[:-1]) / len(pushes), abs_tol=1e-6),
               f"Table 15 {column}: the average {run[-1]} is not the pushes' mean")
        for who in ("run", "printed"):
            heights = [p.get_height() for p in ax.patches if p.get_gid() == f"{who} {column}"]
            expect(heights == data[who][column], f"Table 15 {column}: {who} bars {heights}")
        expect(all(0 <= v < 50 for v in data["printed"][column]),
               f"Table 15 {column}: printed {data['printed'][column]}")
    plt.close(figure)


def inside_hull(point, points):
    """Is `point` strictly inside the convex hull of `points` (Andrew's monotone chain)?"""
    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def chain(ps):
        out = []
        for p in ps:
            while len(out) >= 2 and cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    ps = sorted(set(points))
    hull = chain(ps) + chain(reversed(ps))  # counter-clockwise
    return len(hull) >= 3 and all(cross(hull[i], hull[(i + 1) % len(hull)], point) > 0
                                  for i in range(len(hull)))


def check_1b(work):
    data = push_points.read(work)
    box, fit = data["box"], data["fit"]
    ok, failed = data["succeeded"], data["failed"]
    expect(len(ok) >= 3 and failed, f"{len(ok)} successful and {len(failed)} failed pushes")
    for a in tables.read(work, "1b_attempts"):
        x, y, z = tables.xyz(a)
        expect(abs(y - box["pushed face y"]) < 0.5
               and abs(x - box["x"]) <= box["length x"] / 2 + 1
               and box["z"] - 1 <= z <= box["z"] + box["height z"] + 1,
               f"push point {(x, y, z)} is not on the pushed face")
    n = len(ok)
    mean = [sum(p[i] for p in ok) / n for i in (0, 1)]
    expect(math.dist(mean, (fit["mean x"], fit["mean z"])) < 1e-6,
           f"the Gaussian's mean {fit['mean x']}, {fit['mean z']} is not the points' {mean}")
    cov = [sum((p[i] - mean[i]) * (p[j] - mean[j]) for p in ok) / (n - 1)
           for i, j in ((0, 0), (0, 1), (1, 1))]
    expect(all(abs(a - b) < 1e-6 for a, b in zip(cov, (fit["var x"], fit["cov xz"], fit["var z"]))),
           f"the Gaussian's covariance is not the points' {cov}")
    expect(inside_hull((fit["mean x"], fit["mean z"]), ok),
           "the Gaussian's mean is outside the successful points' convex hull")
    figure = draw_and_check(push_points.build, (data,), os.path.join(work, push_points.FILE),
                            push_points.COLOURS.values())
    ellipses = [p for p in figure.axes[1].patches if (p.get_gid() or "").startswith("fit ")]
    expect(len(ellipses) == 2 and all(
        math.dist(e.center, (fit["mean x"], fit["mean z"])) < 1e-9 for e in ellipses),
           "the fitted ellipses are not drawn around the mean")
    plt.close(figure)


def check_2(work):
    data = yoyo.read(work)
    entry, _ = bundled("yoyo_playing")
    goals = data["goals"]
    expect(len(goals) == len(entry["files"]),
           f"{len(goals)} yo-yo motions for {len(entry['files'])} demonstrated sequences")
    for g in goals:
        motion = g["yo-yo motion"]
        demo = data["paths"].get((motion, "demonstrated"))
        made = data["paths"].get((motion, "generated"))
        if not expect(demo and made, f"yo-yo motion {motion}: a path is missing"):
            continue
        length = sum(math.dist(tables.xyz(a), tables.xyz(b)) for a, b in zip(made, made[1:]))
        goal, end = tables.xyz(g, "goal "), tables.xyz(made[-1])
        expect(tables.xyz(demo[-1]) == goal and tables.xyz(demo[0]) == tables.xyz(g, "start "),
               f"yo-yo motion {motion}: the goal is not the demonstration's end")
        expect(math.dist(tables.xyz(made[0]), tables.xyz(g, "start ")) < 1e-6,
               f"yo-yo motion {motion}: the DMP starts elsewhere")
        expect(math.dist(end, goal) < 0.02 * length,
               f"yo-yo motion {motion}: ends {math.dist(end, goal):.2f} cm from its goal "
               f"(path {length:.1f} cm)")
        expect(abs(float(made[-1]["t"]) - float(g["duration"])) < 0.02,
               f"yo-yo motion {motion}: generated for {made[-1]['t']} s of {g['duration']}")
    sequences = data["sequences"]
    expect(len(sequences) == 3, f"{len(sequences)} planned sequences")
    for (location,), rows in sequences.items():
        behaviors = [b for (b,) in tables.grouped(rows, "behavior")]
        expect(behaviors[-3:] == ["reaching", "grasping", "yo-yo motion"],
               f"location {location}: {behaviors}")
        reach_end = tables.xyz([r for r in rows if r["behavior"] == "reaching"][-1])
        expect(math.dist(reach_end, tables.xyz(rows[0], "yo-yo ")) < NEAR,
               f"location {location}: the reach ends at {reach_end}")
    for build, name, n in ((yoyo.build_motion, yoyo.MOTION_FILE, len(goals)),
                           (yoyo.build_sequences, yoyo.SEQUENCE_FILE, len(sequences))):
        figure = draw_and_check(build, (data,), os.path.join(work, name), yoyo.COLOURS[:n])
        drawn = [line for line in figure.axes[0].get_lines() if line.get_gid()]
        want = 2 * len(goals) if build is yoyo.build_motion else len(sequences)
        expect(len(drawn) == want, f"{name}: {len(drawn)} paths drawn, {want} in the data")
        plt.close(figure)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cogil", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--experiment", required=True, choices=["1a", "1b", "2"])
    args = parser.parse_args()
    subprocess.run([args.cogil, "experiment", args.experiment, "--out", args.work], check=True,
                   stdout=subprocess.DEVNULL)
    {"1a": check_1a, "1b": check_1b, "2": check_2}[args.experiment](args.work)
    print(f"experiment {args.experiment}: {len(failures)} failed checks")
    for f in failures[:30]:
        print(f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
