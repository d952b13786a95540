"""The friction-law diagnostic: equivalent damping per half cycle against amplitude."""

from __future__ import annotations

import numpy as np

from .style import COLORS, figure

__all__ = ["plot_friction_laws"]

#: Colour and dash of each law's curve.
_LAWS = {
    "viscous": (COLORS["model"], "-"),
    "quadratic": (COLORS["extra"], "--"),
    "coulomb": (COLORS["other"], ":"),
}


def plot_friction_laws(panels: dict, chosen: dict | None = None):
    r"""One panel per recording: the half cycles' equivalent damping ratio and each law's fit.

    Viscous friction gives a flat equivalent damping ratio, dry (Coulomb) friction one that
    falls with amplitude and air drag one that rises.

    Parameters
    ----------
    panels : dict
        Panel title to the output of
        :func:`pendulab.identification.friction_law.friction_law_figure_data`: a
        ``"half_cycles"`` DataFrame (``amplitude`` in rad, ``equivalent_damping_ratio``)
        and a ``"laws"`` DataFrame (``amplitude`` in rad and one column per law).
    chosen : dict, optional
        Panel title to the law the diagnostic chose (drawn thicker and marked "chosen").

    Returns
    -------
    matplotlib.figure.Figure
        The figure; amplitudes are shown in degrees.
    """
    chosen = chosen or {}
    fig, axes = figure(1, len(panels), figsize=(7.0, 3.4), squeeze=False)
    for ax, (title, data) in zip(axes.flat, panels.items(), strict=True):
        points = data["half_cycles"]
        ax.plot(
            np.rad2deg(points["amplitude"]),
            points["equivalent_damping_ratio"],
            "o",
            ms=3,
            color=COLORS["measured"],
            label="recording, half cycle by half cycle",
        )
        curves = data["laws"]
        for law, (color, dash) in _LAWS.items():
            picked = chosen.get(title) == law
            ax.plot(
                np.rad2deg(curves["amplitude"]),
                curves[law],
                dash,
                color=color,
                lw=2.4 if picked else 1.2,
                label=f"{law} law, fitted",
            )
        ax.set_title(title + (f"\nchosen: {chosen[title]}" if title in chosen else ""), fontsize=9)
        ax.set_xlabel(r"amplitude $A$ (°)")
    axes.flat[0].set_ylabel(r"equivalent damping ratio $\zeta_{eq}$")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2)
    return fig
