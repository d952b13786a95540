"""One figure style for the whole book, and the plots the chapters share.

Plot functions take numbers (arrays, models) and return the matplotlib
``Figure`` so that a notebook cell can assign it and show it once.
"""

from __future__ import annotations

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import FormatStrFormatter, LogLocator

__all__ = [
    "STYLE",
    "COLORS",
    "CURVE_COLORS",
    "LEGEND_OUTSIDE",
    "use_style",
    "figure",
    "plot_series",
    "plot_response_grid",
    "plot_noise_sensitivity",
    "plot_local_damping",
    "plot_bode",
    "plot_root_locus",
    "plot_xy",
    "plot_step_detail",
    "plot_parameter_sweep",
]

#: Colours, each with one meaning across the book. Grey is the recording and nothing else;
#: black is for reference lines (axes, 0 dB, marked frequencies); blue is our model, red the
#: report's, orange the synthetic truth, green and purple further curves.
COLORS = {
    "measured": "0.45",
    "model": "#1f6fb4",
    "report": "#d1495b",
    "extra": "#2a9d8f",
    "truth": "#e9a13b",
    "other": "#7b4ea3",
    "reference": "black",
}

#: Colours of curves that are not the recording, in the order they are used.
CURVE_COLORS = [
    COLORS["model"],
    COLORS["report"],
    COLORS["extra"],
    COLORS["truth"],
    COLORS["other"],
]

#: Where every legend goes: outside the axes, to the right of the data.
LEGEND_OUTSIDE = {"loc": "upper left", "bbox_to_anchor": (1.02, 1.0), "borderaxespad": 0.0}

STYLE = {
    "figure.figsize": (7.0, 3.6),
    # Sharp on high-resolution screens: a 7-inch figure is 1050 px wide, shown at the width of
    # the page's text column (about 800 px at 1400 px), so about 1.3 pixels per screen pixel.
    "figure.dpi": 150,
    "savefig.dpi": 200,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 9,
    "legend.frameon": False,
    "legend.loc": "upper left",
    "mathtext.fontset": "dejavusans",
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
    ylabel: str = r"angle $\theta$ (°)",
    degrees: bool = True,
    xlim=None,
    legend: bool = True,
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


def plot_bode(
    frequencies,
    responses: dict,
    *,
    marks: dict | None = None,
    phase_wrap: bool = False,
    phase_limits: tuple[float, float] | None = None,
    name: str = "G",
):
    """Magnitude (dB) and phase (deg) of several frequency responses; returns the figure.

    The first response is drawn solid, the next ones dashed, so that curves
    that coincide (a delay changes only the phase) stay visible.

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
    phase_limits : tuple of float, optional
        Range of the phase axis (deg), e.g. ``(-360, 200)``: a delay's phase
        falls without bound.
    name : str, default "G"
        The function's name in the axis labels, e.g. ``"L"``.

    Returns
    -------
    matplotlib.figure.Figure
        Magnitude (dB) above phase (deg), sharing a logarithmic frequency
        axis.
    """
    w = np.asarray(frequencies, float)
    fig, (top, bottom) = figure(2, 1, figsize=(7.0, 5.2), sharex=True)
    for i, (color, (label, response)) in enumerate(
        zip(CURVE_COLORS, responses.items(), strict=False)
    ):
        response = np.asarray(response, complex)
        phase = np.rad2deg(np.unwrap(np.angle(response)))
        if phase_wrap:
            phase = (phase + 180.0) % 360.0 - 180.0
        style = {"color": color, "label": label, "ls": "-" if i == 0 else "--"}
        top.semilogx(w, 20 * np.log10(np.abs(response)), **style)
        bottom.semilogx(w, phase, **style)
    top.axhline(0.0, color=COLORS["reference"], lw=0.8)
    for (label, where), color in zip(
        (marks or {}).items(),
        [COLORS["reference"], COLORS["truth"], COLORS["extra"]],
        strict=False,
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
    if phase_limits is not None:
        bottom.set_ylim(*phase_limits)
    top.set_ylabel(rf"magnitude $|{name}(j\omega)|$ (dB)")
    bottom.set_ylabel(rf"phase $\angle {name}(j\omega)$ (°)")
    bottom.set_xlabel(r"frequency $\omega$ (rad/s)")
    top.legend(**LEGEND_OUTSIDE)
    return fig


def _multiplicities(points, tolerance: float = 1e-6) -> list[tuple[complex, int]]:
    """Distinct points and how often each occurs (within ``tolerance``, relative)."""
    found: list[list] = []
    for p in np.atleast_1d(np.asarray(points, complex)):
        for entry in found:
            if abs(entry[0] - p) <= tolerance * max(1.0, abs(p)):
                entry[1] += 1
                break
        else:
            found.append([p, 1])
    return [(complex(p), n) for p, n in found]


_MULTIPLE = {2: "double", 3: "triple", 4: "quadruple"}


def _draw_locus(ax, loci, poles, zeros, marked, *, labels: bool, size: float = 1.0):
    for branch in np.asarray(loci, complex).T:
        ax.plot(branch.real, branch.imag, color=COLORS["model"], lw=1.2)
    ax.plot(
        np.real(poles),
        np.imag(poles),
        "x",
        color=COLORS["report"],
        ms=8 * size,
        mew=1.6,
        label="open-loop poles" if labels else None,
    )
    ax.plot(
        np.real(zeros),
        np.imag(zeros),
        "o",
        mfc="none",
        color=COLORS["report"],
        ms=7 * size,
        label="zeros" if labels else None,
    )
    for (label, where), color in zip(
        (marked or {}).items(), [COLORS["extra"], COLORS["truth"]], strict=False
    ):
        ax.plot(
            np.real(where),
            np.imag(where),
            "o",
            color=color,
            ms=6 * size,
            label=label if labels else None,
        )
    ax.axvline(0.0, color=COLORS["reference"], lw=0.8)
    ax.axhline(0.0, color=COLORS["reference"], lw=0.8)


def _annotate_multiple(ax, points, kind: str, xlim, ylim, fontsize: float) -> None:
    """Label repeated poles or zeros ("double pole") that lie inside the axes' ranges."""
    (x0, x1), (y0, y1) = xlim, ylim
    for p, n in _multiplicities(points):
        if n < 2 or not (x0 <= p.real <= x1 and y0 <= p.imag <= y1):
            continue
        offset = (0.06 * (x1 - x0), -0.12 * (y1 - y0))
        ax.annotate(
            f"{_MULTIPLE.get(n, f'{n}-fold')} {kind}",
            (p.real, p.imag),
            xytext=(p.real + offset[0], p.imag + offset[1]),
            fontsize=fontsize,
            arrowprops={"arrowstyle": "-", "lw": 0.6},
        )


def plot_root_locus(
    loci,
    poles,
    zeros,
    *,
    marked: dict | None = None,
    xlim=None,
    ylim=None,
    asymptotes: tuple[float, np.ndarray] | None = None,
    inset: tuple[tuple[float, float], tuple[float, float]] | None = None,
):
    """Root locus branches, open-loop poles (x) and zeros (o), with repeated ones labelled.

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
        Ranges of the real and imaginary axes (rad/s).
    asymptotes : tuple, optional
        ``(centroid, angles)`` of the branches that leave for infinity (rad/s,
        rad), e.g. from :func:`pendulab.simulation.root_locus_asymptotes`;
        drawn dashed.
    inset : tuple, optional
        ``(xlim, ylim)`` of a zoomed inset (rad/s), for branches too small to
        see at the main scale; drawn in the left part of the axes.

    Returns
    -------
    matplotlib.figure.Figure
        The s-plane figure.
    """
    fig, ax = figure(figsize=(7.0, 4.6))
    _draw_locus(ax, loci, poles, zeros, marked, labels=True)
    if xlim:
        ax.set_xlim(*xlim)
    if ylim:
        ax.set_ylim(*ylim)
    if asymptotes is not None:
        centroid, angles = asymptotes
        reach = 10 * max(np.ptp(ax.get_xlim()), np.ptp(ax.get_ylim()))
        for k, angle in enumerate(np.atleast_1d(angles)):
            ax.plot(
                [centroid, centroid + reach * np.cos(angle)],
                [0.0, reach * np.sin(angle)],
                color=COLORS["reference"],
                ls="--",
                lw=0.8,
                label="asymptotes" if k == 0 else None,
            )
        if xlim:
            ax.set_xlim(*xlim)
        if ylim:
            ax.set_ylim(*ylim)
    _annotate_multiple(ax, poles, "pole", ax.get_xlim(), ax.get_ylim(), 8)
    _annotate_multiple(ax, zeros, "zero", ax.get_xlim(), ax.get_ylim(), 8)
    if inset is not None:
        (ix0, ix1), (iy0, iy1) = inset
        zoom = ax.inset_axes([0.1, 0.05, 0.32, 0.9])
        _draw_locus(zoom, loci, poles, zeros, marked, labels=False, size=0.8)
        zoom.set_xlim(ix0, ix1)
        zoom.set_ylim(iy0, iy1)
        zoom.tick_params(labelsize=7)
        zoom.set_title("near the origin (rad/s)", fontsize=8)
        _annotate_multiple(zoom, poles, "pole", (ix0, ix1), (iy0, iy1), 7)
        _annotate_multiple(zoom, zeros, "zero", (ix0, ix1), (iy0, iy1), 7)
        ax.indicate_inset_zoom(zoom, edgecolor=COLORS["reference"], lw=0.6)
    ax.set_xlabel(r"real part $\sigma$ (rad/s)")
    ax.set_ylabel(r"imaginary part $\omega$ (rad/s)")
    ax.legend(**LEGEND_OUTSIDE)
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
        Labels of the axes, with their units (mathtext for symbols, e.g.
        ``r"gain $k_p$"``).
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
    for color, (label, y) in zip(CURVE_COLORS, series.items(), strict=False):
        ax.plot(x, y, "o-" if markers else "-", ms=3, color=color, label=label)
    # Reference lines: black first, then the other reference colours; never silently dropped.
    line_colors = [COLORS["reference"], COLORS["truth"], COLORS["other"]]
    for i, (label, value) in enumerate((hlines or {}).items()):
        ax.axhline(
            value, color=line_colors[i % 3], ls=("--", "-.", ":")[i // 3 % 3], lw=1.0, label=label
        )
    for i, (label, value) in enumerate((vlines or {}).items()):
        ax.axvline(
            value, color=line_colors[i % 3], ls=(":", "-.", "--")[i // 3 % 3], lw=1.0, label=label
        )
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(**LEGEND_OUTSIDE)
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
