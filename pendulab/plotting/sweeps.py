"""Curves against a parameter: sweeps, sensitivities and labelled points."""

from __future__ import annotations

import numpy as np
from matplotlib.ticker import FormatStrFormatter, LogLocator

from .style import COLORS, CURVE_COLORS, LEGEND_OUTSIDE, figure

__all__ = [
    "plot_noise_sensitivity",
    "plot_local_damping",
    "plot_xy",
    "plot_parameter_sweep",
]


def plot_noise_sensitivity(
    frame,
    truth: float | None = None,
    quantity: str = "natural_frequency",
    ylabel: str = r"natural frequency $\omega_n$ (rad/s)",
):
    r"""Estimates against sensor-noise level, one line per estimator (median, min-max band).

    Parameters
    ----------
    frame : pandas.DataFrame
        The output of :func:`pendulab.identification.noise_sensitivity`:
        columns ``estimator``, ``noise_std`` (rad) and ``quantity``,
        optionally with a ``sample_time`` column (s; one panel per sample
        time).
    truth : float, optional
        Noise-free value of ``quantity``, drawn as a dotted line (its unit).
    quantity : str, default "natural_frequency"
        Column of ``frame`` to plot.
    ylabel : str, default r"natural frequency $\omega_n$ (rad/s)"
        Label of the vertical axis.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; noise levels are shown in degrees.
    """
    groups = [(None, frame)] if "sample_time" not in frame else list(frame.groupby("sample_time"))
    fig, axes = figure(1, len(groups), figsize=(7.0, 3.6), sharey=True, squeeze=False)
    colors = [COLORS["report"], COLORS["extra"], COLORS["model"]]
    for ax, (sample_time, part) in zip(axes.flat, groups, strict=False):
        for color, (name, rows) in zip(
            colors, part.groupby("estimator", sort=False), strict=False
        ):
            stats = rows.groupby("noise_std")[quantity].agg(["median", "min", "max"])
            x = np.rad2deg(stats.index.to_numpy())
            ax.plot(x, stats["median"], "o-", color=color, label=name, ms=3)
            ax.fill_between(x, stats["min"], stats["max"], color=color, alpha=0.2, lw=0)
        if truth is not None:
            ax.axhline(truth, color=COLORS["reference"], ls=":", lw=1.0, label="noise-free value")
        ax.set_xlabel(r"sensor noise std $\sigma_n$ (°)")
        if sample_time is not None:
            ax.set_title(f"$T_s$ = {sample_time * 1000:g} ms")
    axes.flat[0].set_ylabel(ylabel)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2)
    return fig


def plot_local_damping(frame, lines: dict | None = None, curves: dict | None = None):
    """Damping ratio against swing amplitude, from :func:`pendulab.identification.local_damping`.

    Parameters
    ----------
    frame : pandas.DataFrame
        Columns ``amplitude`` (rad) and ``damping_ratio`` (dimensionless).
    lines : dict, optional
        ``label -> damping ratio`` (dimensionless), drawn as constant lines
        for comparison.
    curves : dict, optional
        ``label -> (amplitudes, damping ratios)`` (rad, dimensionless), drawn
        as curves.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; amplitudes are shown in degrees on a log scale.
    """
    fig, ax = figure(figsize=(7.0, 3.6))
    ax.plot(
        np.rad2deg(frame["amplitude"]),
        frame["damping_ratio"],
        "o",
        ms=3,
        color=COLORS["measured"],
        label="recording, peak to peak",
    )
    styles = [COLORS["model"], COLORS["report"], COLORS["extra"]]
    for color, (label, value) in zip(styles, (lines or {}).items(), strict=False):
        ax.axhline(value, color=color, ls="--", label=label)
    for (label, (x, y)), color in zip(
        (curves or {}).items(), [COLORS["truth"], COLORS["other"]], strict=False
    ):
        ax.plot(np.rad2deg(np.asarray(x)), y, color=color, lw=1.6, label=label)
    ax.set_xscale("log")
    ax.set_xlabel(r"swing amplitude $A$ (°)")
    ax.set_ylabel(r"damping ratio $\zeta$")
    fig.legend(loc="outside lower center", ncols=2)
    return fig


def plot_xy(
    x,
    series: dict,
    *,
    xlabel: str,
    ylabel: str,
    logx: bool = False,
    logy: bool = False,
    hlines: dict | None = None,
    vlines: dict | None = None,
    markers: bool = False,
    colors: list | None = None,
    spans: dict | None = None,
    ylim: tuple | None = None,
):
    """Several curves against a shared ``x``, with optional labelled reference lines.

    Parameters
    ----------
    x : array_like
        Shared abscissa (any unit).
    series : dict
        ``label -> y values`` at ``x`` (any unit).
    xlabel, ylabel : str
        Labels of the axes, with their units (mathtext for symbols, e.g.
        ``r"gain $k_p$"``).
    logx, logy : bool, default False
        Logarithmic horizontal or vertical axis.
    hlines : dict, optional
        ``label -> y value`` drawn as black horizontal lines (dashed, then
        dash-dotted, dotted, ...).
    vlines : dict, optional
        ``label -> x value`` drawn as black vertical lines (dotted, then solid, ...).
    markers : bool, default False
        Mark each point as well as joining them.
    colors : list of str, optional
        Keys of :data:`COLORS` for the curves, in order (default
        :data:`CURVE_COLORS`; e.g. leave out ``"report"`` when no curve is
        the document's).
    spans : dict, optional
        ``label -> (k, 2) array`` of ``x`` intervals shaded behind the curves,
        labelled once.
    ylim : tuple of float, optional
        Range of the vertical axis.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig, ax = figure()
    curve_colors = CURVE_COLORS if colors is None else [COLORS[c] for c in colors]
    for label, intervals in (spans or {}).items():
        for i, (start, end) in enumerate(np.reshape(intervals, (-1, 2))):
            ax.axvspan(start, end, color="#fbe3c8", zorder=0, lw=0, label=None if i else label)
    for color, (label, y) in zip(curve_colors, series.items(), strict=False):
        ax.plot(x, y, "o-" if markers else "-", ms=3, color=color, label=label)
    # Reference lines are black (orange is the synthetic truth's, purple a curve of ours): told
    # apart by their dash pattern, and never silently dropped.
    dashes = ["--", "-.", ":", "-"]
    for i, (label, value) in enumerate((hlines or {}).items()):
        style = dashes[i % len(dashes)]
        ax.axhline(value, color=COLORS["reference"], ls=style, lw=1.0, label=label)
    for i, (label, value) in enumerate((vlines or {}).items()):
        style = dashes[(i + 2) % len(dashes)]
        # Above the curves and thick enough to be seen on the edge of a shaded span.
        ax.axvline(value, color=COLORS["reference"], ls=style, lw=1.4, zorder=3, label=label)
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    if ylim is not None:
        ax.set_ylim(*ylim)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(**LEGEND_OUTSIDE)
    return fig


def plot_parameter_sweep(
    x, y, parameter, *, label: str, parameter_name: str, highlight=None, every=6, xticks=None, **kw
):
    r"""Points of a parameter sweep, every ``every``-th labelled with its parameter.

    Parameters
    ----------
    x, y : array_like
        Coordinates of the points (any unit); a point of non-finite ``x`` is not labelled.
    parameter : array_like
        The swept parameter at each point (any unit), written ``%.2g``.
    label, parameter_name : str
        Legend entry of the points; name of the parameter in the first label.
    highlight : dict, optional
        ``label -> (x, y)``, marked with a star in the report's colour.
    every : int, default 6
        Label every ``every``-th point.
    xticks : tuple of array_like, optional
        ``(major, minor)`` tick positions of the horizontal axis.
    **kw
        Passed on to :func:`plot_xy`; a ``logy`` axis is labelled at 1, 2, 5 × 10ⁿ.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = plot_xy(x, {label: y}, markers=True, **kw)
    ax = fig.axes[0]
    for name, point in (highlight or {}).items():
        ax.plot(*point, "*", ms=13, color=COLORS["report"], label=name)
    x, y, parameter = (np.asarray(v, float) for v in (x, y, parameter))
    shown = np.arange(0, len(x), every)
    for i, k in enumerate(shown[np.isfinite(x[shown])]):
        text = f"{parameter_name} = {parameter[k]:.2g}" if i == 0 else f"{parameter[k]:.2g}"
        ax.annotate(text, (x[k], y[k]), textcoords="offset points", xytext=(4, -10), fontsize=7)
    if xticks is not None:
        ax.set_xticks(xticks[1], minor=True)
        ax.set_xticks(xticks[0])
    if kw.get("logy"):
        ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
    ax.grid(True, which="major", lw=0.4, alpha=0.5)
    ax.legend(**LEGEND_OUTSIDE)
    return fig
