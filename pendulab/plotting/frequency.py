"""Bode diagrams (magnitude in dB and phase in degrees against frequency) and Nyquist plots."""

from __future__ import annotations

import numpy as np

from .style import COLORS, CURVE_COLORS, LEGEND_OUTSIDE, figure

__all__ = [
    "plot_bode",
    "plot_nyquist",
]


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


def plot_nyquist(responses: dict, *, name: str = "L", critical_point: bool = True):
    """Nyquist plots of several frequency responses, with their mirror images; returns the figure.

    Each response is drawn for ω ≥ 0 (solid, with an arrow in the direction
    of increasing ω) and its complex conjugate, the image of ω ≤ 0 (dotted,
    same colour).

    Parameters
    ----------
    responses : dict
        ``label -> complex response`` on increasing frequencies ω ≥ 0 (rad/s).
    name : str, default "L"
        The function's name in the axis labels.
    critical_point : bool, default True
        Mark −1 + 0j, the point that a loop gain's plot must not encircle.

    Returns
    -------
    matplotlib.figure.Figure
        Real part against imaginary part, on equal axes.
    """
    fig, ax = figure(figsize=(6.0, 5.0))
    for color, (label, response) in zip(CURVE_COLORS, responses.items(), strict=False):
        response = np.asarray(response, complex)
        if response.ndim != 1 or response.size < 2 or not np.all(np.isfinite(response)):
            raise ValueError(f"plot_nyquist: response {label!r} must be 1-D, finite, >= 2 points")
        ax.plot(response.real, response.imag, color=color, label=label)
        ax.plot(response.real, -response.imag, color=color, ls=":")
        k = response.size // 2
        ax.annotate(
            "",
            xy=(response.real[k + 1], response.imag[k + 1]),
            xytext=(response.real[k], response.imag[k]),
            arrowprops={"arrowstyle": "->", "color": color},
        )
    if critical_point:
        ax.plot([-1.0], [0.0], "+", color=COLORS["reference"], ms=10, mew=1.5, label="−1")
    ax.axhline(0.0, color=COLORS["reference"], lw=0.6)
    ax.axvline(0.0, color=COLORS["reference"], lw=0.6)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(rf"$\mathrm{{Re}}\,{name}(j\omega)$")
    ax.set_ylabel(rf"$\mathrm{{Im}}\,{name}(j\omega)$")
    ax.legend(**LEGEND_OUTSIDE)
    return fig
