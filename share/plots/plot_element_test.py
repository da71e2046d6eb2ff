#!/usr/bin/env python3
"""Plots of `tsuchi element-test` results: for every test of a result directory, the
stress-strain curve (q and t against axial strain), the stress path in p-q and in s-t.
Compression-positive p, q, s, t as in the CSV. Usage: plot_element_test.py RESULT_DIRECTORY"""
import os
import sys

import matplotlib
from tsuchi_plots import tsuchi

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(directory):
    try:
        tests = tsuchi.open(directory)
    except (FileNotFoundError, ValueError) as e:
        sys.exit(f"plot_element_test: {e}")
    if not isinstance(tests, tsuchi.ElementTests):
        sys.exit(f"plot_element_test: {directory} holds a run, not element tests")
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.2))
    for name, d in tests.items():
        a1.plot(d["axial_strain"], d["q"] / 1e3, label=name)
        a2.plot(d["p"] / 1e3, d["q"] / 1e3, label=name)
        a3.plot(d["s"] / 1e3, d["t"] / 1e3, label=name)
    a1.set_xlabel("axial strain (compression positive)")
    a1.set_ylabel("q = √(3 J2) [kPa]")
    a2.set_xlabel("p = −tr σ / 3 [kPa]")
    a2.set_ylabel("q [kPa]")
    a3.set_xlabel("s = (σ1 + σ3)/2 [kPa]")
    a3.set_ylabel("t = (σ1 − σ3)/2 [kPa]")
    for a in (a1, a2, a3):
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    out = os.path.join(directory, "element_tests.png")
    fig.savefig(out, dpi=110)
    print(f"plot_element_test: wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
