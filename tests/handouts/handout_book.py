"""A small synthetic Jupyter Book for the handouts' tests, with two numbered parts and back matter.

Imported as ``handout_book`` (with the real book's helpers for the run tests).

Chapter 1 (``book/01_alpha.ipynb``) has a figure, a table in a markdown output, a
labelled equation, glued values and one exercise whose solution is gated as the
book's convention has it; chapter 2 (``book/02_beta.ipynb``, in the second
numbered part, so numbered 2 by multitoc numbering) cites and cross-references
chapter 1. The notebooks are "executed" by hand: execution counts and outputs
are written as nbclient would write them (myst-nb's glue outputs included).
"""

from __future__ import annotations

import base64
import functools
import os
import struct
import zlib
from pathlib import Path

import nbformat

from pendulab.handouts.coursework import BOOK_DIR

#: The real book the tests read and run: this checkout's, or ``$PENDULAB_BOOK_DIR`` (a copy of
#: the book's root, e.g. a snapshot taken while chapters are being edited).
REAL_BOOK = Path(os.environ.get("PENDULAB_BOOK_DIR") or BOOK_DIR)


def _png() -> str:
    """A valid 2x2 grey PNG, base64-encoded as notebooks store images."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", 2, 2, 8, 0, 0, 0, 0)  # 2x2, 8-bit greyscale
    pixels = zlib.compress(b"\x00\x80\x80" * 2)  # two rows: filter byte, two pixels
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", pixels)
    return base64.b64encode(png + chunk(b"IEND", b"")).decode()


#: A small PNG image.
PNG = _png()

TOC = """\
format: jb-book
root: book/intro
parts:
  - caption: First
    numbered: true
    chapters:
      - file: book/01_alpha
  - caption: Second
    numbered: true
    chapters:
      - file: book/02_beta
  - caption: Back matter
    chapters:
      - file: book/notes
"""

CONFIG = """\
bibtex_bibfiles:
  - book/references.bib
sphinx:
  config:
    numfig_format:
      figure: "Fig.\\u00a0%s"
      table: "Table\\u00a0%s"
"""

BIB = """\
@book{astrom2021,
  author = {{\\AA}str{\\"o}m, Karl Johan and Murray, Richard M.},
  title  = {Feedback Systems},
  year   = {2021}
}
@article{khalil2014,
  author = {Khalil, Roshdi and Al Horani, Mohammed and Yousef, Abdelrahman},
  title  = {A new definition},
  year   = {2014}
}
"""


def glue_output(name: str, value) -> dict:
    """The display_data that ``myst_nb.glue(name, value, display=False)`` leaves."""
    return nbformat.v4.new_output(
        "display_data",
        data={"application/papermill.record/text/plain": repr(value)},
        metadata={"scrapbook": {"mime_prefix": "application/papermill.record/", "name": name}},
    )


def executed(source: str, outputs=(), count: int = 1, **metadata) -> nbformat.NotebookNode:
    """A code cell as an executed notebook stores it."""
    cell = nbformat.v4.new_code_cell(source, metadata=metadata)
    cell.execution_count = count
    cell.outputs = list(outputs)
    return cell


def markdown(source: str) -> nbformat.NotebookNode:
    return nbformat.v4.new_markdown_cell(source)


def notebook(cells) -> nbformat.NotebookNode:
    kernel = {"name": "python3", "language": "python", "display_name": "Python 3"}
    return nbformat.v4.new_notebook(cells=list(cells), metadata={"kernelspec": kernel})


TABLE_OUTPUT = (
    ":::{table} Two numbers.\n:name: tbl-alpha-numbers\n:align: center\n\n"
    "| a | b |\n|---|---|\n| 1 | 2 |\n:::"
)


def alpha_cells() -> list:
    figure = {"figure": {"caption": "A dot, {glue:text}`gain:.1f` wide.", "name": "fig-alpha-dot"}}
    return [
        markdown("(ch-alpha)=\n# Alpha\n\nThe model {eq}`eq-alpha` [intro]."),
        executed(
            "from pendulab import display\ngain = 2.5",
            [glue_output("gain", 2.5), glue_output("text.pole", "−3.00")],
            1,
            tags=["remove-input"],
        ),
        markdown(
            "## Model\n\n```{math}\n:label: eq-alpha\n\ny = k x\n```\n\n"
            "Gain {glue:text}`gain:.2f`, pole {glue:text}`text.pole` rad/s "
            "({numref}`fig-alpha-dot`, {numref}`tbl-alpha-numbers`)."
        ),
        executed(
            "import matplotlib.pyplot as plt\nplt.plot([0, 1])",
            [nbformat.v4.new_output("display_data", data={"image/png": PNG, "text/plain": "F"})],
            2,
            mystnb=figure,
        ),
        executed(
            "display.table(...)",
            [
                nbformat.v4.new_output(
                    "execute_result",
                    data={"text/markdown": TABLE_OUTPUT, "text/plain": "a b"},
                    execution_count=3,
                )
            ],
            3,
        ),
        markdown("## Exercises"),
        markdown(
            "```{exercise}\n:label: ex-01-1\n\n**Double it.** Double `gain` and read "
            "{numref}`fig-alpha-dot` again.\n```"
        ),
        markdown("```{solution-start} ex-01-1\n:class: dropdown\n```"),
        executed(
            "doubled = 2 * gain\n### BEGIN SOLUTION\nex1_gain = doubled\n"
            'display.glue_values({"ex01.gain": ex1_gain})\n### END SOLUTION',
            [glue_output("ex01.gain", 5.0)],
            4,
        ),
        markdown(
            "<!-- BEGIN SOLUTION -->\nThe gain becomes {glue:text}`ex01.gain:.1f`.\n"
            "<!-- END SOLUTION -->"
        ),
        markdown("```{solution-end}\n```"),
        markdown("## Summary\n\nA gain of {glue:text}`gain:.1f`."),
    ]


def beta_cells() -> list:
    return [
        markdown(
            "(ch-beta)=\n# Beta\n\n```{admonition} Running this notebook\n:class: tip\n"
            "Clone it.\n```\n\nAfter {numref}`Chapter %s <ch-alpha>` and {cite:p}`astrom2021`; "
            "{cite:t}`khalil2014` define it ({eq}`eq-alpha`, {numref}`tbl-alpha-numbers`)."
        ),
        executed("x = 1", [], 1),
        markdown("```{note}\nA note with $x$.\n```"),
    ]


def write_book(root: Path, alpha=None, beta=None) -> Path:
    """Write the synthetic book into ``root``; ``alpha``/``beta`` replace a chapter's cells."""
    (root / "book").mkdir(parents=True, exist_ok=True)
    (root / "_toc.yml").write_text(TOC)
    (root / "_config.yml").write_text(CONFIG)
    (root / "book" / "references.bib").write_text(BIB)
    (root / "book" / "notes.md").write_text("# Notes\n")
    (root / "book" / "intro.md").write_text("# Intro\n")
    nbformat.write(notebook(alpha or alpha_cells()), root / "book" / "01_alpha.ipynb")
    nbformat.write(notebook(beta or beta_cells()), root / "book" / "02_beta.ipynb")
    return root


@functools.cache
def real_book():
    """The real book, read once per test process (``coursework.read_book``)."""
    from pendulab.handouts.coursework import read_book

    return read_book(REAL_BOOK)


def real_chapters() -> list:
    """The real book's numbered notebook chapters, as the run tests are parametrized."""
    from pendulab.handouts.toc import read_chapters

    return [c for c in read_chapters(REAL_BOOK / "_toc.yml", REAL_BOOK) if c.number is not None]


def run_as_handed_out(nb, folder: Path) -> tuple[nbformat.NotebookNode, list]:
    """Execute ``nb`` as written to a file (a JSON round trip) in a fresh kernel, in ``folder``.

    Returns the executed notebook and its errors: ``(cell index, ename, evalue)``, in order.
    """
    from nbclient import NotebookClient

    nb = nbformat.reads(nbformat.writes(nb), as_version=4)
    kernel = nb.metadata.get("kernelspec", {}).get("name", "python3")
    client = NotebookClient(
        nb,
        timeout=600,
        kernel_name=kernel,
        allow_errors=True,
        resources={"metadata": {"path": str(folder)}},
    )
    client.execute()
    errors = [
        (index, output["ename"], output["evalue"])
        for index, cell in enumerate(nb.cells)
        if cell.cell_type == "code"
        for output in cell.outputs
        if output["output_type"] == "error"
    ]
    return nb, errors


def failures_outside_stubs(nb, errors) -> tuple[list[str], list[int]]:
    """The errors of an executed student notebook that are not a stub's, and the stub cells.

    A stub fails with its own ``NotImplementedError()``, which has no message;
    anything else, anywhere, is a failure of the handout.
    """
    from pendulab.handouts.solutions import CODE_STUB

    stubs = [i for i, c in enumerate(nb.cells) if c.cell_type == "code" and CODE_STUB in c.source]
    elsewhere = [
        f"cell {i}: {name}: {value}"
        for i, name, value in errors
        if i not in stubs or (name, value) != ("NotImplementedError", "")
    ]
    return elsewhere, stubs
