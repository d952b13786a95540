"""What the handouts read from a book: its chapters, numbered targets and citations.

The expected numbers follow Sphinx's rules with the book's settings (``numfig``,
``numfig_secnum_depth: 1``, multitoc numbering), worked out by hand for the
synthetic book. On the real book, checked once against a ``make book`` build
(``_build/html``): 164 of 167 figure, table, equation and section numbers
agreed, and the three others were tables of chapter 10 added after that build.
"""

from __future__ import annotations

import nbformat
import pytest
from handout_book import REAL_BOOK, executed, markdown, write_book
from helpers import one_line

from pendulab.handouts.bibliography import citation_text, read_bibliography
from pendulab.handouts.targets import Target, index_targets
from pendulab.handouts.toc import read_chapters


def test_chapters_are_numbered_across_numbered_parts(book):
    chapters = read_chapters(book / "_toc.yml", book)
    assert [(c.number, c.name, c.title) for c in chapters] == [
        (1, "01_alpha.ipynb", "Alpha"),
        (2, "02_beta.ipynb", "Beta"),
    ]


def test_a_markdown_page_in_a_numbered_part_takes_a_number(book):
    toc = (book / "_toc.yml").read_text().replace("- file: book/02_beta", "- file: book/notes")
    toc = toc.replace(
        "- file: book/notes\n", "- file: book/notes\n      - file: book/02_beta\n", 1
    )
    (book / "_toc.yml").write_text(toc)
    assert [c.number for c in read_chapters(book / "_toc.yml", book)] == [1, 3]


def test_a_missing_toc_or_chapter_is_a_one_line_error(book):
    with pytest.raises(ValueError) as error:
        read_chapters(book / "nope.yml", book)
    assert one_line(str(error.value)) and "nope.yml: cannot read" in str(error.value)
    (book / "book" / "02_beta.ipynb").unlink()
    with pytest.raises(ValueError, match=r"_toc.yml: book/02_beta: no such file"):
        read_chapters(book / "_toc.yml", book)


def test_targets_are_numbered_per_chapter_in_document_order(tmp_path):
    alpha = [
        markdown("(ch-a)=\n# A\n\n## One\n\n(sec-a-two)=\n### Sub\n\n## Two"),
        markdown("```{math}\nno label, no number\n```\n\n```{math}\n:label: eq-a\n\nx\n```"),
        executed("plot()", [], 1, mystnb={"figure": {"caption": "unnamed: not numbered"}}),
        executed("plot()", [], 2, mystnb={"figure": {"caption": "A.", "name": "fig-a"}}),
        markdown("```{exercise}\n:label: ex-01-1\nOne.\n```\n```{exercise}\n:nonumber:\nx\n```"),
        markdown("````{exercise}\n:label: ex-01-2\n```{math}\n:label: eq-in-ex\ny\n```\n````"),
        markdown("```{admonition} T\n## not a section\n```\n## Three"),
    ]
    beta = [markdown("(ch-b)=\n# B"), markdown("```{math}\n:label: eq-b\n\nz\n```")]
    root = write_book(tmp_path / "b", alpha, beta)
    targets = index_targets(read_chapters(root / "_toc.yml", root))
    expected = {
        "ch-a": Target("chapter", "1", "A"),
        "sec-a-two": Target("section", "1.1.1", "Sub"),
        "eq-a": Target("equation", "1.1", ""),
        "fig-a": Target("figure", "1.1", "A."),
        "ex-01-1": Target("exercise", "1.1", ""),
        "ex-01-2": Target("exercise", "1.2", ""),  # the :nonumber: one takes no number
        "eq-in-ex": Target("equation", "1.2", ""),
        "ch-b": Target("chapter", "2", "B"),
        "eq-b": Target("equation", "2.1", ""),
    }
    assert targets == expected


def test_tables_are_numbered_from_the_markdown_outputs(book):
    targets = index_targets(read_chapters(book / "_toc.yml", book))
    assert targets["tbl-alpha-numbers"] == Target("table", "1.1", "Two numbers.")
    assert targets["fig-alpha-dot"].number == "1.1"
    assert targets["ex-01-1"] == Target("exercise", "1.1", "")


def test_citations_are_the_books_author_year_form(book):
    references = read_bibliography([book / "book" / "references.bib", book / "missing.bib"])
    assert references["astrom2021"].names == ("Åström", "Murray")
    assert citation_text("astrom2021", references) == "[Åström and Murray, 2021]"
    assert citation_text("khalil2014", references, textual=True) == "Khalil et al. [2014]"
    assert citation_text("nobody2000", references) == "[nobody2000]"


def test_tex_accents_in_names(tmp_path):
    bib = tmp_path / "x.bib"
    bib.write_text(
        "@misc{a, author = {Fran{\\c{c}}ois, A. and Beno{\\^i}t, B. and van Paassen, Ren{\\'e}},"
        ' year = 2000}\n@misc{b, author = "{Mathworks Inc.}", year = {2020}}'
    )
    references = read_bibliography([bib])
    assert references["a"].names == ("François", "Benoît", "van Paassen")
    assert references["b"].authors == "Mathworks Inc." and references["b"].year == "2020"


def test_the_real_books_references_all_resolve():
    """Every {numref}, {eq}, {ref} and {cite} of the book's chapters has a target."""
    from pendulab.handouts.coursework import read_book
    from pendulab.handouts.myst_syntax import ROLE, split_target

    book = read_book(REAL_BOOK)
    missing = []
    for chapter in book.chapters:
        for cell in nbformat.read(chapter.path, as_version=4).cells:
            if cell.cell_type != "markdown":
                continue
            for match in ROLE.finditer(cell.source):
                role, (_, label) = match["role"], split_target(match["content"] or "")
                if role in ("numref", "eq", "ref") and label not in book.targets:
                    missing.append(f"{chapter.name}: {label}")
                if role and role.startswith("cite"):
                    keys = [k.strip() for k in label.split(",")]
                    missing += [f"{chapter.name}: {k}" for k in keys if k not in book.references]
    assert not missing
