"""Handouts run as handed out: each student notebook fails at its stubs, and only there.

A student runs the notebook from the top with the stubs in place: every cell
outside the solutions must run (the setup the exercises need sits outside the
markers), and every stub cell must stop with the stub's own
``NotImplementedError()`` (no message). A later cell that uses a variable
defined inside a solution fails with a ``NameError``: the first test shows that
this check sees it. A chapter without exercises yet has no stubs and must run
through.

One test per chapter of ``_toc.yml``, in its own file apart from the
instructor runs, so that ``pytest -n 2 --dist loadfile`` gives the two files
to the two workers (timings: see the instructor runs' file).
"""

from __future__ import annotations

import pytest
from handout_book import (
    executed,
    failures_outside_stubs,
    markdown,
    real_book,
    real_chapters,
    run_as_handed_out,
    write_book,
)

from pendulab.handouts.coursework import make_handout, read_book


def test_the_check_sees_a_cell_that_uses_a_solutions_variable(tmp_path):
    cells = [
        markdown("# Alpha"),
        executed("x = 1", [], 1),
        executed("y = x\n### BEGIN SOLUTION\nex1_z = 2 * y\n### END SOLUTION", [], 2),
        executed("print(ex1_z)", [], 3),  # breaks the convention: fails for the student
    ]
    book = read_book(write_book(tmp_path / "book", alpha=cells))
    nb, errors = run_as_handed_out(make_handout(book, book.chapters[0]).student, tmp_path)
    elsewhere, stubs = failures_outside_stubs(nb, errors)
    assert stubs == [3]  # the header cell comes first
    assert elsewhere == ["cell 4: NameError: name 'ex1_z' is not defined"]


@pytest.mark.parametrize("chapter", real_chapters(), ids=lambda c: c.name)
def test_the_student_notebook_fails_only_at_its_stubs(chapter, tmp_path):
    student = make_handout(real_book(), chapter).student
    nb, errors = run_as_handed_out(student, tmp_path)
    elsewhere, stubs = failures_outside_stubs(nb, errors)
    assert not elsewhere, f"{chapter.name} fails outside its stubs: {elsewhere}"
    assert [i for i, *_ in errors] == stubs, f"{chapter.name}: a stub did not raise"
