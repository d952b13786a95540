"""Root loci with their poles, zeros, asymptotes and marked closed-loop poles."""

from __future__ import annotations

import numpy as np

from .style import COLORS, LEGEND_OUTSIDE, figure

__all__ = [
    "plot_root_locus",
]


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


def _draw_locus(
    ax, loci, poles, zeros, marked, *, labels: bool, size: float = 1.0, open_loop: str = "report"
):
    for branch in np.asarray(loci, complex).T:
        ax.plot(branch.real, branch.imag, color=COLORS["model"], lw=1.2)
    ax.plot(
        np.real(poles),
        np.imag(poles),
        "x",
        color=COLORS[open_loop],
        ms=8 * size,
        mew=1.6,
        label="open-loop poles" if labels else None,
    )
    ax.plot(
        np.real(zeros),
        np.imag(zeros),
        "o",
        mfc="none",
        color=COLORS[open_loop],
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
    open_loop: str = "report",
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
    open_loop : str, default "report"
        Colour (a key of :data:`~pendulab.plotting.COLORS`) of the open-loop
        poles and zeros: ``"report"`` when the plant is the document's model,
        ``"reference"`` (black) when red is kept for the document's own points.

    Returns
    -------
    matplotlib.figure.Figure
        The s-plane figure.
    """
    fig, ax = figure(figsize=(7.0, 4.6))
    if open_loop not in COLORS:
        raise ValueError(f"unknown colour {open_loop!r}; expected one of {list(COLORS)}")
    _draw_locus(ax, loci, poles, zeros, marked, labels=True, open_loop=open_loop)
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
        _draw_locus(zoom, loci, poles, zeros, marked, labels=False, size=0.8, open_loop=open_loop)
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
