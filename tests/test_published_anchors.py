"""The invisible row anchors of the published tables: what the errata page reads back.

Each row of a comparison, consistency or claims table starts its first cell
with an empty ``<span>`` naming its kind and key (and, in a labelled table, an
``id`` unique on the page); nothing visible changes, and a table of anything
else has no anchors.
"""

from __future__ import annotations

import dataclasses
import re

import pandas as pd
import pytest

from pendulab import display
from pendulab.published import (
    PublishedTable,
    claims_table,
    comparison_table,
    consistency_checks,
    get,
)
from pendulab.published.tables import KINDS, consistency_table, row_anchor

SPAN = re.compile(r'<span (?:id="([^"]*)" )?data-pub="(\w+)" data-key="([^"]+)"></span>')


def _body_rows(markdown: str) -> list[str]:
    return [line for line in markdown.splitlines() if line.startswith("| ")][1:]


def test_row_anchor_format():
    assert row_anchor("comparison", "servo.pole", "tbl-x") == (
        '<span id="tbl-x-servo.pole" data-pub="comparison" data-key="servo.pole"></span>'
    )
    assert row_anchor("claims", "p.stable", "tbl-c", 3) == (
        '<span id="tbl-c-p.stable-3" data-pub="claims" data-key="p.stable"></span>'
    )
    # No label, no id: the key is still there for the errata page.
    assert row_anchor("consistency", "ss.A43", None) == (
        '<span data-pub="consistency" data-key="ss.A43"></span>'
    )
    assert KINDS == ("comparison", "consistency", "claims")


@pytest.mark.parametrize(
    "args, message",
    [
        (("table", "servo.pole", "tbl-x"), "unknown kind"),
        (("comparison", 'servo"pole', "tbl-x"), "not a dotted identifier"),
        (("comparison", "servo.pole", "tbl-x", 0), "occurrence"),
    ],
)
def test_row_anchor_refuses_bad_input(args, message):
    with pytest.raises(ValueError, match=message):
        row_anchor(*args)


def test_every_row_of_the_three_kinds_starts_with_its_anchor():
    comparison = comparison_table(
        [("servo.pole", -14.6789, None, "fit"), ("servo.gain", 240.9646)], label="tbl-a"
    )
    checks = consistency_checks("§2.3")
    consistency = consistency_table(checks, label="tbl-b")
    claims = claims_table([("p.stable", "poles", True), ("pd.formula", "algebra", False)])
    cases = [
        (comparison, "comparison", ["servo.pole", "servo.gain"]),
        (consistency, "consistency", [c.key for c in checks]),
        (claims, "claims", ["p.stable", "pd.formula"]),
    ]
    for table, kind, keys in cases:
        rows = _body_rows(table.to_markdown())
        found = [SPAN.match(row[2:]) for row in rows]
        assert all(found), table.label
        assert [m.group(2) for m in found] == [kind] * len(keys)
        assert [m.group(3) for m in found] == keys
        assert table.keys == tuple(keys) and table.kind == kind
    # The claims table has no label: no ids.
    assert all(SPAN.match(row[2:]).group(1) is None for row in _body_rows(claims.to_markdown()))


def test_ids_are_unique_within_a_table():
    # servo.pole's checks: two rows of one key get -2 for the second.
    checks = [c for c in consistency_checks() if c.key == "servo.pole"]
    table = consistency_table(checks, label="t")
    ids = [SPAN.match(row[2:]).group(1) for row in _body_rows(table.to_markdown())]
    assert len(ids) >= 2 and len(set(ids)) == len(ids)
    assert ids[:2] == ["t-servo.pole", "t-servo.pole-2"]


def test_anchors_change_nothing_visible():
    table = comparison_table([("servo.pole", -14.6789)], label="tbl-a", caption="c.")
    markdown = table.to_markdown()
    without = SPAN.sub("", markdown)
    plain = PublishedTable(table.frame, table.notes, table.label, table.caption, table.bold)
    assert without == plain.to_markdown()
    assert "<span" not in repr(table)  # the text/plain output is unchanged


def test_a_chapter_may_delete_rewrite_and_drop_rows_and_keep_the_keys():
    table = consistency_table(consistency_checks("§2.3"), label="tbl-b")
    keys = list(table.keys)
    del table.frame["§"]
    table.frame["how"] = "rewritten"
    # A new table of some rows (the kept rows keep their index labels, 0, 2, 3, ...).
    table = dataclasses.replace(table, frame=table.frame.drop(index=[1]))
    rows = _body_rows(table.to_markdown())
    assert [SPAN.match(row[2:]).group(3) for row in rows] == [keys[0], *keys[2:]]
    assert all("| rewritten |" in row for row in rows)


def test_a_reindexed_frame_is_refused():
    table = comparison_table([("servo.pole", -14.6789)], label="tbl-a")
    table.frame.index = ["x"]
    with pytest.raises(ValueError, match="has no key"):
        table.to_markdown()


def test_keys_without_a_kind_are_refused():
    with pytest.raises(ValueError, match="needs a kind"):
        PublishedTable(pd.DataFrame({"a": [1]}), keys=("servo.pole",))


def test_tables_of_anything_else_have_no_anchors():
    table = display.table(pd.DataFrame({"a": [1.5]}), label="tbl-plain", caption="Plain.")
    assert "<span" not in table.to_markdown()
    assert get("servo.pole").key == "servo.pole"


def test_an_iterator_of_checks_keeps_its_keys():
    checks = consistency_checks("§2.3")
    table = consistency_table(iter(checks), label="tbl-b")
    assert table.keys == tuple(c.key for c in checks) and len(table) == len(checks)
    claims = claims_table(iter([("p.stable", "poles", True)]))
    assert claims.keys == ("p.stable",)
