"""The glossary: the Spanish as the documents write it, and the first use of the English.

The Spanish forms are checked against the documents' own text (the seed
files, where they are); the first uses on a notebook written here, where the
answer is known, and on the real book, where each link must name a label the
chapter defines before the term's first occurrence.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from pendulab import errata
from pendulab.errata import glossary
from pendulab.errata.terms import TERMS, Term

ROOT = Path(__file__).resolve().parent.parent
SEEDS = ROOT.parent / "shared" / "seeds"
LAB_REPORT_TEXT = SEEDS / "000_2d9630844aa50ee5.txt"
THESIS_TEXT = SEEDS / "002_0aee58598065200d.txt"


# --------------------------------------------------------------------------- prose
def test_prose_blanks_what_is_not_prose_and_keeps_offsets():
    text = (
        "(sec-a)=\n## The gain\n\nThe $k_p$ gain {numref}`fig-gain` and `code gain` "
        "<!-- gain --> [gain](gain.md) <span id='gain'></span>\n\n"
        "```{math}\n:label: eq-gain\ngain = 1\n```\n\n"
        "```{admonition} Note\n:class: gain\nA gain inside.\n```"
    )
    result = glossary.prose(text)
    assert len(result) == len(text)
    assert [m.start() for m in re.finditer("gain", result)] == [
        text.index("gain"),  # the heading
        text.index("gain {numref}"),  # after inline math
        text.index("[gain]") + 1,  # a link's text stays, its destination goes
        text.index("A gain inside") + 2,  # an admonition's text
    ]
    assert "\n" in result and result.count("\n") == text.count("\n")


# --------------------------------------------------------------------------- first use
def _book(tmp_path):
    cells = [
        {"cell_type": "markdown", "source": "(ch-a)=\n# A\n\nNothing yet."},
        {
            "cell_type": "code",
            "source": "",
            "metadata": {"mystnb": {"figure": {"name": "fig-a"}}},
            "outputs": [],
        },
        {
            "cell_type": "markdown",
            "source": "$overshoot$ in math. Then the overshoot.\n\n(sec-b)=\n## B\n\n"
            "Settling times.",
        },
    ]
    second = [{"cell_type": "markdown", "source": "(ch-b)=\n# B\n\nThe rise time and overshoot."}]
    toc = "format: jb-book\nroot: x\nparts:\n  - numbered: true\n    chapters:\n"
    toc += "      - file: book/a\n      - file: book/b\n"
    (tmp_path / "book").mkdir()
    (tmp_path / "_toc.yml").write_text(toc)
    for name, notebook_cells in (("a", cells), ("b", second)):
        notebook = json.dumps({"cells": notebook_cells, "metadata": {}, "nbformat": 4})
        (tmp_path / "book" / f"{name}.ipynb").write_text(notebook)
    return errata.read_chapters(tmp_path)


def test_first_use_links_to_the_nearest_label_before_it(tmp_path):
    chapters = _book(tmp_path)
    terms = {t.english: t for t in TERMS}
    overshoot = glossary.first_use(terms["overshoot"], chapters)
    source = chapters[0].markdown()[1][1]
    assert (overshoot.chapter.docname, overshoot.cell) == ("book/a", 2)
    assert overshoot.offset == source.index("overshoot.")  # not the one in math
    assert overshoot.label.name == "fig-a"  # the figure cell before; sec-b comes after
    assert overshoot.reference == "{ref}`ch-a`, after {numref}`fig-a`"
    settling = glossary.first_use(terms["settling time"], chapters)
    assert settling.label.name == "sec-b" and settling.text == "Settling times"
    assert settling.reference == "{ref}`ch-a`, in the section {ref}`sec-b`"
    rise = glossary.first_use(terms["rise time"], chapters)
    assert rise.reference == "{ref}`ch-b`"  # the nearest label is the chapter's own
    assert glossary.first_use(terms["bandwidth"], chapters) is None


def test_glossary_page_entries(tmp_path):
    chapters = _book(tmp_path)
    picked = [t for t in TERMS if t.english in ("overshoot", "bandwidth", "settling time")]
    page = glossary.glossary_page(chapters, picked)
    assert page.terms == 3 and page.unused == ("bandwidth",)
    markdown = page.markdown
    assert markdown.startswith(":::{glossary}\n") and markdown.endswith("\n:::")
    # Sorted as a dictionary sorts: ancho, sobrepico, tiempo.
    positions = [markdown.index(word) for word in ("ancho de banda", "sobrepico", "tiempo")]
    assert positions == sorted(positions)
    assert "sobrepico\nsobre pico\nsobrepaso\nsobre paso\n  **overshoot**." in markdown
    assert "The chapters do not use it." in markdown
    assert "First used in {ref}`ch-a`, after {numref}`fig-a`." in markdown
    with pytest.raises(ValueError, match="both"):
        glossary.glossary_page(chapters, [*picked, Term("x", "y", ("sobrepico",))])


def test_sort_key_ignores_accents_and_case():
    words = ["carro", "Cálculo fraccionario", "cero", "acción de control"]
    assert sorted(words, key=glossary.sort_key) == [
        "acción de control",
        "Cálculo fraccionario",
        "carro",
        "cero",
    ]


def test_a_term_needs_a_document():
    with pytest.raises(ValueError, match="no document"):
        Term("x", "y")
    assert Term("rise time", "d", thesis=("t",)).regex == r"\brise[ -]time(?:s|es)?\b"


# --------------------------------------------------------------------------- the terms
def test_between_30_and_60_terms_each_spanish_form_once():
    assert 30 <= len(TERMS) <= 60
    forms = [form.casefold() for term in TERMS for form in term.spanish]
    assert len(forms) == len(set(forms))
    assert len({term.english for term in TERMS}) == len(TERMS)


def _occurs(form: str, text: str) -> bool:
    """The form as a whole word, as written (or capitalized, at the start of a sentence)."""
    for variant in {form, form[0].upper() + form[1:]}:
        if re.search(rf"(?<!\w){re.escape(variant)}(?!\w)", text):
            return True
    return False


@pytest.mark.skipif(not THESIS_TEXT.is_file(), reason="the source documents are not here")
def test_every_spanish_form_is_written_so_in_its_document():
    texts = {"lab report": LAB_REPORT_TEXT.read_text(), "thesis": THESIS_TEXT.read_text()}
    for term in TERMS:
        for document, forms in (("lab report", term.lab_report), ("thesis", term.thesis)):
            for form in forms:
                assert _occurs(form, texts[document]), f"{document} does not write {form!r}"
            # A form the entry lists for one document only is not in the other either.
            for form in set(term.spanish) - set(forms):
                assert not _occurs(form, texts[document]), f"{document} also writes {form!r}"


# --------------------------------------------------------------------------- the real book
@pytest.fixture(scope="module")
def chapters():
    return errata.read_chapters(ROOT)


def test_every_term_is_used_and_linked_to_a_label_before_its_first_use(chapters):
    uses = glossary.first_uses(chapters)
    assert not [english for english, use in uses.items() if use is None]
    for english, use in uses.items():
        source = dict(use.chapter.markdown())[use.cell]
        assert re.fullmatch(
            next(t.regex for t in TERMS if t.english == english), use.text, re.IGNORECASE
        )
        assert source[use.offset : use.offset + len(use.text)] == use.text
        label = use.label
        assert label is not None, english  # every chapter starts with its (ch-...)= target
        assert (label.cell, label.offset) <= (use.cell, use.offset)
        # The label is defined where it is said to be: in that cell's source, metadata or output.
        cell = json.dumps(use.chapter.cells[label.cell], ensure_ascii=False)
        assert label.name in cell, english
        # No term is found in an earlier chapter's prose.
        pattern = re.compile(next(t.regex for t in TERMS if t.english == english), re.I)
        for earlier in chapters[: use.chapter.order - 1]:
            for _, text in earlier.markdown():
                assert not pattern.search(glossary.prose(text)), (english, earlier.docname)


def test_the_stored_glossary_page_is_the_glossary_of_the_stored_chapters(chapters):
    from pendulab.errata.pages import glossary_markdown

    stored = (ROOT / "book" / "glossary.md").read_text(encoding="utf-8")
    assert stored == glossary_markdown(chapters), (
        "book/glossary.md is stale: run python -m pendulab.errata (make refresh does, after the "
        "chapters)"
    )
