"""The CSV tables `cogil experiment ID --out DIR` writes, read for the figures and their checks."""

import csv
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
