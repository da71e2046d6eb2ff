"""Helpers shared by the plotting scripts, and the `tsuchi` package they read results with:
`from tsuchi_plots import tsuchi` imports it from the source tree's share/python when the
script runs from the source tree, and as installed (`cmake --install`) otherwise."""
import os
import sys

_SOURCE_TREE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python")
if os.path.isfile(os.path.join(_SOURCE_TREE, "tsuchi", "__init__.py")):
    sys.path.insert(0, os.path.normpath(_SOURCE_TREE))
import tsuchi  # noqa: E402

__all__ = ["tsuchi", "finish", "particle_snapshot"]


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


def particle_snapshot(fig, ax, run, index, field, label, cmap, vmin=None, vmax=None):
    """The particles of field output `index` of `run` (a tsuchi.Run), coloured by `field`;
    returns the output's time."""
    import numpy as np

    x = run.field("position", index=index)
    c = np.nan_to_num(run.field(field, index=index))
    t = run.times[index]
    sc = ax.scatter(x[:, 0], x[:, 1], c=c, s=3, cmap=cmap, vmin=vmin, vmax=vmax)
    ax.set_aspect("equal")
    ax.set_title(f"t = {t:.3g} s", fontsize=9)
    fig.colorbar(sc, ax=ax, shrink=0.7, label=label)
    return t
