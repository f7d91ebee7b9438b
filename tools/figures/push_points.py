#!/usr/bin/env python3
"""Figs 63-64 as an image: the coached push points of Experiment 1B and their Gaussian.

Reads `cogil experiment 1b --out DIR`'s DIR/1b_attempts.csv (every coached push), 1b_gaussian.csv
(the Gaussian fitted to the successful ones, and Fig 64's printed one) and 1b_box.csv (the coached
box), and draws the pushed face as the pusher sees it (x to the right, z up, cm): on the left the
push points (Fig 63: circles the pushes that slid the box, stars those that did not), on the right
the successful points with the fitted Gaussian's density, its 1- and 2-sigma ellipses and mean,
and the printed Gaussian's 1-sigma ellipse (Fig 64).

Writes OUT/fig64_push_points.png.
"""

import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Ellipse, Rectangle  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import tables  # noqa: E402

FILE = "fig64_push_points.png"
COLOURS = {"succeeded": "#2ca02c", "failed": "#d62728", "face": "#fff3b0", "fit": "#08306b",
           "printed": "#ff7f0e"}
DPI = 100


def read(directory):
    attempts = tables.read(directory, "1b_attempts")
    gaussians = {g["fit"]: {k: float(v) for k, v in g.items() if k != "fit"}
                 for g in tables.read(directory, "1b_gaussian")}
    box = {k: float(v) for k, v in tables.read(directory, "1b_box")[0].items() if k != "direction"}
    return {
        "succeeded": [(float(a["x"]), float(a["z"])) for a in attempts if a["success"] == "1"],
        "failed": [(float(a["x"]), float(a["z"])) for a in attempts if a["success"] == "0"],
        "fit": gaussians["this run"],
        "printed": gaussians["Fig 64"],
        "box": box,
    }


def covariance(g):
    return np.array([[g["var x"], g["cov xz"]], [g["cov xz"], g["var z"]]])


def ellipse(g, sigmas, **style):
    """The ellipse at `sigmas` standard deviations of the Gaussian `g`."""
    values, vectors = np.linalg.eigh(covariance(g))
    angle = math.degrees(math.atan2(vectors[1, 1], vectors[0, 1]))
    return Ellipse((g["mean x"], g["mean z"]), 2 * sigmas * math.sqrt(values[1]),
                   2 * sigmas * math.sqrt(values[0]), angle=angle, fill=False, **style)


def draw_face(ax, box):
    ax.add_patch(Rectangle((box["x"] - box["length x"] / 2, box["z"]), box["length x"],
                           box["height z"], facecolor=COLOURS["face"], edgecolor="0.4", zorder=0))
    ax.set_aspect("equal")
    ax.set_xlim(box["x"] - box["length x"] / 2 - 3, box["x"] + box["length x"] / 2 + 3)
    ax.set_ylim(box["z"] - 2, box["z"] + box["height z"] + 2)
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("z (cm)")


def build(data):
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 8), dpi=DPI)
    box = data["box"]
    fig.suptitle(f"Experiment 1B: push points on the box's right face (y = {box['pushed face y']:g}"
                 " cm), pushed to the left", fontsize=12)
    draw_face(left, box)
    left.plot(*zip(*data["succeeded"]), "o", markerfacecolor="none",
              markeredgecolor=COLOURS["succeeded"],
              label=f"pushed the box ({len(data['succeeded'])})")
    left.plot(*zip(*data["failed"]), "*", color=COLOURS["failed"],
              label=f"did not ({len(data['failed'])})")
    left.set_title("Fig. 63: push points of the coaching session", fontsize=10)
    left.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2)

    draw_face(right, box)
    fit = data["fit"]
    xs = np.linspace(*right.get_xlim(), 200)
    zs = np.linspace(*right.get_ylim(), 200)
    gx, gz = np.meshgrid(xs, zs)
    offsets = np.stack([gx - fit["mean x"], gz - fit["mean z"]], axis=-1)
    inverse = np.linalg.inv(covariance(fit))
    density = np.exp(-0.5 * np.einsum("...i,ij,...j", offsets, inverse, offsets))
    density /= 2 * math.pi * math.sqrt(np.linalg.det(covariance(fit)))
    # Density contours from a twentieth of the peak up, so the face shows beyond them.
    peak = density.max()
    right.contourf(gx, gz, density, levels=[peak * f for f in (0.05, 0.2, 0.4, 0.6, 0.8, 1.0)],
                   cmap="Blues", alpha=0.75, zorder=1)
    for sigmas in (1, 2):
        right.add_patch(ellipse(fit, sigmas, edgecolor=COLOURS["fit"], linewidth=1.2, zorder=3,
                                gid=f"fit {sigmas} sigma"))
    right.add_patch(ellipse(data["printed"], 1, edgecolor=COLOURS["printed"], linestyle="--",
                            linewidth=1.5, zorder=3, label="Fig. 64's Gaussian (1 sigma)"))
    right.plot(*zip(*data["succeeded"]), "o", markerfacecolor="none",
               markeredgecolor=COLOURS["succeeded"], zorder=4, label="successful push points")
    right.plot([fit["mean x"]], [fit["mean z"]], "+", color="k", markersize=12, mew=2, zorder=5,
               label=f"mean ({fit['mean x']:.2f}, {fit['mean z']:.2f})")
    right.plot([], [], color=COLOURS["fit"], label="fitted Gaussian: 1 and 2 sigma")
    right.set_title("Fig. 64: the Gaussian of the successful push points", fontsize=10)
    right.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    return fig


def draw(directory, out_dir):
    return tables.save(build(read(directory)), out_dir, FILE)


if __name__ == "__main__":
    tables.command_line(__doc__.splitlines()[0], "1b", draw)
