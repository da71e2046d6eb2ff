"""Helpers shared by the plotting scripts."""
import csv


def read_csv(path):
    """A CSV file with a header row, as a dict of column name -> list of floats."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}
