"""The errata entries, counts and tables, on a small synthetic book.

The book is two chapters written into ``tmp_path``: their outputs are real
published tables (``to_markdown``), their prose quotes a published value and
their code uses another. The expected statuses follow from the rows put in
(and from :mod:`pendulab.published`'s own checks), not from the code under test.
"""

from __future__ import annotations

import json
import re

import pytest

from pendulab import errata
from pendulab.published import (
    CLAIMS,
    LAB_REPORT,
    THESIS,
    VALUES,
    Row,
    claims_table,
    comparison_table,
    consistency_checks,
)
from pendulab.published.tables import consistency_table


def _markdown_cell(text):
    return {"cell_type": "markdown", "metadata": {}, "source": text}


def _output_cell(source, markdown):
    return {
        "cell_type": "code",
        "metadata": {},
        "source": source,
        "outputs": [{"output_type": "execute_result", "data": {"text/markdown": markdown}}],
    }


def _write_book(root, chapters):
    toc = "format: jb-book\nroot: book/intro\nparts:\n  - caption: Part\n    numbered: true\n"
    toc += "    chapters:\n" + "".join(f"      - file: book/{name}\n" for name in chapters)
    toc += "  - caption: Back matter\n    chapters:\n      - file: book/errata\n"
    (root / "book").mkdir()
    (root / "_toc.yml").write_text(toc)
    for name, cells in chapters.items():
        notebook = {"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
        (root / "book" / f"{name}.ipynb").write_text(json.dumps(notebook))
    # A back-matter notebook with a keyed table is not a chapter: it must be ignored.
    stray = comparison_table([("servo.gain", 1.0)], label="tbl-stray").to_markdown()
    back = {"cells": [_output_cell("", stray)], "metadata": {}, "nbformat": 4}
    (root / "book" / "errata.ipynb").write_text(json.dumps(back))


SERVO_CHECKS = consistency_checks("§2.3")  # servo.free_pole_*, servo.pole (twice)


@pytest.fixture
def servo_table():
    return comparison_table(
        [
            ("servo.gain", 240.9646),  # calibrated: by construction
            ("servo.pole", -14.6789, None, "critically damped fit"),
            ("servo.pole", -3.07, "the rule gives a slower pole", "rule"),
            ("servo.free_gain", 100.0),  # differs, no reason given
        ],
        label="tbl-a-published",
    )


@pytest.fixture
def book(tmp_path, servo_table):
    checks = consistency_table(SERVO_CHECKS, label="tbl-a-checks")
    prose = "(ch-a)=\n# Chapter A\n\nThe gain is {glue:text}`pub.servo.rule_constant`."
    first = [
        _markdown_cell(prose),
        _output_cell("servo", servo_table.to_markdown()),
        _output_cell("checks", checks.to_markdown()),
    ]
    plant = comparison_table(
        [Row("ss.A43", -214.9, "the report's A is not its G", status="inconsistent")],
        label="tbl-b-published",
    )
    claims = claims_table([("p.stable", "poles", True), ("pd.formula", "a typo", False)])
    second = [
        _markdown_cell("(ch-b)=\n# Chapter B\n\nNothing quoted here."),
        _output_cell('kp = published.value("control.kp")', plant.to_markdown()),
        _output_cell("claims", claims.to_markdown()),
    ]
    _write_book(tmp_path, {"a": first, "b": second})
    return errata.read_chapters(tmp_path)


def _by_key(entries):
    return {entry.key: entry for entry in entries}


def test_the_chapters_are_those_of_the_numbered_parts(book):
    assert [(c.docname, c.order, c.label, c.title) for c in book] == [
        ("book/a", 1, "ch-a", "Chapter A"),
        ("book/b", 2, "ch-b", "Chapter B"),
    ]


def test_every_published_value_has_one_entry_with_its_chapters_status(book, servo_table):
    entries = errata.value_errata(book)
    assert sorted(e.key for e in entries) == sorted(VALUES)
    by_key = _by_key(entries)
    assert by_key["servo.gain"].category == "by construction"
    assert by_key["servo.gain"].ours == ("240.9646",)
    # Two rows: the best status counts, both are shown, and the report's own check is added.
    pole = by_key["servo.pole"]
    assert pole.category == "by construction"
    servo_pole_consistent = [c.consistent for c in SERVO_CHECKS if c.key == "servo.pole"]
    assert servo_pole_consistent == [False, True]
    assert pole.statuses == ("by construction", "differs", "inconsistent")
    assert pole.ours[1] == f"{servo_table.frame['ours'][2]} (rule)"
    assert "rule: the rule gives a slower pole" in pole.notes
    assert by_key["servo.free_gain"].category == "differs, unexplained"
    assert by_key["ss.A43"].category == "inconsistent in the document"
    # Only in a consistency table: the check's verdict, and its finding as the reason.
    free = [c for c in SERVO_CHECKS if c.key == "servo.free_pole_real"]
    assert by_key["servo.free_pole_real"].category == (
        "consistent with the document" if free[0].consistent else "inconsistent in the document"
    )
    assert by_key["servo.free_pole_real"].ours == ()


def test_values_no_table_shows_say_why(book):
    by_key = _by_key(errata.value_errata(book))
    prose, code, unused = by_key["servo.rule_constant"], by_key["control.kp"], by_key["ss.A21"]
    assert [e.category for e in (prose, code, unused)] == ["not shown"] * 3
    assert "prose" in prose.notes[0] and prose.chapter.docname == "book/a"
    assert "code" in code.notes[0] and code.chapter.docname == "book/b"
    assert unused.chapter is None and "no table, prose or code" in unused.notes[0]


def test_entries_are_sorted_by_chapter_then_table_then_row(book):
    keys = [e.key for e in errata.value_errata(book)]
    order = ["servo.gain", "servo.pole", "servo.free_gain", "servo.free_pole_real"]
    order += ["servo.rule_constant", "ss.A43", "control.kp"]
    assert [keys.index(k) for k in order] == sorted(keys.index(k) for k in order)
    # The values no chapter mentions come last, in the register's order.
    tail = keys[keys.index("control.kp") + 1 :]
    assert tail == [k for k in VALUES if k in tail]


def test_counts_add_up_per_document(book):
    frame = errata.counts(errata.value_errata(book))
    assert list(frame["status"]) == [*errata.VALUE_CATEGORIES, "all"]
    for document in (LAB_REPORT, THESIS):
        expected = sum(v.document == document for v in VALUES.values())
        assert frame[document].iloc[-1] == expected == frame[document].iloc[:-1].sum()
    row = frame.set_index("status").loc["by construction"]
    assert row[LAB_REPORT] == 2 and row[THESIS] == 0  # servo.gain, servo.pole
    claims = errata.counts(errata.claim_errata(book))
    assert claims["both"].iloc[-1] == len(CLAIMS)
    with pytest.raises(ValueError, match="mix"):
        errata.counts([*errata.value_errata(book)[:1], *errata.claim_errata(book)[:1]])


def test_claims_have_their_status_or_are_not_shown(book):
    by_key = _by_key(errata.claim_errata(book))
    assert sorted(by_key) == sorted(CLAIMS)
    assert (by_key["p.stable"].category, by_key["p.stable"].notes) == ("reproduced", ("poles",))
    assert by_key["pd.formula"].category == "does not hold"
    assert by_key["pi.u_ramps"].category == "not shown"


def test_the_errata_table_links_each_row_to_the_chapter_row(book):
    table = errata.errata_table(
        errata.value_errata(book), document=LAB_REPORT, label="tbl-e", caption="E."
    )
    markdown = table.to_markdown()
    assert markdown.startswith(":::{table} E.\n:name: tbl-e")
    line = next(line for line in markdown.splitlines() if 'id="errata-servo.pole"' in line)
    assert '<a href="a.html#tbl-a-published-servo.pole">' in line
    assert "{numref}`tbl-a-published`, {numref}`tbl-a-checks`" in line
    assert "**240.9646**" in markdown and "| — |" in markdown
    assert len(table) == sum(v.document == LAB_REPORT for v in VALUES.values())
    # The claims have no chapter row to link in an unlabelled table; their own anchor is there.
    claims = errata.errata_table(errata.claim_errata(book), label="tbl-c", caption="C.")
    assert 'id="errata-claim-p.stable"' in claims.to_markdown()
    assert list(claims.columns) == ["claim", "§", "status", "shown in"]


def test_every_note_marker_points_to_its_note(book):
    table = errata.errata_table(errata.value_errata(book), label="tbl-e", caption="E.")
    numbers = {
        int(mark.translate(str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789")))
        for cell in table.frame["status"]
        for mark in re.findall(r"[⁰¹²³⁴⁵⁶⁷⁸⁹]+", cell)
    }
    assert numbers == set(range(1, len(table.notes) + 1))


def test_summary(book):
    values, claims = errata.value_errata(book), errata.claim_errata(book)
    numbers = errata.summary(values, claims)
    assert numbers["values"] == len(VALUES) and numbers["claims"] == len(CLAIMS)
    assert numbers["compared"] == 4  # servo.gain, servo.pole, servo.free_gain, ss.A43
    assert numbers["compared_inconsistent"] == 1  # servo.pole (ss.A43 has no check table)
    assert numbers["checked_only"] == len({c.key for c in SERVO_CHECKS} - {"servo.pole"})
    assert numbers["not_shown"] == len(VALUES) - 4 - numbers["checked_only"]
    assert numbers["chapters"] == 2 and numbers["claims_shown"] == 2


def test_a_table_key_that_is_not_published_is_an_error(book, tmp_path):
    markdown = comparison_table([("servo.gain", 1.0)], label="tbl-x").to_markdown()
    bad = markdown.replace('data-key="servo.gain"', 'data-key="servo.nothing"')
    cells = [_markdown_cell("(ch-x)=\n# X"), _output_cell("", bad)]
    root = tmp_path / "other"
    root.mkdir()
    _write_book(root, {"x": cells})
    with pytest.raises(ValueError, match="servo.nothing"):
        errata.value_errata(errata.read_chapters(root))
