"""The book's one figure style: colours with one meaning each, legends off the data."""

from __future__ import annotations

import os
import sys

import matplotlib as mpl
import matplotlib.pyplot as plt

__all__ = [
    "STYLE",
    "COLORS",
    "CURVE_COLORS",
    "LEGEND_OUTSIDE",
    "use_style",
    "figure",
    "CHECK_BOUNDS",
    "check_figure_bounds",
]

#: Environment variable: ``1`` (``make test`` sets it for nbval) refuses, in a notebook, a figure
#: whose content would be cut off by its canvas (:func:`check_figure_bounds`).
CHECK_BOUNDS = "PENDULAB_CHECK_FIGURE_BOUNDS"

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
    """Apply the book's matplotlib style, and draw notebook figures once (idempotent)."""
    mpl.rcParams.update(STYLE)
    _draw_inline_figures_once()


def _draw_inline_figures_once() -> None:
    """Stop pyplot from rendering every notebook figure a second time after each cell.

    Under IPython, pyplot registers a ``post_execute`` hook that redraws every stale figure,
    which GUI windows need. The inline backend (Jupyter, the book's execution, nbval) has no
    window: its own hook renders each figure into the cell's PNG and closes it. Agg's
    ``draw_idle`` draws synchronously, so pyplot's redraw is a full render that nobody sees,
    paid before the PNG's own. Outside IPython, or with another backend, nothing changes.
    """
    if "IPython" not in sys.modules:
        return
    from IPython import get_ipython

    if get_ipython() is None or "inline" not in mpl.get_backend():
        return
    plt.uninstall_repl_displayhook()
    _render_at_figure_size()


def _render_at_figure_size() -> None:
    """Render inline PNGs at the figure's own size, not cropped to a tight bounding box.

    The book's figures use constrained layout, which already fits every label, title and
    legend inside the figure; ``bbox_inches="tight"`` (the inline backend's default) measures
    that box by drawing the figure once more before drawing its PNG, about 85 ms a figure.
    The inline backend reads its configuration again when pyplot loads it, at the first
    figure, so the configuration is changed as well as the formatter.
    """
    from matplotlib_inline.backend_inline import InlineBackend, set_matplotlib_formats

    config = InlineBackend.instance()
    config.print_figure_kwargs = {**config.print_figure_kwargs, "bbox_inches": None}
    set_matplotlib_formats(*config.figure_formats)
    if os.environ.get(CHECK_BOUNDS) == "1":
        from IPython import get_ipython
        from matplotlib.figure import Figure

        formatter = get_ipython().display_formatter.formatters["image/png"]
        render = formatter.lookup_by_type(Figure)

        def checked(fig, render=render):
            check_figure_bounds(fig)
            return render(fig)

        formatter.for_type(Figure, checked)


def check_figure_bounds(fig, tolerance: float = 1.0) -> None:
    """Raise if anything drawn lies outside the figure's canvas (it would be cut off).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure, drawn here.
    tolerance : float, default 1.0
        Overflow allowed on each side (px).

    Raises
    ------
    ValueError
        Naming each side and by how many pixels the content overflows.
    """
    fig.canvas.draw()
    box = fig.get_tightbbox(fig.canvas.get_renderer()).transformed(fig.dpi_scale_trans)
    overflow = {
        "left": -box.x0,
        "bottom": -box.y0,
        "right": box.x1 - fig.bbox.width,
        "top": box.y1 - fig.bbox.height,
    }
    cut = [f"{pixels:.0f} px {side}" for side, pixels in overflow.items() if pixels > tolerance]
    if cut:
        raise ValueError(
            "figure content extends beyond its canvas (" + ", ".join(cut) + "): enlarge the "
            "figure, or fit the legend or titles inside it"
        )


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
    fig, axes = plt.subplots(nrows, ncols, **kwargs)
    # pyplot (re)installs its redraw hook when it loads the backend, at the first figure.
    _draw_inline_figures_once()
    return fig, axes
