#!/usr/bin/env python3
"""Plots of one Tsuchi run directory: energies and momentum against time (series.csv) and the
particles coloured by mean stress at the first, middle and last field output (HDF5).
Usage: plot_run.py RUN_DIRECTORY   (writes energy.png and particles.png into it)"""
import os
import sys

import matplotlib
from tsuchi_plots import particle_snapshot, tsuchi

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(run):
    result = tsuchi.open(run)
    s = result.series
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(s["time"], s["kinetic_energy"], label="kinetic")
    ax.plot(s["time"], s["internal_energy"], label="strain (stress work)")
    ax.plot(s["time"], s["total_energy"], "k", label="total")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"energy [{s.units['total_energy']}]")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "energy.png"), dpi=120)

    n = len(result.times)
    picks = [0, n // 2, n - 1] if n >= 3 else list(range(n))
    fig, axes = plt.subplots(1, len(picks), figsize=(4.2 * len(picks), 4), squeeze=False)
    for ax, k in zip(axes[0], picks):
        particle_snapshot(fig, ax, result, k, "pressure", "pressure -tr(σ)/3 [Pa]", "coolwarm")
        ax.set_xlabel("x [m]")
    axes[0][0].set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "particles.png"), dpi=120)
    print(f"plot_run: wrote {run}/energy.png and {run}/particles.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
