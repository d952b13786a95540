"""One figure style for the whole book, and the plots the chapters share.

Plot functions take numbers (arrays, models) and return the matplotlib
``Figure`` so that a notebook cell can assign it and show it once.
"""

from __future__ import annotations

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

__all__ = ["STYLE", "use_style", "figure", "plot_measured_vs_model", "COLORS"]

#: Colours: measurement, our model, the report's model, extra.
COLORS = {"measured": "0.45", "model": "#1f6fb4", "report": "#d1495b", "extra": "#2a9d8f", "truth": "#e9a13b"}

STYLE = {
    "figure.figsize": (7.0, 3.6),
    "figure.dpi": 110,
    "savefig.dpi": 110,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 9,
    "legend.frameon": False,
    "lines.linewidth": 1.4,
    "font.family": "DejaVu Sans",
    "svg.hashsalt": "pendulab",
}


def use_style() -> None:
    """Apply the book's matplotlib style (idempotent)."""
    mpl.rcParams.update(STYLE)


def figure(nrows: int = 1, ncols: int = 1, **kwargs):
    """``plt.subplots`` in the book style; returns ``(fig, axes)``."""
    use_style()
    kwargs.setdefault("layout", "constrained")
    return plt.subplots(nrows, ncols, **kwargs)


def plot_measured_vs_model(ax, t, measured, model=None, *, report=None, ylabel="angle (rad)",
                           measured_label="recording", model_label="our model",
                           report_label="report's model", degrees: bool = False):
    """Draw a recording with our model and, optionally, the report's model on ``ax``."""
    scale = 180.0 / np.pi if degrees else 1.0
    ax.plot(t, scale * np.asarray(measured), color=COLORS["measured"], lw=1.0, label=measured_label)
    if model is not None:
        ax.plot(t, scale * np.asarray(model), color=COLORS["model"], label=model_label)
    if report is not None:
        ax.plot(t, scale * np.asarray(report), color=COLORS["report"], ls="--", label=report_label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.legend(loc="best")
    return ax
