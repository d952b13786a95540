"""The book's display helpers: no negative zeros, transfer functions and matrices as LaTeX."""

from __future__ import annotations

import re

import control as ct
import numpy as np
import pandas as pd
import pytest

from pendulab.display import (
    Math,
    complex_number,
    matrix_latex,
    number,
    polynomial_latex,
    roots,
    table,
    tf_latex,
)


@pytest.mark.parametrize(
    ("value", "digits", "text"),
    [(-0.00004, 4, "0.0000"), (-0.0, 2, "0.00"), (-1.25, 2, "−1.25"), (3.14159, 3, "3.142")],
)
def test_number_has_no_negative_zero(value, digits, text):
    assert number(value, digits) == text


def test_complex_numbers():
    assert complex_number(-14.679 - 0j) == "−14.679"
    assert complex_number(-0.18 + 7.881j, pair=True) == "−0.180 ± 7.881j"
    assert complex_number(1 - 2j, 1) == "1.0 − 2.0j"
    # An imaginary part that rounds to zero is left out.
    assert complex_number(2 + 1e-9j, 3) == "2.000"


def test_polynomial_leaves_out_zero_terms_and_unit_coefficients():
    assert polynomial_latex([1.0, 0.0, -2.5, 0.0]) == "s^{3} - 2.5\\,s"
    assert polynomial_latex([-1.0, 1.0], "z") == "-z + 1"
    assert polynomial_latex([0.0]) == "0"
    assert polynomial_latex([13370.0, 0.0], digits=4) == "1.337 \\cdot 10^{4}\\,s"


def test_tf_latex_round_trips_the_coefficients():
    G = ct.tf([-222.15, 0, 0], [1, 29.72, 288.0, 1899.0])
    text = tf_latex(G, digits=5, name="G(s)")
    assert isinstance(text, Math) and text._repr_latex_().startswith("$$")
    assert text == "G(s) = \\frac{-222.15\\,s^{2}}{s^{3} + 29.72\\,s^{2} + 288\\,s + 1899}"
    assert "z - 1" in tf_latex(ct.tf([-0.45, 0.4], [1, -1], 0.01))
    with pytest.raises(ValueError, match="single-input"):
        tf_latex(ct.tf([[[1]], [[1]]], [[[1, 1]], [[1, 2]]]))


def test_matrix_latex_writes_zeros_as_zero():
    text = matrix_latex(np.array([[0.0, -0.0], [1e-17, -61.8768]]), digits=4, name="A")
    assert text == "A = \\begin{bmatrix} 0 & 0 \\\\ 1\\cdot 10^{-17} & -61.88 \\end{bmatrix}"
    assert "-0" not in matrix_latex([[-0.0, 2.0]])


def test_scientific_notation_for_the_prose():
    from pendulab.display import scientific

    assert scientific(7.3e-4) == "7.3×10⁻⁴"
    assert scientific(-2.7e-12) == "−2.7×10⁻¹²"
    assert scientific(5.65e-9, 2) == "5.65×10⁻⁹"
    assert scientific(0.0) == "0"


def test_roots_write_pairs_once_repeats_with_multiplicity_and_zero_as_zero():
    # The servo's double pole at p, a lightly damped pair and a root at the origin (to rounding).
    values = [-14.679 + 1e-9j, -14.679 - 1e-9j, -0.18 + 7.881j, -0.18 - 7.881j, 3e-12]
    assert roots(values) == "−14.679 (×2), −0.180 ± 7.881j, 0"
    assert roots([]) == ""


def _markdown_rows(markdown: str) -> list[list[str]]:
    """The cells of a Markdown table's lines, split on unescaped pipes (separator row left out)."""
    rows = []
    for line in markdown.splitlines():
        if not line.startswith("|") or set(line) <= set("|-"):
            continue
        cells = re.split(r"(?<!\\)\|", line)[1:-1]
        rows.append([cell.strip() for cell in cells])
    return rows


def test_table_is_numbered_and_captioned_with_the_index_as_first_column():
    frame = pd.DataFrame(
        {"pole (rad/s)": [-14.679, 0.5], "note": ["fast", "slow"]},
        index=pd.Index(["servo", "pendulum"]),
    )
    result = table(frame, label="tbl-test", caption="Two poles.", index_name="part")
    markdown = result.to_markdown()
    assert markdown.startswith(":::{table} Two poles.\n:name: tbl-test\n")
    assert markdown.rstrip().endswith(":::")
    header, *rows = _markdown_rows(markdown)
    assert header == ["part", "pole (rad/s)", "note"]
    assert [row[0] for row in rows] == ["servo", "pendulum"]
    # Negative numbers with a Unicode minus, never an ASCII hyphen.
    assert rows[0][1] == "−14.679" and "-14.679" not in markdown


def test_table_writes_a_rounded_float_column_as_pandas_shows_it():
    # pandas pads a column to its longest fraction (6.2850 beside 6.2464): an independent route.
    values = [6.2464, 6.285, 96.22, -0.0]
    frame = pd.DataFrame({"x": values}, index=["a", "b", "c", "d"])
    expected = frame["x"].to_string(index=False).split()
    ours = table(frame, label="tbl-x", caption="x.").frame["x"].tolist()
    assert [text.replace("−", "-") for text in ours[:3]] == expected[:3]
    assert ours[3] == "0.0000"  # no negative zero, where pandas writes -0.0000
    assert table(frame, label="tbl-x", caption="x.", digits=1).frame["x"][2] == "96.2"


def test_table_shows_no_bare_row_count_and_writes_a_multiindex_level_per_column():
    plain = pd.DataFrame({"a": ["p", "q", "r"]})  # a default RangeIndex: a row count, not data
    header, *rows = _markdown_rows(table(plain, label="tbl-p", caption="p.").to_markdown())
    assert header == ["a"] and [row[0] for row in rows] == ["p", "q", "r"]
    index = pd.MultiIndex.from_product([["backward", "Tustin"], ["report", "ours"]])
    frame = pd.DataFrame({"|z|": [0.98, 0.99, 1.0011, 1.001]}, index=index)
    result = table(frame, label="tbl-m", caption="m.", index_name=("method", "plant"))
    header, *rows = _markdown_rows(result.to_markdown())
    assert header == ["method", "plant", "\\|z\\|"]  # a pipe in a header is escaped
    assert [row[:2] for row in rows] == [
        ["backward", "report"],
        ["", "ours"],
        ["Tustin", "report"],
        ["", "ours"],
    ]


def test_table_keeps_complex_numbers_and_units_together():
    frame = pd.DataFrame({"poles": ["−6.30 ± 5.18j"], "delay": ["delay 0.065 s"]}, index=["u"])
    cells = table(frame, label="tbl-c", caption="c.").frame.iloc[0].tolist()
    assert cells == ["u", "−6.30\u00a0±\u00a05.18j", "delay 0.065\u00a0s"]


@pytest.mark.parametrize(
    ("frame", "options", "message"),
    [
        (pd.DataFrame({"x": [1.0, np.nan]}, index=["a", "b"]), {}, "row 'b', column 'x'"),
        (pd.DataFrame({"x": [1.0]}, index=["a"]), {"caption": ""}, "caption"),
        (pd.DataFrame({"x": [1.0]}, index=["a"]), {"label": "tbl x"}, "label"),
        (pd.DataFrame({"x": [1.0]}, index=pd.Index(["a"], name="x")), {}, "same header"),
    ],
)
def test_table_rejects_missing_cells_and_bad_labels(frame, options, message):
    with pytest.raises(ValueError, match=message):
        table(frame, **({"label": "tbl-t", "caption": "t."} | options))


def _captured_glue(monkeypatch, values, use_myst):
    """The display records of ``values`` glued by myst_nb.glue or by display.glue_values."""
    import IPython.display
    import myst_nb.ext.glue

    records = []

    def capture(data, raw=False, metadata=None):
        records.append((data, metadata))

    monkeypatch.setattr(IPython.display, "display", capture)
    monkeypatch.setattr(myst_nb.ext.glue, "ipy_display", capture)
    if use_myst:
        for name, value in values.items():
            myst_nb.ext.glue.glue(name, value, display=False)
    else:
        from pendulab.display import glue_values

        glue_values(values)
    return records


def test_glue_values_writes_the_records_of_myst_nb_glue(monkeypatch):
    # The book's prose reads these records; glue_values writes them itself, for speed.
    values = {
        "wn": 10.900132412,
        "negative": -0.00034,
        "tiny": 1.2e-300,
        "text": "−0.12 ± 0.0026 rad/s (a “quoted” text, ' and \\)",
        "long": "x" * 300,
    }
    ours = _captured_glue(monkeypatch, values, use_myst=False)
    theirs = _captured_glue(monkeypatch, values, use_myst=True)
    assert ours == theirs


def test_glue_values_glues_a_zero_dimensional_array_as_a_number(monkeypatch):
    values = {"peak": np.max(np.array([[0.5, 2.0]]), axis=1)[0], "zero_d": np.array(3.0)}
    records = _captured_glue(monkeypatch, values, use_myst=False)
    assert [r[0] for r in records] == [
        {"application/papermill.record/text/plain": "2.0"},
        {"application/papermill.record/text/plain": "3.0"},
    ]
    with pytest.raises(TypeError, match="not list"):
        _captured_glue(monkeypatch, {"x": [1.0, 2.0]}, use_myst=False)


def test_roots_write_a_slow_real_root_in_powers_of_ten_not_as_zero():
    # The PID 100/1/20's slow pole at −2.04e-4 rad/s is not at the origin.
    assert roots([-86.1787, -4.912, -2.04e-4], 3) == "−86.179, −4.912, −2.0×10⁻⁴"
    assert roots([1e-12, -1.0], 3) == "−1.000, 0"
