"""The stored notebooks: what nbval and the book build rely on, checked without executing them."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parent.parent / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))


def _code_cells(path: Path):
    return [c for c in json.loads(path.read_text())["cells"] if c["cell_type"] == "code"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_cell_relies_on_a_trailing_semicolon(path):
    """nbval does not honour IPython's trailing ';': such a cell's output differs under nbval."""
    for i, cell in enumerate(_code_cells(path)):
        last = "".join(cell["source"]).rstrip().splitlines()[-1] if cell["source"] else ""
        assert not last.rstrip().endswith(";"), f"{path.name}: code cell {i} ends with ';'"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_figure_cells_show_one_figure_and_nothing_else(path):
    """A figure cell's extra outputs would each get the figure's name (duplicate targets)."""
    for i, cell in enumerate(_code_cells(path)):
        if "figure" not in cell.get("metadata", {}).get("mystnb", {}):
            continue
        outputs = cell.get("outputs", [])
        images = [o for o in outputs if any(k.startswith("image/") for k in o.get("data", {}))]
        results = [o for o in outputs if o["output_type"] == "execute_result"]
        assert len(images) == 1, f"{path.name}: figure cell {i} has {len(images)} images"
        assert not results, f"{path.name}: figure cell {i} also displays a value"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_first_cell_says_how_to_run_the_notebook(path):
    first = "".join(json.loads(path.read_text())["cells"][0]["source"])
    assert "Running this notebook" in first and "make venv" in first


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_every_glue_key_is_glued_once(path):
    """The book build warns (and -W fails) on a key glued twice: the prose would read either."""
    seen = {}
    for i, cell in enumerate(_code_cells(path)):
        for output in cell.get("outputs", []):
            name = output.get("metadata", {}).get("scrapbook", {}).get("name")
            if name is not None:
                assert name not in seen, f"{path.name}: {name!r} glued in cells {seen[name]}, {i}"
                seen[name] = i
