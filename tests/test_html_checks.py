"""The rendered-HTML checker (``tests/html_checks.py``) on small synthetic pages."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from html_checks import check_html, check_tree, main

CHECKER = Path(__file__).with_name("html_checks.py")


def page(body: str) -> str:
    """A page shaped like a Jupyter Book one: theme chrome around an article."""
    return (
        "<html><head><script>var x = '$a$ array([[1]])';</script></head><body>"
        '<nav><a href="index.html">home</a></nav>'
        f'<main><article class="bd-article">{body}</article></main></body></html>'
    )


def cell(source: str, output: str) -> str:
    """A notebook cell: its input (never checked) and its output."""
    return (
        '<div class="cell docutils container">'
        f'<div class="cell_input docutils container"><pre>{source}</pre></div>'
        f'<div class="cell_output docutils container">{output}</div></div>'
    )


def text_output(text: str) -> str:
    return (
        f'<div class="output text_plain highlight-myst-ansi notranslate"><pre>{text}</pre></div>'
    )


def frame(rows, index=None, header=("", "pole", "value")) -> str:
    """A pandas ``DataFrame.to_html`` table."""
    head = "".join(f"<th>{h}</th>" for h in header)
    body = "".join(
        f"<tr><th>{i}</th>" + "".join(f"<td>{v}</td>" for v in row) + "</tr>"
        for i, row in zip(index if index is not None else range(len(rows)), rows, strict=True)
    )
    return (
        '<div class="output text_html"><table border="1" class="dataframe">'
        f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>"
    )


CLEAN = page(
    "<h1>Pendulum identification</h1>"
    '<p>The pole is <span class="math notranslate nohighlight">\\(-0.081 \\pm 7.9j\\)</span>, '
    "<strong>−14.68</strong> rad/s; the range is 0–0.5 s and the date 2024-09-01. "
    "A price in code: <code>$PATH</code>.</p>"
    '<div class="math notranslate nohighlight">\\[\\omega_n = 7.905\\]</div>'
    '<div class="highlight-sh notranslate"><pre>echo $HOME array([[ -0.0</pre></div>'
    + cell("G = ct.tf([1], [1, 2]); G; np.array([[1]]); -0.0", text_output("7.905 rad/s"))
    + cell("table", frame([["p1", "−14.68"], ["p2", "−13.90"]], index=["CCW", "CW"]))
    + '<figure><img alt="Free response of the pendulum and the AR(2) model" '
    'src="../_images/abc123.png"/></figure>'
    + "<table><thead><tr><th>k</th><th>x</th></tr></thead>"
    "<tbody><tr><td>0</td><td>1.5</td></tr><tr><td>1</td><td>2.5</td></tr></tbody></table>"
)


def test_a_clean_page_has_no_problem():
    assert check_html(CLEAN, "book/clean.html") == []


@pytest.mark.parametrize(
    ("output", "kind"),
    [
        (text_output("&lt;TransferFunction&gt;: sys[3]"), "python-control repr"),
        (text_output("TransferFunction(array([1.]), array([1., 2.]))"), "python-control repr"),
        (text_output("&lt;StateSpace&gt;: sys"), "python-control repr"),
        (text_output("array([[ 0. ,  1. ],\n       [-62.5, -0.17]])"), "numpy repr"),
        (text_output("np.float64(7.905)"), "numpy repr"),
        (text_output("(-14.679-0j)"), "complex repr"),
        (text_output("(-0.08+7.9j)"), "complex repr"),
    ],
)
def test_reprs_in_outputs_are_found(output, kind):
    problems = check_html(page(cell("G", output)), "book/01_pendulum.html")
    assert problems and all(p.startswith("book/01_pendulum.html: ") for p in problems)
    assert any(kind in p for p in problems)


@pytest.mark.parametrize(
    "html",
    [
        "<p>the bias is -0.000 rad</p>",
        "<p>the bias is <strong>−0.00</strong> rad</p>",
        "<p>a slope of -0</p>",
        text_output("offset   -0.000"),
        frame([["p1", "−0.00"]], index=["CCW"]),
        '<p><span class="math notranslate nohighlight">\\(\\theta = -0.0\\)</span></p>',
    ],
)
def test_negative_zeros_are_found(html):
    problems = check_html(page(html), "book/p.html")
    assert len(problems) == 1
    assert "negative zero" in problems[0]


def test_numbers_that_are_not_negative_zeros_pass():
    html = page("<p>-0.001, −0.05, 10-0.5 m, 1e-05, 2024-09-01, x-0 and 0.000</p>")
    assert check_html(html) == []


def test_a_bare_index_column_is_found():
    problems = check_html(page(cell("df", frame([["p1", "1.0"], ["p2", "2.0"]]))), "ch.html")
    assert problems == ["ch.html: index column: table 1 starts with a bare 0..1 index"]


def test_a_markdown_table_with_an_unnamed_index_is_found():
    table = (
        "<table><caption>Table 1: poles</caption><thead><tr><th></th><th>pole</th></tr></thead>"
        "<tbody><tr><td>0</td><td>−14.68</td></tr><tr><td>1</td><td>−13.9</td></tr>"
        "<tr><td>2</td><td>−7.9</td></tr></tbody></table>"
    )
    (problem,) = check_html(page(table))
    assert "index column: table 1 (Table 1: poles) starts with a bare 0..2 index" in problem


def test_a_one_row_frame_with_index_zero_is_found():
    assert len(check_html(page(frame([["p1", "1.0"]])))) == 1


@pytest.mark.parametrize(
    ("img", "message"),
    [
        ('<img src="../_images/abc.png"/>', "no alt text"),
        ('<img alt="" src="../_images/abc.png"/>', "no alt text"),
        ('<img alt="../_images/abc.png" src="../_images/abc.png"/>', "alt text is a file name"),
        ('<img alt="abc.png" src="../_images/abc.png"/>', "alt text is a file name"),
        ('<img alt="figure_3.svg" src="data:image/svg+xml;base64,AAAA"/>', "file name"),
    ],
)
def test_images_without_real_alt_text_are_found(img, message):
    (problem,) = check_html(page(f"<figure>{img}</figure>"), "book/02_servo.html")
    assert problem.startswith("book/02_servo.html: image: ")
    assert message in problem


def test_images_outside_the_article_are_checked_too():
    html = page("<p>text</p>").replace("<nav>", '<nav><img src="logo.png"/>')
    assert len(check_html(html)) == 1


@pytest.mark.parametrize(
    "html",
    [
        "<p>the natural frequency $\\omega_n$ is 7.9 rad/s</p>",
        "<p>$$G(s) = 1$$</p>",
        frame([["$\\zeta$", "0.02"]], index=["a"]),
    ],
)
def test_raw_dollar_math_is_found(html):
    (problem,) = check_html(page(html))
    assert "raw math" in problem


def test_check_tree_names_each_page_and_skips_theme_pages(tmp_path):
    (tmp_path / "book").mkdir()
    (tmp_path / "_static").mkdir()
    (tmp_path / "index.html").write_text(CLEAN, encoding="utf-8")
    (tmp_path / "book" / "bad.html").write_text(page("<p>-0.000</p>"), encoding="utf-8")
    (tmp_path / "search.html").write_text(page("<p>-0.000</p>"), encoding="utf-8")
    (tmp_path / "_static" / "x.html").write_text(page("<p>-0.000</p>"), encoding="utf-8")
    problems = check_tree(tmp_path)
    assert len(problems) == 1 and problems[0].startswith("book/bad.html: negative zero")


def test_main_exit_codes(tmp_path, capsys):
    (tmp_path / "index.html").write_text(CLEAN, encoding="utf-8")
    assert main([str(tmp_path)]) == 0
    (tmp_path / "bad.html").write_text(page("<p>−0.00 and -0.000</p>"), encoding="utf-8")
    assert main([str(tmp_path)]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 and all(line.startswith("bad.html: negative zero") for line in lines)
    assert main([str(tmp_path / "missing")]) == 2
    assert main([]) == 2


def test_runs_as_a_script(tmp_path):
    (tmp_path / "index.html").write_text(page("<p>-0.000</p>"), encoding="utf-8")
    result = subprocess.run(
        [sys.executable, str(CHECKER), str(tmp_path)], capture_output=True, text=True
    )
    assert result.returncode == 1
    assert result.stdout.startswith("index.html: negative zero")
