"""Helpers shared by the plotting scripts."""
import csv


def read_csv(path):
    """A CSV file with a header row, as a dict of column name -> list of floats."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def finish(fig, ax, path, xlabel, ylabel, title=None, legend=True):
    """Label, grid and save one figure, then close it."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if legend:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    import matplotlib.pyplot as plt

    plt.close(fig)


def particle_snapshot(fig, ax, h5path, field, label, cmap, vmin=None, vmax=None):
    """Particles of one HDF5 field file, coloured by `field`; returns the time."""
    import h5py
    import numpy as np

    with h5py.File(h5path, "r") as h5:
        x = h5["position"][:]
        c = np.nan_to_num(h5[field][:])
        t = h5.attrs["time"]
    sc = ax.scatter(x[:, 0], x[:, 1], c=c, s=3, cmap=cmap, vmin=vmin, vmax=vmax)
    ax.set_aspect("equal")
    ax.set_title(f"t = {t:.3g} s", fontsize=9)
    fig.colorbar(sc, ax=ax, shrink=0.7, label=label)
    return t
