"""One figure style for the whole book, and the plots the chapters share.

Plot functions take numbers (arrays, models) and return the matplotlib
``Figure`` so that a notebook cell can assign it and show it once.
"""

from __future__ import annotations

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

__all__ = [
    "STYLE",
    "COLORS",
    "use_style",
    "figure",
    "plot_series",
    "plot_response_grid",
    "plot_noise_sensitivity",
    "plot_local_damping",
    "plot_bode",
    "plot_root_locus",
    "plot_xy",
]

#: Colours: measurement, our model, the report's model, extra.
COLORS = {
    "measured": "0.45",
    "model": "#1f6fb4",
    "report": "#d1495b",
    "extra": "#2a9d8f",
    "truth": "#e9a13b",
}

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
    """``plt.subplots`` in the book style; returns ``(fig, axes)``.

    Parameters
    ----------
    nrows, ncols : int, default 1
        Shape of the grid of axes.
    **kwargs
        Passed on to :func:`matplotlib.pyplot.subplots`; ``layout`` defaults
        to ``"constrained"``.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The new figure.
    axes : matplotlib.axes.Axes or numpy.ndarray of Axes
        Its axes, as :func:`matplotlib.pyplot.subplots` returns them.
    """
    use_style()
    kwargs.setdefault("layout", "constrained")
    return plt.subplots(nrows, ncols, **kwargs)


_SERIES_STYLES = [
    {"color": COLORS["measured"], "lw": 2.6, "alpha": 0.55},
    {"color": COLORS["model"], "lw": 1.4},
    {"color": COLORS["report"], "lw": 1.3, "ls": "--"},
    {"color": COLORS["extra"], "lw": 1.3, "ls": "-."},
    {"color": COLORS["truth"], "lw": 1.3, "ls": ":"},
]


def plot_series(
    ax,
    t,
    series: dict,
    *,
    ylabel: str = "angle (deg)",
    degrees: bool = True,
    xlim=None,
    legend: bool = True,
):
    """Draw several signals against time; the first is styled as the measurement.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw on.
    t : array_like
        Time (s), shared by every series.
    series : dict
        ``label -> values`` (rad); drawn in order, first as the recording.
    ylabel : str, default "angle (deg)"
        Label of the vertical axis.
    degrees : bool, default True
        Convert radians to degrees for display.
    xlim : tuple of float, optional
        Time window ``(start, end)`` to show (s); the vertical range is fitted
        to the data inside it.
    legend : bool, default True
        Draw a legend on ``ax``.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``, drawn on.
    """
    scale = 180.0 / np.pi if degrees else 1.0
    t = np.asarray(t, float)
    for i, (label, values) in enumerate(series.items()):
        ax.plot(
            t,
            scale * np.asarray(values, float),
            label=label,
            **_SERIES_STYLES[i % len(_SERIES_STYLES)],
        )
    ax.set_xlabel("time (s)")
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
        ax.legend(loc="best")
    return ax


def plot_response_grid(
    panels: list,
    *,
    ncols: int = 2,
    ylabel: str = "angle (deg)",
    degrees: bool = True,
    height: float = 2.6,
):
    """A grid of :func:`plot_series` panels; returns the figure.

    Parameters
    ----------
    panels : list of dict
        Each with ``"title"``, ``"t"`` (s), ``"series"`` (rad) and optionally
        ``"xlim"`` (s), as for :func:`plot_series`.
    ncols : int, default 2
        Panels per row.
    ylabel : str, default "angle (deg)"
        Label of every vertical axis.
    degrees : bool, default True
        Convert radians to degrees for display.
    height : float, default 2.6
        Height of one row of panels (inches).

    Returns
    -------
    matplotlib.figure.Figure
        The grid, with one legend below it.
    """
    nrows = int(np.ceil(len(panels) / ncols))
    fig, axes = figure(nrows, ncols, figsize=(7.0, height * nrows), squeeze=False)
    for ax, panel in zip(axes.flat, panels, strict=False):
        plot_series(
            ax,
            panel["t"],
            panel["series"],
            ylabel=ylabel,
            degrees=degrees,
            xlim=panel.get("xlim"),
            legend=False,
        )
        ax.set_title(panel["title"])
    for ax in list(axes.flat)[len(panels) :]:
        ax.set_visible(False)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=len(labels))
    return fig


def plot_noise_sensitivity(
    frame,
    truth: float | None = None,
    quantity: str = "natural_frequency",
    ylabel: str = "natural frequency (rad/s)",
):
    """Estimates against sensor-noise level, one line per estimator (median, min-max band).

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
    ylabel : str, default "natural frequency (rad/s)"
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
            ax.axhline(truth, color="0.3", ls=":", lw=1.0, label="noise-free value")
        ax.set_xlabel("sensor noise std (deg)")
        if sample_time is not None:
            ax.set_title(f"Ts = {sample_time * 1000:g} ms")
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
        (curves or {}).items(), [COLORS["truth"], "0.3"], strict=False
    ):
        ax.plot(np.rad2deg(np.asarray(x)), y, color=color, lw=1.6, label=label)
    ax.set_xscale("log")
    ax.set_xlabel("swing amplitude (deg)")
    ax.set_ylabel("damping ratio")
    fig.legend(loc="outside lower center", ncols=2)
    return fig


def plot_bode(
    frequencies, responses: dict, *, marks: dict | None = None, phase_wrap: bool = False
):
    """Magnitude (dB) and phase (deg) of several frequency responses; returns the figure.

    Parameters
    ----------
    frequencies : array_like
        Frequencies (rad/s).
    responses : dict
        ``label -> complex response`` at ``frequencies`` (e.g. from
        :func:`pendulab.delay.frequency_response`).
    marks : dict, optional
        ``label -> frequencies`` (rad/s) drawn as vertical dotted lines (e.g.
        crossovers).
    phase_wrap : bool, default False
        Wrap the phase into ``[-180, 180)`` degrees instead of unwrapping it.

    Returns
    -------
    matplotlib.figure.Figure
        Magnitude (dB) above phase (deg), sharing a logarithmic frequency
        axis.
    """
    w = np.asarray(frequencies, float)
    fig, (top, bottom) = figure(2, 1, figsize=(7.0, 5.2), sharex=True)
    styles = [COLORS["model"], COLORS["report"], COLORS["extra"], COLORS["truth"], "0.3"]
    for color, (label, response) in zip(styles, responses.items(), strict=False):
        response = np.asarray(response, complex)
        phase = np.rad2deg(np.unwrap(np.angle(response)))
        if phase_wrap:
            phase = (phase + 180.0) % 360.0 - 180.0
        top.semilogx(w, 20 * np.log10(np.abs(response)), color=color, label=label)
        bottom.semilogx(w, phase, color=color, label=label)
    top.axhline(0.0, color="0.3", lw=0.8)
    for (label, where), color in zip(
        (marks or {}).items(), ["0.35", COLORS["truth"], COLORS["extra"]], strict=False
    ):
        for i, frequency in enumerate(np.atleast_1d(where)):
            for ax in (top, bottom):
                ax.axvline(
                    frequency,
                    color=color,
                    ls=":",
                    lw=1.0,
                    label=label if (ax is top and i == 0) else None,
                )
    top.set_ylabel("magnitude (dB)")
    bottom.set_ylabel("phase (deg)")
    bottom.set_xlabel("frequency (rad/s)")
    top.legend(loc="best")
    return fig


def plot_root_locus(loci, poles, zeros, *, marked: dict | None = None, xlim=None, ylim=None):
    """Root locus branches, open-loop poles (x) and zeros (o).

    Parameters
    ----------
    loci : array_like
        Closed-loop poles along the locus (rad/s, complex), one column per
        branch, as from :func:`control.root_locus_map`.
    poles : array_like
        Open-loop poles (rad/s, complex).
    zeros : array_like
        Open-loop zeros (rad/s, complex).
    marked : dict, optional
        ``label -> closed-loop poles`` (rad/s, complex), drawn as filled dots.
    xlim, ylim : tuple of float, optional
        Ranges of the real and imaginary axes (1/s and rad/s).

    Returns
    -------
    matplotlib.figure.Figure
        The s-plane figure.
    """
    fig, ax = figure(figsize=(6.0, 4.6))
    loci = np.asarray(loci, complex)
    for branch in loci.T:
        ax.plot(branch.real, branch.imag, color=COLORS["model"], lw=1.2)
    ax.plot(
        np.real(poles),
        np.imag(poles),
        "x",
        color=COLORS["report"],
        ms=8,
        mew=1.6,
        label="open-loop poles",
    )
    ax.plot(
        np.real(zeros),
        np.imag(zeros),
        "o",
        mfc="none",
        color=COLORS["report"],
        ms=7,
        label="zeros",
    )
    for (label, where), color in zip(
        (marked or {}).items(), [COLORS["extra"], COLORS["truth"]], strict=False
    ):
        ax.plot(np.real(where), np.imag(where), "o", color=color, ms=6, label=label)
    ax.axvline(0.0, color="0.3", lw=0.8)
    ax.axhline(0.0, color="0.3", lw=0.8)
    if xlim:
        ax.set_xlim(*xlim)
    if ylim:
        ax.set_ylim(*ylim)
    ax.set_xlabel("real part (1/s)")
    ax.set_ylabel("imaginary part (rad/s)")
    ax.legend(loc="best")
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
):
    """Several curves against a shared ``x``, with optional labelled reference lines.

    Parameters
    ----------
    x : array_like
        Shared abscissa (any unit).
    series : dict
        ``label -> y values`` at ``x`` (any unit).
    xlabel, ylabel : str
        Labels of the axes, with their units.
    logx, logy : bool, default False
        Logarithmic horizontal or vertical axis.
    hlines : dict, optional
        ``label -> y value`` drawn as dashed horizontal lines.
    vlines : dict, optional
        ``label -> x value`` drawn as dotted vertical lines.
    markers : bool, default False
        Mark each point as well as joining them.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig, ax = figure()
    styles = [COLORS["model"], COLORS["report"], COLORS["extra"], COLORS["truth"], "0.3"]
    for color, (label, y) in zip(styles, series.items(), strict=False):
        ax.plot(x, y, "o-" if markers else "-", ms=3, color=color, label=label)
    for (label, value), color in zip(
        (hlines or {}).items(), ["0.3", COLORS["truth"]], strict=False
    ):
        ax.axhline(value, color=color, ls="--", lw=1.0, label=label)
    for (label, value), color in zip(
        (vlines or {}).items(), ["0.3", COLORS["truth"]], strict=False
    ):
        ax.axvline(value, color=color, ls=":", lw=1.0, label=label)
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(loc="best")
    return fig
