"""The offline checker (``tests/offline_check.py``): pure parts, and a small book in Chromium.

The Chromium test is skipped where no Chromium is installed; ``make book`` runs the checker on
the real book.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import pytest
from offline_check import (
    check_links,
    check_pages,
    find_chromium,
    find_raw_math,
    main,
    page_findings,
    pages_to_check,
    toc_pages,
)


@pytest.mark.parametrize(
    ("text", "delimiter"),
    [
        ("the pole $s = -14.68$ is stable", "$...$"),
        ("a one-letter $x$ symbol", "$...$"),
        ("displayed $$\\omega_n = 7.9$$ here", "$$"),
        ("inline \\(\\zeta\\) left raw", "\\(...\\)"),
        ("a display \\[ G(s) \\] left raw", "\\[...\\]"),
        ("an environment \\begin{aligned} a &= b", "\\begin{...}"),
    ],
)
def test_raw_math_is_found(text, delimiter):
    hits = find_raw_math(text)
    assert len(hits) == 1
    assert hits[0].startswith(f"raw {delimiter}: ")


@pytest.mark.parametrize(
    "text",
    [
        "it costs $5 and $10 per rig",  # currency: the closing $ is followed by a digit
        "a lone $ sign, and a price of 5 $",
        "the fit gives 7.905 rad/s, see (1.1)",
        "an escaped \\$ sign",
    ],
)
def test_prose_is_not_raw_math(text):
    assert find_raw_math(text) == []


def test_raw_math_hits_are_in_text_order_with_context():
    hits = find_raw_math("first \\(a\\) then $b$ and last", width=5)
    assert hits == ["raw \\(...\\): irst \\(a\\) then", "raw $...$: then $b$ and"]


def test_toc_pages_walks_parts_chapters_and_sections(tmp_path):
    toc = tmp_path / "_toc.yml"
    toc.write_text(
        "format: jb-book\nroot: book/intro\nparts:\n"
        "  - caption: One\n    chapters:\n      - file: book/01_a\n"
        "        sections:\n          - file: book/01_b.md\n"
        "  - caption: Two\n    chapters:\n      - file: book/02_c.ipynb\n",
        encoding="utf-8",
    )
    assert toc_pages(toc) == [
        "book/intro.html",
        "book/01_a.html",
        "book/01_b.html",
        "book/02_c.html",
    ]


def write(root: Path, name: str, body: str) -> Path:
    path = root / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"<html><body>{body}</body></html>", encoding="utf-8")
    return path


def test_pages_to_check_puts_toc_first_and_reports_missing_chapters(tmp_path):
    html = tmp_path / "html"
    for name in ("book/intro.html", "book/a.html", "genindex.html", "_static/x.html"):
        write(html, name, "<p>page</p>")
    toc = tmp_path / "_toc.yml"
    toc.write_text("root: book/a\nchapters:\n  - file: book/gone\n", encoding="utf-8")
    pages, findings = pages_to_check(html, toc)
    assert pages == ["book/a.html", "book/intro.html", "genindex.html"]
    assert findings == ["book/gone.html: toc: chapter listed in _toc.yml was not built"]


def test_check_links_finds_missing_files_and_anchors(tmp_path):
    html = tmp_path / "html"
    write(html, "_images/fig.png", "")
    write(html, "book/b.html", '<section id="model"><h1 id="title">B</h1></section>')
    write(
        html,
        "book/a.html",
        '<p id="here"><a href="b.html#model">ok</a> <a href="#here">ok</a>'
        ' <a href="b.html">ok</a> <a href="../book/">dir</a>'
        ' <a href="https://doi.org/10.1/x">external</a> <a href="mailto:a@b">mail</a>'
        ' <img src="../_images/fig.png" alt="fig"> <a href="../search.html?q=x">search</a>'
        ' <a href="b.html#nowhere">bad anchor</a> <a href="c.html">bad page</a>'
        ' <a href="#gone">bad local</a> <img src="../_images/none.png" alt="no">'
        ' <a href="../../outside.html">out</a></p>',
    )
    write(html, "book/index.html", "<p>folder index</p>")
    write(html, "search.html", "<p>search</p>")
    write(html, "index.html", '<meta http-equiv="refresh" content="0; url=book/missing.html">')
    assert check_links(html) == [
        "book/a.html: link: broken b.html#nowhere (no id 'nowhere' in book/b.html)",
        "book/a.html: link: broken c.html (no file book/c.html)",
        "book/a.html: link: broken #gone (no id 'gone' in book/a.html)",
        "book/a.html: link: broken ../_images/none.png (no file _images/none.png)",
        "book/a.html: link: broken ../../outside.html (leaves the book folder)",
        "index.html: link: broken book/missing.html (no file book/missing.html)",
    ]


CLEAN_RESULT = {
    "mathjax": True,
    "math_elements": 2,
    "unrendered": [],
    "merrors": [],
    "texts": ["a price of $5 and $10"],
    "images": [],
    "fonts": [],
    "wide": [],
    "page_scroll": 0,
}


def test_page_findings_of_a_clean_page_are_empty():
    log = {
        "requests": ["file:///b/x.html", "data:image/png;base64,AA", "about:blank"],
        "failed": [],
        "errors": [],
        "loaded": True,
    }
    assert page_findings("x.html", log, CLEAN_RESULT) == []


def test_page_findings_name_each_problem():
    log = {
        "requests": ["https://unpkg.com/thebe@0.8.2/lib/index.js", "file:///b/x.js"],
        "failed": [("file:///b/_static/gone.js", "net::ERR_FILE_NOT_FOUND")],
        "errors": ["SyntaxError: Identifier 'THEBE_JS_URL' has already been declared"],
        "loaded": True,
    }
    result = dict(
        CLEAN_RESULT,
        mathjax=False,
        texts=["left raw: $x$"],
        images=["../_images/fig.png"],
        wide=[
            {
                "what": "display math (8.1)",
                "kind": "scrolls",
                "where": "#gamma",
                "text": "\\Gamma(\\alpha)",
                "content": 1035,
                "box": 701,
            }
        ],
    )
    assert page_findings("x.html", log, result) == [
        "x.html: network: request to https://unpkg.com/thebe@0.8.2/lib/index.js",
        "x.html: load: file:///b/_static/gone.js failed (net::ERR_FILE_NOT_FOUND)",
        "x.html: load: javascript error: SyntaxError: Identifier 'THEBE_JS_URL' has already "
        "been declared",
        "x.html: math: MathJax did not load (2 math elements)",
        "x.html: math: raw $...$: left raw: $x$",
        "x.html: image: did not load: ../_images/fig.png",
        "x.html: width: display math (8.1) in #gamma content scrolls (1035 px of content in a "
        '701 px box): "\\Gamma(\\alpha)"',
    ]


def test_main_without_pages_is_a_usage_error(tmp_path, capsys):
    assert main([str(tmp_path), "--links-only"]) == 2
    assert "no HTML pages" in capsys.readouterr().err


# -- Chromium: a two-page book, one page clean and one with every kind of problem ----------

BAD_PAGE = """<html><head>
<link rel="stylesheet" href="https://fonts.googleapis.com/css2?family=Roboto">
<script src="https://cdnjs.cloudflare.com/ajax/libs/require.js/2.3.4/require.min.js"></script>
</head><body><main><article class="bd-article" style="width: 600px">
<section id="model"><h1>Bad</h1>
<p>Raw $x^2$ here, and a price of $5 and $10.</p>
<img src="../_images/missing.png" alt="a missing figure">
<div style="width: 900px">a wide block</div>
</section></article></main></body></html>"""

CLEAN_PAGE = """<html><body><main><article class="bd-article" style="width: 600px">
<section id="clean"><h1>Clean</h1><p>Nothing to see; it costs $5.</p>
<img src="../_images/dot.png" alt="a dot"><a href="bad.html#model">the bad page</a>
</section></article></main></body></html>"""


def png(width: int = 2, height: int = 2) -> bytes:
    """A small grey PNG."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    rows = b"".join(b"\x00" + b"\x80" * width for _ in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(rows))
        + chunk(b"IEND", b"")
    )


@pytest.mark.skipif(find_chromium() is None, reason="no Chromium here")
def test_chromium_finds_network_math_image_and_width_problems(tmp_path):
    html = tmp_path / "html"
    (html / "book").mkdir(parents=True)
    (html / "_images").mkdir()
    (html / "_images" / "dot.png").write_bytes(png())
    (html / "book" / "bad.html").write_text(BAD_PAGE, encoding="utf-8")
    (html / "book" / "clean.html").write_text(CLEAN_PAGE, encoding="utf-8")
    shots = tmp_path / "screenshots"
    findings, timings = check_pages(
        html, ["book/clean.html", "book/bad.html"], shots, find_chromium(), "nothing"
    )
    bad = [line for line in findings if line.startswith("book/bad.html")]
    assert not [line for line in findings if line.startswith("book/clean.html")]
    assert (
        "book/bad.html: network: request to https://fonts.googleapis.com/css2?family=Roboto" in bad
    )
    assert any("network: request to https://cdnjs.cloudflare.com/" in line for line in bad)
    assert any(line.startswith("book/bad.html: math: raw $...$: Raw $x^2$") for line in bad)
    assert "book/bad.html: image: did not load: ../_images/missing.png" in bad
    assert any(
        "width: div in #model wider than the 600 px column (900 px)" in line for line in bad
    )
    assert findings[-1] == "search.html: search: the book has no search page"
    assert (shots / "book" / "clean.png").read_bytes()[:4] == b"\x89PNG"
    assert set(timings) == {"book/clean.html", "book/bad.html", "search.html?q=nothing"}


def test_without_chromium_and_root_the_check_stops_with_one_line(monkeypatch, tmp_path, capsys):
    import offline_check

    monkeypatch.setattr(offline_check, "find_chromium", lambda: None)
    monkeypatch.setattr(offline_check.os, "geteuid", lambda: 1000)
    write(tmp_path, "index.html", "<p>home</p>")
    assert main([str(tmp_path)]) == 2
    message = capsys.readouterr().err.strip()
    assert message.startswith("offline_check: chromium not found: install it")
    assert "\n" not in message
