"""``write_handouts`` and the ``handouts`` command on the synthetic book (``handout_book``)."""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys

import nbformat
import pytest
from handout_book import alpha_cells, executed, real_book, write_book
from helpers import one_line

import pendulab
from pendulab.handouts import command
from pendulab.handouts.coursework import make_handout, read_book, write_handouts


def _sources(nb) -> str:
    return "\n".join(cell.source for cell in nb.cells)


def test_the_files_are_named_after_the_chapters(book, tmp_path):
    written = write_handouts(tmp_path / "out", book_dir=book, printable="html")
    names = [path.relative_to(tmp_path / "out").as_posix() for path in written]
    assert names == [
        "student/01_alpha.ipynb",
        "student/01_alpha.html",
        "instructor/01_alpha.ipynb",
        "student/02_beta.ipynb",
        "student/02_beta.html",
        "instructor/02_beta.ipynb",
    ]
    assert write_handouts(tmp_path / "two", [2, 2], book_dir=book, printable="html")[0].name == (
        "02_beta.ipynb"
    )


def test_the_student_notebook_has_stubs_a_header_and_no_outputs(book, tmp_path):
    write_handouts(tmp_path, [1], book_dir=book, printable="html")
    student = nbformat.read(tmp_path / "student" / "01_alpha.ipynb", as_version=4)
    nbformat.validate(student)
    header = student.cells[0].source
    assert header.startswith("# Chapter 1. Alpha: student handout")
    assert f"pendulab {pendulab.__version__}" in header
    assert "make venv" in header and "pip install" in header and "data/" in header
    text = _sources(student)
    assert "BEGIN SOLUTION" not in text and "ex1_gain" not in text
    assert "# YOUR CODE HERE\nraise NotImplementedError()" in text
    assert "YOUR ANSWER HERE" in text
    assert "doubled = 2 * gain" in text  # the setup line outside the markers stays
    assert all(not c.get("outputs") for c in student.cells if c.cell_type == "code")
    assert all(c.get("execution_count") is None for c in student.cells if c.cell_type == "code")
    assert "**Exercise\u00a01.1**" in text and "**Your solution to Exercise\u00a01.1**" in text
    assert not re.search(r"\{[\w:-]+\}`|```\{|:::\{|^\(\S+\)=$", text, re.M)  # no MyST left
    assert "A gain of 2.5." in text  # a value glued outside the solutions
    assert "5.0" not in text  # the solution's glued value


def test_the_instructor_notebook_is_complete_with_outputs(book, tmp_path):
    write_handouts(tmp_path, [1], book_dir=book, printable="html")
    instructor = nbformat.read(tmp_path / "instructor" / "01_alpha.ipynb", as_version=4)
    header = instructor.cells[0].source
    assert header.startswith("# Chapter 1. Alpha: instructor copy")
    assert "stored outputs" in header and "nbgrader" in header and "make venv" in header
    text = _sources(instructor)
    assert "### BEGIN SOLUTION" in text and "<!-- BEGIN SOLUTION -->" in text  # nbgrader's
    assert "The gain becomes 5.0." in text and "**Solution to Exercise\u00a01.1**" in text
    images = [o for c in instructor.cells for o in c.get("outputs", []) if "data" in o]
    assert any("image/png" in o["data"] for o in images)
    assert not any("scrapbook" in o.get("metadata", {}) for o in images)  # glue plumbing gone


def test_the_printable_notebook_keeps_the_outputs_of_cells_without_solutions(book):
    handout = make_handout(read_book(book), read_book(book).chapters[0])
    kinds = [o["output_type"] for c in handout.printable.cells for o in c.get("outputs", [])]
    assert "display_data" in kinds and "execute_result" in kinds
    code = [c for c in handout.printable.cells if c.cell_type == "code"]
    stub = next(c for c in code if "NotImplementedError" in c.source)
    assert stub.outputs == []


def test_the_books_note_on_running_it_gives_way_to_the_header(book):
    handout = make_handout(read_book(book), read_book(book).chapters[1])
    for nb in (handout.student, handout.instructor):
        assert "Running this notebook" not in _sources(nb)
        assert nb.cells[1].source.startswith("# Beta\n\nAfter Chapter 1 and")


def test_the_instructor_notebooks_code_is_the_books():
    """So nbval's run of the book also runs the instructor notebooks' code."""
    for chapter in real_book().chapters:
        book_code = [
            c.source for c in nbformat.read(chapter.path, 4).cells if c.cell_type == "code"
        ]
        instructor = make_handout(real_book(), chapter).instructor
        assert [c.source for c in instructor.cells if c.cell_type == "code"] == book_code


def test_the_written_notebooks_are_make_handouts(book, tmp_path):
    handout = make_handout(read_book(book), read_book(book).chapters[0])
    write_handouts(tmp_path, [1], book_dir=book, printable="html")
    for role in ("student", "instructor"):
        written = nbformat.read(tmp_path / role / "01_alpha.ipynb", as_version=4)
        expected = getattr(handout, role)
        assert [c.source for c in written.cells] == [c.source for c in expected.cells]


@pytest.mark.parametrize("chapters", [[3], [0, 1]])
def test_a_missing_chapter_is_a_one_line_error(book, tmp_path, chapters):
    with pytest.raises(ValueError) as error:
        write_handouts(tmp_path / "out", chapters, book_dir=book)
    assert one_line(str(error.value))
    assert str(error.value).startswith(f"chapter {chapters[0]}: the book has no such chapter")
    assert not (tmp_path / "out").exists()


def test_an_unwritable_folder_is_a_one_line_error(book, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(ValueError) as error:
        write_handouts(blocker / "out", book_dir=book)
    assert one_line(str(error.value)) and "cannot write the handouts there" in str(error.value)


def test_unbalanced_markers_name_the_file_and_cell_and_nothing_is_written(tmp_path):
    cells = alpha_cells()
    cells[8] = executed("### BEGIN SOLUTION\nx = 1", [], 9)
    book = write_book(tmp_path / "book", alpha=cells)
    with pytest.raises(ValueError) as error:
        write_handouts(tmp_path / "out", book_dir=book, printable="html")
    assert str(error.value) == ("book/01_alpha.ipynb: cell 8: BEGIN SOLUTION without END SOLUTION")
    assert list((tmp_path / "out").rglob("*.*")) == []


def test_a_chapter_never_run_is_refused(tmp_path):
    cells = alpha_cells()
    cells[3].execution_count = None
    book = write_book(tmp_path / "book", alpha=cells)
    with pytest.raises(ValueError, match=r"01_alpha.ipynb: cell 3 has never been run"):
        write_handouts(tmp_path / "out", [1], book_dir=book)


def test_a_pdf_without_tex_is_refused(book, tmp_path, monkeypatch):
    monkeypatch.setattr("pendulab.handouts.coursework.tex_available", lambda: False)
    with pytest.raises(ValueError, match="a PDF needs xelatex and pandoc"):
        write_handouts(tmp_path, book_dir=book, printable="pdf")


# --------------------------------------------------------------------------- the command
def _run(argv):
    parser = argparse.ArgumentParser(prog="python -m pendulab")
    command.add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["handouts", *argv])
    return args.handler(args)


def test_the_command_prints_one_line_per_file(book, tmp_path, capsys):
    out = tmp_path / "out"
    code = _run(["--out", str(out), "--chapters", "2", "--book", str(book), "--printable", "html"])
    printed = capsys.readouterr().out.splitlines()
    assert code == 0
    assert printed == [
        f"wrote {out / 'student' / '02_beta.ipynb'}",
        f"wrote {out / 'student' / '02_beta.html'}",
        f"wrote {out / 'instructor' / '02_beta.ipynb'}",
    ]


def test_the_command_reports_bad_input_in_one_line(book, tmp_path, capsys):
    code = _run(["--out", str(tmp_path), "--chapters", "9", "--book", str(book)])
    captured = capsys.readouterr()
    assert code == 2 and captured.out == ""
    assert captured.err.startswith("error: chapter 9: the book has no such chapter")
    assert one_line(captured.err.rstrip("\n"))


def test_registering_the_command_does_not_import_nbconvert():
    code = (
        "import argparse, json, sys\nfrom pendulab.handouts import command\n"
        "command.add_parser(argparse.ArgumentParser().add_subparsers())\n"
        "print(json.dumps(sorted(sys.modules)))"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    loaded = set(json.loads(run.stdout))
    assert "pendulab.handouts.command" in loaded
    assert not {"nbconvert", "nbformat", "pendulab.handouts.coursework"} & loaded
