"""Reading the book, and the errata page against the chapters it is made from.

The first tests read a small notebook written here; the others read the real
book as stored (the chapters and ``book/errata.md``), and check that the
errata page and the chapters agree: every published key has its row, every
chapter row that shows our value shows the same value on the errata page,
and every link of the page points to an anchor the chapter has. The stored
outputs are current because nbval checks them; these tests check that the
two pages agree with each other.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from pendulab import errata
from pendulab.errata import book_root, page_link, toc_entries
from pendulab.published import CLAIMS, VALUES

ROOT = Path(__file__).resolve().parent.parent
ERRATA = ROOT / "book" / "errata.md"


# --------------------------------------------------------------------------- reading a notebook
def _chapter(tmp_path, cells, toc_extra=""):
    (tmp_path / "book").mkdir(exist_ok=True)
    toc = "format: jb-book\nroot: book/intro\nparts:\n  - caption: P\n    numbered: true\n"
    toc += "    chapters:\n      - file: book/x\n        sections:\n          - file: book/y\n"
    (tmp_path / "_toc.yml").write_text(toc + toc_extra)
    for name in ("x", "y"):
        notebook = {"cells": cells, "metadata": {}, "nbformat": 4}
        (tmp_path / "book" / f"{name}.ipynb").write_text(json.dumps(notebook))
    return errata.read_chapters(tmp_path)


def test_labels_of_every_kind_in_order(tmp_path):
    cells = [
        {"cell_type": "markdown", "source": "(ch-x)=\n# X\n\n(not-a-section)=\nSome text."},
        {
            "cell_type": "markdown",
            "source": ["## Part\n\n```{math}\n:label: eq-x\na = b\n```\n", "(sec-y)=\n### Y\n"],
        },
        {
            "cell_type": "code",
            "source": "plot()",
            "metadata": {"mystnb": {"figure": {"name": "fig-x", "caption": "c"}}},
            "outputs": [],
        },
        {
            "cell_type": "code",
            "source": "table",
            "metadata": {},
            "outputs": [{"data": {"text/markdown": ":::{table} T.\n:name: tbl-x\n\n| a |\n:::"}}],
        },
        {"cell_type": "markdown", "source": ":::{figure} a.png\n:name: fig-md\n\nCaption.\n:::"},
    ]
    chapter = _chapter(tmp_path, cells)[0]
    assert [(label.name, label.kind, label.cell) for label in chapter.labels()] == [
        ("ch-x", "section", 0),
        ("eq-x", "equation", 1),
        ("sec-y", "section", 1),
        ("fig-x", "figure", 2),
        ("tbl-x", "table", 3),
        ("fig-md", "figure", 4),
    ]
    assert chapter.label == "ch-x" and chapter.title == "X"
    refs = [label.reference for label in chapter.labels()[:4]]
    assert refs == ["{ref}`ch-x`", "{eq}`eq-x`", "{ref}`sec-y`", "{numref}`fig-x`"]


def test_toc_sections_are_chapters_and_back_matter_is_not(tmp_path):
    back = "  - caption: Back\n    chapters:\n      - file: book/x\n"
    chapters = _chapter(tmp_path, [{"cell_type": "markdown", "source": "(ch-x)=\n# X"}], back)
    assert [c.docname for c in chapters] == ["book/x", "book/y"]
    assert [entry[2] for entry in toc_entries(tmp_path)] == [True, True, False]
    with pytest.raises(FileNotFoundError):
        toc_entries(tmp_path / "book")


def test_book_root_is_the_nearest_folder_with_a_toc(tmp_path):
    _chapter(tmp_path, [])
    assert book_root(tmp_path / "book") == tmp_path
    assert book_root(ROOT / "book") == ROOT
    assert book_root(Path("/")) == errata.BOOK_ROOT  # no toc above: the clone's book


def test_page_link():
    assert page_link("book/errata", "book/02_servo", "tbl-a-servo.pole") == (
        "02_servo.html#tbl-a-servo.pole"
    )
    assert page_link("book/errata", "intro") == "../intro.html"


# --------------------------------------------------------------------------- the real book
@pytest.fixture(scope="module")
def chapters():
    return errata.read_chapters(ROOT)


@pytest.fixture(scope="module")
def errata_markdown():
    return ERRATA.read_text(encoding="utf-8")


def test_the_stored_errata_page_is_the_errata_of_the_stored_chapters(chapters, errata_markdown):
    assert errata_markdown == errata.errata_markdown(chapters), (
        "book/errata.md is stale: run python -m pendulab.errata (make refresh does, after the "
        "chapters)"
    )


def test_the_chapters_are_those_of_the_toc(chapters):
    names = [c.docname for c in chapters]
    listed = [file for file, _, numbered in toc_entries(ROOT) if numbered]
    assert names == [f for f in listed if (ROOT / f"{f}.ipynb").is_file()]
    assert len(names) >= 10 and all(c.label.startswith("ch-") for c in chapters)


def test_every_chapter_with_a_published_table_carries_its_keys(chapters):
    """A chapter executed before the tables carried keys fails here: execute it again."""
    for chapter in chapters:
        outputs = "\n".join(markdown for _, markdown in chapter.markdown_outputs())
        has_table = re.search(r"\| (quantity|claim) \| ", outputs) is not None
        if has_table:
            assert 'data-pub="' in outputs, f"{chapter.path.name}: re-execute it (no row keys)"


def test_every_published_key_has_its_row_on_the_errata_page(chapters, errata_markdown):
    rows = set(re.findall(r'<span id="errata-([\w.-]+)"></span>', errata_markdown))
    claims = {key[len("claim-") :] for key in rows if key.startswith("claim-")}
    values = rows - {f"claim-{key}" for key in claims}
    assert set(VALUES) <= values, f"no row: {sorted(set(VALUES) - values)}"
    assert set(CLAIMS) <= claims, f"no row: {sorted(set(CLAIMS) - claims)}"
    quoted = {
        key
        for chapter in chapters
        for _, text in chapter.markdown()
        for key in re.findall(r"`pub\.([\w.]+?)(?::[^`]*)?`", text)
    }
    assert quoted, "the chapters quote no published value?"
    assert quoted <= values, f"quoted in a chapter, no row: {sorted(quoted - values)}"


def _errata_rows(markdown):
    """{key: the errata row's line} of the stored errata page."""
    return {
        match.group(1): line
        for line in markdown.splitlines()
        if (match := re.search(r'<span id="errata-([\w.-]+)"></span>', line))
    }


def test_the_errata_page_shows_the_chapters_values_and_statuses(chapters, errata_markdown):
    """The stored errata page and the stored chapters agree, row for row."""
    rows = _errata_rows(errata_markdown)
    found = errata.appearances(chapters)
    for key, shown in found["comparison"].items():
        line = rows[key]
        for appearance in shown:
            ours = appearance.row.cells.get("ours")
            if ours:
                assert f"**{ours}" in line, f"{key}: {ours} is not on the errata page"
            assert appearance.row.status in line, key
            assert f"{{numref}}`{appearance.table.label}`" in line, key
    for key, shown in found["claims"].items():
        assert all(a.row.status in rows[f"claim-{key}"] for a in shown), key


def test_every_link_of_the_errata_page_points_to_a_chapter_anchor(chapters, errata_markdown):
    ids = {
        chapter.path.stem: set(re.findall(r'<span id="([^"]+)" data-pub=', markdown))
        for chapter in chapters
        for markdown in ["\n".join(m for _, m in chapter.markdown_outputs())]
    }
    links = re.findall(r'<a href="([\w.-]+)\.html#([^"]+)">', errata_markdown)
    for page, anchor in links:
        assert anchor in ids[page], f"{page}.html has no id {anchor!r}"
    for chapter in chapters:
        outputs = "\n".join(m for _, m in chapter.markdown_outputs())
        every = re.findall(r'<span id="([^"]+)" data-pub=', outputs)
        assert len(every) == len(set(every)), f"{chapter.path.name}: an id is repeated"
