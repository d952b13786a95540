"""Reading published tables back from their markdown: the exact inverse of ``to_markdown``.

The expected values come from the tables' own frames and notes (what
``to_markdown`` was given), never from the parser.
"""

from __future__ import annotations

import dataclasses

import pytest

from pendulab.errata import read_tables, split_status
from pendulab.published import Row, claims_table, comparison_table, consistency_checks
from pendulab.published.tables import consistency_table

SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789")


def _one(markdown):
    tables = read_tables(markdown)
    assert len(tables) == 1
    return tables[0]


def _expected_status(cell):
    words, _, mark = cell.rpartition(" ")
    if mark and mark.translate(SUPERSCRIPTS).isdigit():
        return words, int(mark.translate(SUPERSCRIPTS))
    return cell, None


def test_split_status():
    assert split_status("differs ³") == ("differs", [3])
    assert split_status("by construction") == ("by construction", [])
    assert split_status("does not hold ¹²") == ("does not hold", [12])


def test_a_comparison_table_reads_back_cell_for_cell():
    rows = [
        ("servo.pole", -14.6789, None, "critically damped fit"),
        ("servo.pole", -3.07, "the rule gives -4/t_s"),  # the same key twice
        ("servo.free_pole_real", -7.0),  # differs, no reason: "unexplained"
        Row("ss.A43", -214.9, "the document disagrees", status="inconsistent"),
        ("limits.total_delay", 0.065, "ours | with a pipe"),
    ]
    table = comparison_table(rows, label="tbl-test", caption="A test.")
    shown = _one(table.to_markdown())
    assert (shown.label, shown.caption) == ("tbl-test", "A test.")
    assert shown.columns == tuple(table.frame.columns)
    assert shown.notes == tuple(table.notes)
    assert [r.key for r in shown.rows] == [r[0] if isinstance(r, tuple) else r.key for r in rows]
    assert [r.anchor for r in shown.rows] == [
        "tbl-test-servo.pole",
        "tbl-test-servo.pole-2",
        "tbl-test-servo.free_pole_real",
        "tbl-test-ss.A43",
        "tbl-test-limits.total_delay",
    ]
    for row, (_, record) in zip(shown.rows, table.frame.iterrows(), strict=True):
        assert row.kind == "comparison"
        assert row.cells == {c: str(record[c]) for c in table.frame.columns}  # no ** or \|
        words, note = _expected_status(record["status"])
        assert row.status == words
        assert row.notes == ((table.notes[note - 1],) if note else ())
    assert shown.rows[4].notes == ("ours | with a pipe",)


def test_consistency_and_claims_tables_read_back():
    checks = consistency_checks("§2.3")
    consistency = consistency_table(checks, label="tbl-c")
    shown = _one(consistency.to_markdown())
    assert [r.kind for r in shown.rows] == ["consistency"] * len(checks)
    assert [r.key for r in shown.rows] == [c.key for c in checks]
    assert [r.status for r in shown.rows] == [
        "consistent" if c.consistent else "inconsistent" for c in checks
    ]
    claims = claims_table([("p.stable", "poles", True), ("pd.formula", "a |kp| typo", False)])
    shown = _one(claims.to_markdown())  # unlabelled: no caption, no ids
    assert shown.label is None and shown.caption == ""
    assert [(r.key, r.status, r.notes) for r in shown.rows] == [
        ("p.stable", "reproduced", ("poles",)),
        ("pd.formula", "does not hold", ("a |kₚ| typo",)),
    ]
    assert all(r.anchor == "" for r in shown.rows)


def test_an_unlabelled_table_with_a_caption():
    table = comparison_table([("servo.gain", 240.9646)], caption="Just a caption.")
    shown = _one(table.to_markdown())
    assert shown.caption == "Just a caption." and shown.label is None
    assert shown.rows[0].cells["ours"] == table.frame["ours"][0]


def test_columns_a_chapter_deleted_or_rewrote_are_read_as_shown():
    checks = consistency_checks("§2.3")
    table = consistency_table(checks, label="tbl-c")
    del table.frame["§"]
    table.frame["how"] = "by hand"
    shown = _one(table.to_markdown())
    assert "§" not in shown.columns
    assert all(r.cells["how"] == "by hand" for r in shown.rows)
    # Rows dropped by the chapter are absent, and the others keep their keys.
    kept = dataclasses.replace(table, frame=table.frame.iloc[1:])
    assert [r.key for r in _one(kept.to_markdown()).rows] == [c.key for c in checks[1:]]


def test_markdown_without_keyed_rows_gives_no_table():
    assert read_tables("Some **prose**.") == []
    assert read_tables(":::{table} x\n:name: t\n\n| a |\n|---|\n| 1 |\n:::") == []


def test_a_malformed_keyed_table_is_an_error():
    good = comparison_table([("servo.gain", 240.9646, "a note")], label="tbl-x").to_markdown()
    with pytest.raises(ValueError, match="cells"):
        read_tables(good.replace(" | ±", " | extra | ±", 1))
    with pytest.raises(ValueError, match="missing note"):
        read_tables(good.replace("¹ |", "² |"))
    with pytest.raises(ValueError, match="closing"):
        read_tables(good.replace("\n:::", "\n"))
