"""The printable handout: one self-contained HTML file without TeX, a PDF with it."""

from __future__ import annotations

from html.parser import HTMLParser

import pytest
from handout_book import REAL_BOOK

from pendulab.handouts.coursework import make_handout, read_book, write_handouts
from pendulab.handouts.printable import MATHJAX, html_handout, tex_available


class _References(HTMLParser):
    """Every ``src``/``href``/``data`` attribute and CSS ``url(...)``: (tag, attribute, value)."""

    def __init__(self):
        super().__init__()
        self.found: list[tuple[str, str, str]] = []
        self.in_style = False
        self.texts: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.in_style = tag == "style"
        for name, value in attrs:
            if name in ("src", "href", "data", "srcset", "poster") and value:
                self.found.append((tag, name, value))
            if name == "style" and value and "url(" in value:
                self.found.append((tag, name, value.split("url(", 1)[1]))

    def handle_endtag(self, tag):
        self.in_style = False

    def handle_data(self, data):
        if self.in_style and "url(" in data:
            self.found += [("style", "url", part) for part in data.split("url(")[1:]]
        self.texts.append(data)


def external_references(html: str) -> list[tuple[str, str]]:
    """What a browser would fetch: every reference that is not inline, except ``<a href>``."""
    parser = _References()
    parser.feed(html)
    loads = []
    for tag, name, value in parser.found:
        value = value.strip().strip("'\"")
        if value.startswith(("data:", "#")) or (tag == "a" and name == "href"):
            continue  # inline, or a plain link in the text
        loads.append((tag, value[:80]))
    return loads


@pytest.fixture
def alpha(book):
    handout = make_handout(read_book(book), read_book(book).chapters[0])
    return handout.printable


def test_the_html_is_self_contained(alpha, tmp_path):
    mathjax = tmp_path / "tex-svg.js"
    mathjax.write_text("window.FAKE_MATHJAX = 1;")
    html = html_handout(alpha, "Alpha", mathjax)
    assert external_references(html) == []
    assert "<script src" not in html and 'rel="stylesheet"' not in html
    assert "data:image/png;base64," in html  # the figure, inlined
    assert "window.FAKE_MATHJAX = 1;" in html and "handout-note" not in html.split("<main>")[1]
    assert "cdnjs" not in html and "require.js" not in html and "mermaid" not in html


def test_without_mathjax_the_math_stays_tex_and_the_page_says_so(alpha, tmp_path):
    html = html_handout(alpha, "Alpha", tmp_path / "missing.js")
    assert external_references(html) == []
    assert "shown as TeX source" in html and "y = k x" in html


def test_the_html_hides_the_books_hidden_inputs_and_the_prompts(alpha):
    html = html_handout(alpha, "Alpha")
    assert "gain = 2.5" not in html  # a remove-input cell
    assert "YOUR CODE HERE" in html and "Exercise" in html
    assert "In&nbsp;[" not in html and "In [" not in html
    assert "<title>Alpha</title>" in html


def test_a_real_chapters_html_is_self_contained(tmp_path):
    book = read_book(REAL_BOOK)
    handout = make_handout(book, book.chapters[0])
    html = html_handout(handout.printable, "chapter", REAL_BOOK / MATHJAX)
    assert external_references(html) == []
    assert html.count("data:image/png;base64,") >= 1


@pytest.mark.skipif(not tex_available(), reason="needs xelatex and pandoc (not installed)")
def test_with_tex_the_handout_is_a_pdf(book, tmp_path):
    written = write_handouts(tmp_path, [1], book_dir=book)  # "auto": a PDF, since TeX is here
    assert written[1].name == "01_alpha.pdf"
    assert written[1].read_bytes().startswith(b"%PDF")
