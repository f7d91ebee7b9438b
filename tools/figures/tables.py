"""The CSV tables `cogil experiment ID --out DIR` writes, read for the figures and their checks."""

import argparse
import csv
import os
import pathlib


def read(directory, table):
    """DIR/<table>.csv as a list of dicts, column header to text."""
    with (pathlib.Path(directory) / f"{table}.csv").open(newline="") as f:
        return list(csv.DictReader(f))


def xyz(row, prefix=""):
    """The point in the columns `<prefix>x`, `<prefix>y`, `<prefix>z`."""
    return tuple(float(row[f"{prefix}{axis}"]) for axis in "xyz")


def grouped(rows, *columns):
    """Rows grouped by the values of `columns`, in order of first appearance."""
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[c] for c in columns), []).append(r)
    return groups


def save(fig, out_dir, name):
    """Writes `fig` as OUT_DIR/name at its own resolution, closes it and returns the path."""
    import matplotlib.pyplot as plt  # the caller chose the backend

    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=fig.dpi)
    plt.close(fig)
    return path


def command_line(description, experiment, draw):
    """A figure script's command line: DATA, the --out folder of `cogil experiment EXPERIMENT`,
    and --out, the folder for the image; prints the path draw(DATA, OUT) returns."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("data", help=f"the --out folder of cogil experiment {experiment}")
    parser.add_argument("--out", default="out/figures", help="folder for the image")
    args = parser.parse_args()
    print(draw(args.data, args.out))
