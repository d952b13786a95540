"""Handouts run as handed out: each instructor notebook runs through without an error.

The instructor notebook is the chapter with its solutions, the book's stored
outputs and a header; executed again in a fresh kernel, no cell may fail. One
test per chapter of ``_toc.yml``, in a file of its own (see the student runs).
Its code cells are the book's, which nbval also runs
(``test_the_instructor_notebooks_code_is_the_books``).

Measured, both files with ``-n 2 --dist loadfile`` on the ten chapters (each with
exercises): 148 s of CPU (137 s user, 11 s system, kernels included) for the 21
tests, about 7 s per chapter and run, of which 1.9 s start a kernel and import
pendulab, control and matplotlib; one file per worker, 210 s of wall time on a
machine loaded by other work (load average 6 on 2 cores), so about 75 s each on
an idle one.
"""

from __future__ import annotations

import nbformat
import pytest
from handout_book import markdown, real_book, real_chapters, run_as_handed_out, write_book
from helpers import one_line

from pendulab.handouts.coursework import make_handout, read_book


def _never_run(code: str) -> list:
    cell = nbformat.v4.new_code_cell(code)  # execution_count None: never run
    return [markdown("# Alpha"), cell]


def test_execute_runs_a_chapter_never_run(tmp_path):
    book = read_book(write_book(tmp_path / "book", alpha=_never_run("print(6 * 7)")))
    instructor = make_handout(book, book.chapters[0], execute=True).instructor
    assert instructor.cells[-1].outputs[0]["text"] == "42\n"
    assert "executed with pendulab" in instructor.cells[0].source


def test_execute_reports_a_failing_chapter_in_one_line(tmp_path):
    book = read_book(write_book(tmp_path / "book", alpha=_never_run("1 / 0")))
    with pytest.raises(ValueError) as error:
        make_handout(book, book.chapters[0], execute=True)
    assert one_line(str(error.value))
    assert str(error.value).endswith(
        "01_alpha.ipynb: the chapter fails when run (ZeroDivisionError: division by zero)"
    )


@pytest.mark.parametrize("chapter", real_chapters(), ids=lambda c: c.name)
def test_the_instructor_notebook_runs_through(chapter, tmp_path):
    instructor = make_handout(real_book(), chapter).instructor
    _, errors = run_as_handed_out(instructor, tmp_path)
    assert not errors, f"{chapter.name} fails: {[f'cell {i}: {n}: {v}' for i, n, v in errors]}"
