#!/usr/bin/env python3
"""The triaxial figures of a Japanese research report's section on the MPM simulation of direct
box shear, from `tsuchi element-test share/element_tests/report_triaxial.yaml`: the report's
figure 2.2.1-7, t = (σ1 − σ3)/2 against axial strain on a log axis (0.001-0.1), and figure
2.2.1-8, t at failure against s with the line t = s sin 33°, and the same failure points
against σ3 with t = σ3 sin φ / (1 − sin φ).
Usage: report_triaxial.py RESULT_DIRECTORY [FIGURE_DIRECTORY]"""
import math
import os
import sys

import matplotlib
from tsuchi_plots import tsuchi

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PHI = math.radians(33.0)



def main(results, figures):
    os.makedirs(figures, exist_ok=True)
    fig1, ax1 = plt.subplots(figsize=(6, 4.2))
    fails = []
    tests = tsuchi.open(results)
    for kpa in (10, 20, 30):
        d = tests[f"triaxial_{kpa}kPa"]
        ax1.semilogx(d["axial_strain"][1:], d["t"][1:] / 1e3, label=f"σ3 = {kpa} kPa")
        fails.append((kpa, d["s"][-1] / 1e3, d["t"][-1] / 1e3))
    ax1.set_xlim(1e-3, 1e-1)
    ax1.set_ylim(0, 40)
    ax1.set_xlabel("axial strain")
    ax1.set_ylabel("t = (σ1 − σ3)/2 [kN/m²]")
    ax1.set_title("triaxial compression, Drucker–Prager φ = 33° (fig. 2.2.1-7)")
    ax1.grid(alpha=0.3, which="both")
    ax1.legend()
    fig1.tight_layout()
    fig1.savefig(os.path.join(figures, "report_triaxial_stress_strain.png"), dpi=110)

    fig2, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))

    def envelope(ax, line, theory, label, x_of, xmax, ymax, xlabel, title):
        """The failure line against the simulated failures, one panel."""
        ax.plot(line, [theory(x) for x in line], "k-", label=label)
        ax.plot([x_of(f) for f in fails], [f[2] for f in fails], "ro", label="simulated failure")
        ax.set_xlim(0, xmax)
        ax.set_ylim(0, ymax)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("t at failure [kN/m²]")
        ax.set_title(title)

    envelope(a, [0, 80], lambda x: x * math.sin(PHI), "t = s sin 33°", lambda f: f[1], 80, 40,
             "s = (σ1 + σ3)/2 at failure [kN/m²]", "failure envelope in s–t (fig. 2.2.1-8)")
    envelope(b, [0, 40], lambda x: x * math.sin(PHI) / (1 - math.sin(PHI)),
             "t = σ3 sin φ / (1 − sin φ)", lambda f: f[0], 40, 50,
             "initial confining pressure σ3 [kN/m²]",
             "failure against confining pressure (fig. 2.2.1-8 axis)")
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend()
    fig2.tight_layout()
    fig2.savefig(os.path.join(figures, "report_triaxial_failure.png"), dpi=110)
    for kpa, s, t in fails:
        exact = kpa * math.sin(PHI) / (1 - math.sin(PHI))
        print(f"sigma3 = {kpa} kPa: t_f = {t:.3f} kPa, s_f = {s:.3f} kPa, "
              f"sigma3 sin(phi)/(1 - sin(phi)) = {exact:.3f} kPa")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else sys.argv[1])
