#!/usr/bin/env python3
"""Plots of `tsuchi element-test` results: for every test of a result directory, the
stress-strain curve (q and t against axial strain), the stress path in p-q and in s-t, and,
where they apply, the compression curve e-ln p (the tests of a law with a state variable named
void_ratio) and the volumetric against the axial strain (the triaxial-type tests). A test of
several stages is one curve over all of them. Compression-positive p, q, s, t as in the CSV.
Usage: plot_element_test.py RESULT_DIRECTORY"""
import os
import re
import sys

import matplotlib
import numpy as np
from tsuchi_plots import tsuchi

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def triaxial_type(table):
    """True for a test that shears a triaxial sample about its y axis: a path named triaxial
    in the sidecar's title, or sigma_xx = sigma_zz with no shear stress on every row and q
    not zero throughout (stress targets, oedometer); not a plain isotropic test."""
    paths = re.match(r"element test '[^']*' \(([^)]*)\)", table.title)
    if paths and "triaxial" in paths.group(1):
        return True
    level = max(float(np.max(np.abs(table[f"stress_{c}"]))) for c in ("xx", "yy", "zz"))
    if level == 0.0:
        return False
    tolerance = 1e-8 * level
    axisymmetric = np.all(np.abs(table["stress_xx"] - table["stress_zz"]) <= tolerance) and all(
        np.all(np.abs(table[f"stress_{c}"]) <= tolerance) for c in ("yz", "xz", "xy"))
    return bool(axisymmetric and np.max(table["q"]) > tolerance)


def main(directory):
    try:
        tests = tsuchi.open(directory)
    except (FileNotFoundError, ValueError) as e:
        sys.exit(f"plot_element_test: {e}")
    if not isinstance(tests, tsuchi.ElementTests):
        sys.exit(f"plot_element_test: {directory} holds a run, not element tests")
    compression = [n for n, d in tests.items() if "void_ratio" in d.names]
    triaxial = [n for n, d in tests.items() if triaxial_type(d)]
    panels = 3 + bool(compression) + bool(triaxial)
    rows, columns = (1, 3) if panels == 3 else (2, 3)
    fig, axes = plt.subplots(rows, columns, figsize=(15, 4.2 * rows), squeeze=False)
    axes = list(axes.flat)
    a1, a2, a3 = axes[:3]
    cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    colour = {name: cycle[k % len(cycle)] for k, name in enumerate(tests)}  # one per test
    for name, d in tests.items():
        a1.plot(d["axial_strain"], d["q"] / 1e3, label=name, color=colour[name])
        a2.plot(d["p"] / 1e3, d["q"] / 1e3, label=name, color=colour[name])
        a3.plot(d["s"] / 1e3, d["t"] / 1e3, label=name, color=colour[name])
    a1.set_xlabel("axial strain (compression positive)")
    a1.set_ylabel("q = √(3 J2) [kPa]")
    a2.set_xlabel("p = −tr σ / 3 [kPa]")
    a2.set_ylabel("q [kPa]")
    a3.set_xlabel("s = (σ1 + σ3)/2 [kPa]")
    a3.set_ylabel("t = (σ1 − σ3)/2 [kPa]")
    used = [a1, a2, a3]
    extra = iter(axes[3:])
    if compression:
        a = next(extra)
        for name in compression:
            d = tests[name]
            positive = d["p"] > 0  # ln p: the rows at a positive mean stress
            a.plot(d["p"][positive] / 1e3, d["void_ratio"][positive], label=name,
                   color=colour[name])
        a.set_xscale("log")
        a.set_xlabel("p [kPa] (log scale)")
        a.set_ylabel("void ratio e")
        used.append(a)
    if triaxial:
        a = next(extra)
        for name in triaxial:
            d = tests[name]
            a.plot(d["axial_strain"], d["volumetric_strain"], label=name, color=colour[name])
        a.set_xlabel("axial strain (compression positive)")
        a.set_ylabel("volumetric strain (compression positive)")
        used.append(a)
    for a in axes:
        if a not in used:
            a.set_visible(False)
    for a in used:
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
