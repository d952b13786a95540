"""Signals against time: a recording and its models, in panels."""

from __future__ import annotations

import numpy as np

from .style import COLORS, LEGEND_OUTSIDE, figure

__all__ = [
    "plot_series",
    "plot_response_grid",
    "plot_step_detail",
]

_SERIES_STYLES = [
    {"color": COLORS["measured"], "lw": 2.6, "alpha": 0.55},
    {"color": COLORS["model"], "lw": 1.4},
    {"color": COLORS["report"], "lw": 1.3, "ls": "--"},
    {"color": COLORS["extra"], "lw": 1.3, "ls": "-."},
    {"color": COLORS["truth"], "lw": 1.3, "ls": ":"},
]

#: The style of a curve by the meaning of its colour (a key of :data:`COLORS`).
_STYLE_BY_MEANING = {
    "model": _SERIES_STYLES[1],
    "report": _SERIES_STYLES[2],
    "extra": _SERIES_STYLES[3],
    "truth": _SERIES_STYLES[4],
    "other": {"color": COLORS["other"], "lw": 1.3, "ls": "--"},
}


def _styles(n: int, colors: list | None) -> list[dict]:
    """Styles of ``n`` series: the recording first, then by position or by ``colors``."""
    if colors is None:
        return [_SERIES_STYLES[i % len(_SERIES_STYLES)] for i in range(n)]
    unknown = [c for c in colors if c not in _STYLE_BY_MEANING]
    if unknown:
        raise ValueError(
            f"unknown colour {unknown[0]!r}; expected one of {list(_STYLE_BY_MEANING)}"
        )
    return [_SERIES_STYLES[0]] + [_STYLE_BY_MEANING[c] for c in colors][: n - 1]


def plot_series(
    ax,
    t,
    series: dict,
    *,
    ylabel: str = r"angle $\theta$ (°)",
    degrees: bool = True,
    xlim=None,
    legend: bool = True,
    colors: list | None = None,
):
    r"""Draw several signals against time; the first is styled as the measurement.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw on.
    t : array_like
        Time (s), shared by every series.
    series : dict
        ``label -> values`` (rad); drawn in order, first as the recording.
    ylabel : str, default r"angle $\theta$ (°)"
        Label of the vertical axis (mathtext, with its unit).
    degrees : bool, default True
        Convert radians to degrees for display.
    xlim : tuple of float, optional
        Time window ``(start, end)`` to show (s); the vertical range is fitted
        to the data inside it.
    legend : bool, default True
        Draw a legend on ``ax``, outside the axes to the right (never on the data).
    colors : list of str, optional
        Meaning of each series after the first, as keys of :data:`COLORS`
        (``"model"``, ``"report"``, ``"extra"``, ``"truth"``, ``"other"``);
        default by position (blue, red, teal, orange).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``, drawn on.
    """
    scale = 180.0 / np.pi if degrees else 1.0
    t = np.asarray(t, float)
    styles = _styles(len(series), colors)
    if len(styles) < len(series):
        raise ValueError(f"{len(series) - 1} series after the recording, {len(colors)} colours")
    for style, (label, values) in zip(styles, series.items(), strict=True):
        ax.plot(t, scale * np.asarray(values, float), label=label, **style)
    ax.set_xlabel(r"time $t$ (s)")
    ax.set_ylabel(ylabel)
    if xlim is not None:
        ax.set_xlim(*xlim)
        inside = (t >= xlim[0]) & (t <= xlim[1])
        values = np.concatenate([scale * np.asarray(v, float)[inside] for v in series.values()])
        if values.size:
            low, high = float(values.min()), float(values.max())
            margin = 0.08 * max(high - low, 1e-12)
            ax.set_ylim(low - margin, high + margin)
    if legend:
        ax.legend(**LEGEND_OUTSIDE)
    return ax


def plot_response_grid(
    panels: list,
    *,
    ncols: int = 2,
    ylabel: str = r"angle $\theta$ (°)",
    degrees: bool = True,
    height: float = 2.6,
    spaced: bool = False,
    recording_on_top: bool = False,
    colors: list | None = None,
):
    r"""A grid of :func:`plot_series` panels; returns the figure.

    Parameters
    ----------
    panels : list of dict
        Each with ``"title"``, ``"t"`` (s), ``"series"`` (rad) and optionally
        ``"xlim"`` (s), as for :func:`plot_series`.
    ncols : int, default 2
        Panels per row.
    ylabel : str or list of str, default r"angle $\theta$ (°)"
        Label of every vertical axis, or one per column.
    degrees : bool, default True
        Convert radians to degrees for display.
    height : float, default 2.6
        Height of one row of panels (inches).
    spaced, recording_on_top : bool, default False
        More room between rows (for titles); the first series (recording) over the others.
    colors : list of str, optional
        Meaning of the series after the recording, as for :func:`plot_series`.

    Returns
    -------
    matplotlib.figure.Figure
        The grid, with one legend below it.
    """
    nrows = int(np.ceil(len(panels) / ncols))
    fig, axes = figure(nrows, ncols, figsize=(7.0, height * nrows), squeeze=False)
    ylabels = [ylabel] * ncols if isinstance(ylabel, str) else list(ylabel)
    for i, (ax, panel) in enumerate(zip(axes.flat, panels, strict=False)):
        plot_series(
            ax,
            panel["t"],
            panel["series"],
            ylabel=ylabels[i % ncols],
            degrees=degrees,
            xlim=panel.get("xlim"),
            legend=False,
            colors=colors,
        )
        ax.set_title(panel["title"])
        if recording_on_top:
            ax.lines[0].set_zorder(3)
    if spaced:
        fig.get_layout_engine().set(h_pad=0.12, hspace=0.06)
    for ax in list(axes.flat)[len(panels) :]:
        ax.set_visible(False)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=len(labels))
    return fig


def plot_step_detail(
    t, series: dict, command, *, marks: dict, xlim, ylabel: str, command_label: str = "command $u$"
):
    r"""A step up close: signals, the held command on top, and marked instants.

    Parameters
    ----------
    t : array_like
        Time (s).
    series : dict
        ``label -> values`` (rad), drawn by :func:`plot_series`.
    command : array_like
        The command at ``t`` (rad), drawn held between samples.
    marks : dict
        ``label -> time`` (s), drawn as black vertical lines: solid, dotted, dashed.
    xlim : tuple of float
        Time window ``(start, end)`` (s).
    ylabel : str
        Label of the vertical axis (mathtext, with its unit).
    command_label : str, default "command $u$"
        Legend entry of the command.

    Returns
    -------
    matplotlib.figure.Figure
        The figure, in degrees; the vertical range holds the whole command.
    """
    fig, ax = figure()
    plot_series(ax, t, series, xlim=xlim, ylabel=ylabel, legend=False)
    degrees = np.rad2deg(np.asarray(command, float))
    # On top: before the step the command lies on the signals, at 0.
    style = {"color": COLORS["other"], "ls": "-.", "lw": 1.4, "zorder": 3}
    ax.step(t, degrees, where="post", label=command_label, **style)
    for (label, time), ls in zip(marks.items(), ["-", ":", "--"], strict=False):
        ax.axvline(time, color=COLORS["reference"], lw=0.8, ls=ls, label=label)
    low, high = ax.get_ylim()
    ax.set_ylim(min(low, 1.08 * degrees.min()), max(high, 1.08 * degrees.max()))
    ax.legend(**LEGEND_OUTSIDE)
    return fig
