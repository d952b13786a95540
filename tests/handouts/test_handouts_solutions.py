"""The solution preprocessor against nbgrader 0.9.6's own output on the same cells.

The expected sources below were produced by nbgrader's ``ClearSolutions``
(``enforce_metadata=False``) in a throwaway environment with nbgrader 0.9.6
installed; on the book's chapters as of writing (60 solution cells in five
chapters) the two give identical sources, cell by cell.
"""

from __future__ import annotations

import nbformat
import pytest
from handout_book import executed, glue_output, markdown, notebook
from helpers import one_line

from pendulab.handouts.solutions import (
    CODE_STUB,
    TEXT_STUB,
    ClearSolutions,
    clear_solution_regions,
    has_solution,
)

NBGRADER_META = {"solution": True, "grade": False, "locked": False, "grade_id": "z"}

#: (cell, nbgrader 0.9.6's source for it)
CASES = [
    (
        nbformat.v4.new_code_cell(
            "import numpy as np\nx = 1\nif x:\n    ### BEGIN SOLUTION\n    y = x + 1\n"
            "    ### END SOLUTION\nprint(x)"
        ),
        "import numpy as np\nx = 1\nif x:\n    # YOUR CODE HERE\n    raise NotImplementedError()"
        "\nprint(x)",
    ),
    (
        nbformat.v4.new_markdown_cell(
            "Intro\n<!-- BEGIN SOLUTION -->\nThe answer is 42.\n<!-- END SOLUTION -->\nAfter"
        ),
        "Intro\nYOUR ANSWER HERE\nAfter",
    ),
    (
        nbformat.v4.new_code_cell(
            "a = 1\n### BEGIN SOLUTION\nb = 2\n### END SOLUTION\nc = 3\n  # BEGIN SOLUTION\n"
            "  d = 4\n  # END SOLUTION"
        ),
        "a = 1\n# YOUR CODE HERE\nraise NotImplementedError()\nc = 3\n  # YOUR CODE HERE\n"
        "  raise NotImplementedError()",
    ),
    (
        nbformat.v4.new_code_cell("z = 1", metadata={"nbgrader": NBGRADER_META}),
        "# YOUR CODE HERE\nraise NotImplementedError()",
    ),
    (
        nbformat.v4.new_markdown_cell(
            "  - item\n    <!-- BEGIN SOLUTION -->\n    hidden\n    <!-- END SOLUTION -->"
        ),
        "  - item\n    YOUR ANSWER HERE",
    ),
]


def _clear(cells, name="demo"):
    nb = notebook(cells)
    resources = {"metadata": {"name": name, "path": "book"}}
    ClearSolutions().preprocess(nb, resources)
    return nb, resources


def test_stubs_and_indentation_are_nbgraders():
    nb, resources = _clear([cell for cell, _ in CASES])
    assert [c.source for c in nb.cells] == [expected for _, expected in CASES]
    assert resources["solution_cells"] == [0, 1, 2, 3, 4]


def test_the_stubs_are_nbgraders_defaults():
    assert CODE_STUB == "# YOUR CODE HERE\nraise NotImplementedError()"
    assert TEXT_STUB == "YOUR ANSWER HERE"


def test_a_stubbed_cell_loses_its_outputs_and_the_others_keep_theirs():
    solution = executed("### BEGIN SOLUTION\nx = 2\n### END SOLUTION", [glue_output("x", 2)], 5)
    plain = executed("y = 1", [glue_output("y", 1)], 6)
    nb, resources = _clear([plain, solution, markdown("no solution here")])
    assert nb.cells[1].outputs == [] and nb.cells[1].execution_count is None
    assert len(nb.cells[0].outputs) == 1 and nb.cells[0].execution_count == 6
    assert nb.cells[2].source == "no solution here"
    assert resources["solution_cells"] == [1]


@pytest.mark.parametrize(
    ("source", "problem"),
    [
        ("x = 1\n### END SOLUTION", "line 2: END SOLUTION without BEGIN SOLUTION"),
        ("### BEGIN SOLUTION\nx = 1", "BEGIN SOLUTION without END SOLUTION"),
        (
            "### BEGIN SOLUTION\n### BEGIN SOLUTION\n### END SOLUTION",
            "line 2: BEGIN SOLUTION inside a solution region",
        ),
    ],
)
def test_unbalanced_markers_are_one_line_errors_naming_file_and_cell(source, problem):
    with pytest.raises(ValueError) as error:
        _clear([markdown("# Title"), executed(source)], name="05_control")
    message = str(error.value)
    assert one_line(message)
    assert message == f"book/05_control.ipynb: cell 1: {problem}"


def test_an_unbalanced_markdown_region_is_refused_too():
    with pytest.raises(ValueError, match=r"demo.ipynb: cell 0: line 2: END SOLUTION without"):
        _clear([markdown("text\n<!-- END SOLUTION -->")])


def test_nbgraders_trait_names_configure_the_stubs():
    nb = notebook([markdown("<!-- BEGIN SOLUTION -->\nx\n<!-- END SOLUTION -->")])
    ClearSolutions(text_stub="TODO").preprocess(nb, {})
    assert nb.cells[0].source == "TODO"


def test_a_kernel_language_without_a_stub_is_refused():
    nb = notebook([executed("1")])
    nb.metadata.kernelspec.language = "julia"
    with pytest.raises(ValueError, match="no code stub for kernel language 'julia'"):
        ClearSolutions().preprocess(nb, {})


def test_has_solution_sees_markers_and_nbgrader_metadata():
    assert has_solution(executed("a\n### BEGIN SOLUTION\nb\n### END SOLUTION"))
    assert has_solution(nbformat.v4.new_code_cell("z", metadata={"nbgrader": NBGRADER_META}))
    assert not has_solution(executed("solution = 1"))
    assert not has_solution(nbformat.v4.new_raw_cell("### BEGIN SOLUTION"))


def test_clear_solution_regions_leaves_a_cell_without_markers_alone():
    assert clear_solution_regions("a = 1\nb = 2", CODE_STUB) == ("a = 1\nb = 2", False)
