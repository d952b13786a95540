"""Solution regions, nbgrader's way: find them, check them, and replace them by stubs.

The markers and the stubs are nbgrader's (``nbgrader/preprocessors/clearsolutions.py``
in nbgrader 0.9.6, read for this module): a line containing ``BEGIN SOLUTION``
(a substring match, so ``### BEGIN SOLUTION`` in code and ``<!-- BEGIN SOLUTION -->``
in markdown both work) starts a region, a line containing ``END SOLUTION`` ends it,
and the region with its two marker lines becomes the stub, indented like the
``BEGIN`` line: ``# YOUR CODE HERE`` and ``raise NotImplementedError()`` in a code
cell, ``YOUR ANSWER HERE`` in a markdown cell. A cell that nbgrader's own toolbar
marked as a solution cell (``metadata.nbgrader.solution``) without markers becomes
the stub as a whole, as in nbgrader.

Two differences, both stricter: nbgrader ignores an ``END SOLUTION`` that no
``BEGIN`` opened, and says "no end solution statement found" without naming the
cell; here every unbalanced marker is a :class:`ValueError` naming the notebook
and the cell. And nbgrader's check that solution regions sit in cells its toolbar
marked (``enforce_metadata``) is left out: the book's cells carry no nbgrader
metadata (see :mod:`pendulab.handouts` for how to run nbgrader on them).
"""

from __future__ import annotations

import re
from pathlib import Path

from nbconvert.preprocessors import Preprocessor
from traitlets import Dict, Unicode

__all__ = [
    "BEGIN_SOLUTION",
    "END_SOLUTION",
    "CODE_STUB",
    "TEXT_STUB",
    "ClearSolutions",
    "clear_solution_regions",
    "has_solution",
]

#: nbgrader's default delimiters (``ClearSolutions.begin_solution_delimeter``, ``...end...``).
BEGIN_SOLUTION = "BEGIN SOLUTION"
END_SOLUTION = "END SOLUTION"

#: nbgrader's stub for a Python code solution (``ClearSolutions.code_stub["python"]``).
CODE_STUB = "# YOUR CODE HERE\nraise NotImplementedError()"

#: nbgrader's stub for a written solution (``ClearSolutions.text_stub``).
TEXT_STUB = "YOUR ANSWER HERE"


def _where(resources: dict | None) -> str:
    """The notebook a preprocessor works on, for error messages: ``path/name.ipynb``."""
    meta = (resources or {}).get("metadata", {})
    name = meta.get("name")
    if not name:
        return "notebook"
    return str(Path(meta.get("path") or "") / f"{name}.ipynb")


def clear_solution_regions(
    source: str,
    stub: str,
    *,
    begin: str = BEGIN_SOLUTION,
    end: str = END_SOLUTION,
    where: str = "cell",
) -> tuple[str, bool]:
    """Replace every solution region of a cell's source by ``stub``, as nbgrader does.

    Parameters
    ----------
    source : str
        The cell's source.
    stub : str
        What replaces each region (its lines get the ``BEGIN`` line's indentation).
    begin, end : str
        The delimiters, matched as substrings of a line.
    where : str
        Names the cell in error messages, e.g. ``"book/02_servo.ipynb: cell 31"``.

    Returns
    -------
    source : str
        The source without its solutions.
    replaced : bool
        Whether there was a region.

    Raises
    ------
    ValueError
        On a ``BEGIN`` inside a region, an ``END`` outside one, or a region that
        is not closed.
    """
    kept: list[str] = []
    inside = False
    replaced = False
    for number, line in enumerate(source.split("\n"), start=1):
        if begin in line:
            if inside:
                raise ValueError(f"{where}: line {number}: {begin} inside a solution region")
            inside = replaced = True
            indent = re.match(r"\s*", line).group(0)
            kept.extend(indent + stub_line for stub_line in stub.split("\n"))
        elif end in line:
            if not inside:
                raise ValueError(f"{where}: line {number}: {end} without {begin}")
            inside = False
        elif not inside:
            kept.append(line)
    if inside:
        raise ValueError(f"{where}: {begin} without {end}")
    return "\n".join(kept), replaced


def has_solution(cell: dict) -> bool:
    """Whether a cell holds a solution: a ``BEGIN SOLUTION`` line, or nbgrader's metadata.

    Parameters
    ----------
    cell : dict
        A notebook cell (``nbformat.NotebookNode``).

    Returns
    -------
    bool
        True for a cell that :class:`ClearSolutions` changes.
    """
    if cell.get("cell_type") not in ("code", "markdown"):
        return False
    nbgrader = cell.get("metadata", {}).get("nbgrader", {})
    return BEGIN_SOLUTION in cell.get("source", "") or bool(nbgrader.get("solution"))


class ClearSolutions(Preprocessor):
    """nbgrader's ``ClearSolutions``: solution regions become stubs, their outputs go.

    The trait names are nbgrader's (``code_stub``, ``text_stub``,
    ``begin_solution_delimeter``, ``end_solution_delimeter``), so an nbgrader
    configuration of them applies unchanged. The indices of the cells it
    changed are added to ``resources["solution_cells"]``. A code cell whose
    solution was removed also loses its outputs, which would show the solution.

    Parameters
    ----------
    **kw
        Trait values, as for any nbconvert preprocessor.
    """

    code_stub = Dict(
        {"python": CODE_STUB}, help="The code that replaces a solution, by kernel language"
    ).tag(config=True)
    text_stub = Unicode(TEXT_STUB, help="The text that replaces a written solution").tag(
        config=True
    )
    begin_solution_delimeter = Unicode(
        BEGIN_SOLUTION, help="The delimiter that begins a solution"
    ).tag(config=True)
    end_solution_delimeter = Unicode(END_SOLUTION, help="The delimiter that ends a solution").tag(
        config=True
    )

    def preprocess(self, nb, resources: dict) -> tuple:
        """Clear the solutions of every cell of ``nb`` (in place).

        Parameters
        ----------
        nb : nbformat.NotebookNode
            The notebook.
        resources : dict
            nbconvert's resources; ``resources["metadata"]`` (``name``,
            ``path``) names the notebook in error messages.

        Returns
        -------
        nb : nbformat.NotebookNode
            The notebook with stubs.
        resources : dict
            With ``"solution_cells"``, the indices of the changed cells, and
            ``"language"``, the kernel's.

        Raises
        ------
        ValueError
            If the kernel's language has no stub, or a cell's markers are unbalanced.
        """
        language = nb.metadata.get("kernelspec", {}).get("language", "python")
        if language not in self.code_stub:
            raise ValueError(f"{_where(resources)}: no code stub for kernel language {language!r}")
        resources["language"] = language
        resources.setdefault("solution_cells", [])
        return super().preprocess(nb, resources)

    def preprocess_cell(self, cell, resources: dict, index: int) -> tuple:
        """Replace one cell's solution regions by the stub (the whole cell if nbgrader marked it).

        Parameters
        ----------
        cell : nbformat.NotebookNode
            The cell, changed in place.
        resources : dict
            nbconvert's resources (see :meth:`preprocess`).
        index : int
            The cell's index in the notebook.

        Returns
        -------
        cell : nbformat.NotebookNode
            The cell.
        resources : dict
            The resources, with ``index`` added to ``"solution_cells"`` if it changed.

        Raises
        ------
        ValueError
            If the cell's markers are unbalanced.
        """
        if cell.cell_type not in ("code", "markdown"):
            return cell, resources
        language = resources.get("language", "python")
        stub = self.code_stub[language] if cell.cell_type == "code" else self.text_stub
        source, replaced = clear_solution_regions(
            cell.source,
            stub,
            begin=self.begin_solution_delimeter,
            end=self.end_solution_delimeter,
            where=f"{_where(resources)}: cell {index}",
        )
        marked = bool(cell.metadata.get("nbgrader", {}).get("solution"))
        if not replaced and marked:
            source, replaced = stub, True
        if replaced:
            cell.source = source
            if cell.cell_type == "code":
                cell.outputs = []
                cell.execution_count = None
            resources.setdefault("solution_cells", []).append(index)
        return cell, resources
