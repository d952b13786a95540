"""Notebook figures are rendered once per display, not once more by pyplot's REPL hook.

The check runs a real kernel (as ``make book`` and nbval do) and counts
:meth:`matplotlib.figure.Figure.draw` calls. Measured with matplotlib 3.11 and
matplotlib-inline 0.2: a figure from ``plt.subplots`` is drawn three times after its cell
(pyplot's redraw, the tight-bounding-box pass and the PNG), one from
:func:`pendulab.plotting.figure` twice (constrained layout's dry run and the PNG). The latter's
PNG is the figure at its own size, not cropped to a tight box, whose measurement cost about
85 ms a figure (chapter 7: 6.8 -> 6.2 s for 7 figures).
"""

from __future__ import annotations

import base64

import nbformat
import pytest
from nbclient import NotebookClient

COUNT_DRAWS = """\
import matplotlib.figure
draws = []
_draw = matplotlib.figure.Figure.draw
def _counting(self, renderer):
    draws.append(self)
    return _draw(self, renderer)
matplotlib.figure.Figure.draw = _counting
import matplotlib.pyplot as plt
from pendulab import plotting
"""


def _draws_per_figure(make_figure: str) -> tuple[int, dict]:
    """Draw calls of one figure made by ``make_figure`` in a fresh kernel, and its outputs."""
    cells = [COUNT_DRAWS, f"fig, ax = {make_figure}\nax.plot([0, 1], [1, 0])", "print(len(draws))"]
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    NotebookClient(notebook, timeout=120, kernel_name="python3").execute()
    shown = {
        kind: v
        for output in notebook.cells[1].outputs
        for kind, v in output.get("data", {}).items()
    }
    return int(notebook.cells[2].outputs[0]["text"]), shown


def _png_size(encoded: str) -> tuple[int, int]:
    """Width and height (px) from a base64 PNG's header."""
    header = base64.b64decode(encoded)[16:24]
    return int.from_bytes(header[:4], "big"), int.from_bytes(header[4:], "big")


@pytest.mark.parametrize(
    ("make_figure", "expected"), [("plt.subplots()", 3), ("plotting.figure()", 2)]
)
def test_book_figures_are_drawn_once_per_display(make_figure, expected, monkeypatch):
    # As the book renders them: without make test's bounds check, which draws once more.
    monkeypatch.delenv("PENDULAB_CHECK_FIGURE_BOUNDS", raising=False)
    draws, shown = _draws_per_figure(make_figure)
    assert draws == expected
    assert "image/png" in shown
    if make_figure.startswith("plotting"):
        # The book's 7 x 3.6 in at 150 dpi, uncropped.
        assert _png_size(shown["image/png"]) == (1050, 540)


def test_check_figure_bounds_names_the_side_that_would_be_cut():
    import matplotlib

    matplotlib.use("Agg")
    from pendulab import plotting

    fig, ax = plotting.figure()
    ax.plot([0, 1], [1, 0])
    plotting.check_figure_bounds(fig)  # constrained layout fits it
    fig.text(0.98, 0.5, "a label that runs off the right edge")
    with pytest.raises(ValueError, match=r"px right\): enlarge"):
        plotting.check_figure_bounds(fig)
    matplotlib.pyplot.close(fig)


def test_make_test_refuses_a_cut_off_notebook_figure(monkeypatch):
    # With PENDULAB_CHECK_FIGURE_BOUNDS=1 (make test's nbval) the cell shows the error, which
    # nbval reports; without it, the figure is rendered as it is.
    cells = [
        "from pendulab import plotting\nfig, ax = plotting.figure()\n"
        "_ = fig.text(0.98, 0.5, 'a label that runs off the right edge')"
    ]
    for check, expected in (("1", "beyond its canvas"), ("0", None)):
        monkeypatch.setenv("PENDULAB_CHECK_FIGURE_BOUNDS", check)
        notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
        NotebookClient(notebook, timeout=120, kernel_name="python3").execute()
        text = str(notebook.cells[0].outputs)
        if expected:
            assert expected in text
        else:
            assert "beyond its canvas" not in text and "image/png" in text
