"""Checks on the rendered book: what a reader sees, not what the notebooks contain.

Run on a built book::

    python tests/html_checks.py _build/html

It prints one line per problem, ``page: problem: excerpt``, and exits with 1 if
there is any (0 otherwise, 2 if the folder holds no pages). The checks, on the
text of each page's article (cell inputs and source code blocks excluded):

- ``repr``: a python-control or numpy repr in the text (``<TransferFunction>``,
  ``TransferFunction(...)``, ``StateSpace(...)``, ``array([[``, ``np.float64(``,
  ``dtype=``, a complex repr such as ``(-14.679-0j)``);
- ``negative zero``: ``-0``, ``-0.000``, ``−0.00`` (hyphen or Unicode minus), in
  prose, outputs or math;
- ``index column``: a table whose first column is an unnamed 0, 1, ..., n-1
  (a pandas index shown as data);
- ``image``: an ``<img>`` without alt text, or whose alt text is a file name;
- ``raw math``: ``$...$`` left in the text outside math elements (math that
  was not parsed and that MathJax will not render).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path, PurePosixPath

from bs4 import BeautifulSoup, NavigableString, Tag

__all__ = ["check_html", "check_tree", "main"]

#: python-control and numpy reprs.
REPR_PATTERNS = [
    (
        re.compile(
            r"<\s*(TransferFunction|StateSpace|FrequencyResponseData|NonlinearIOSystem|"
            r"InterconnectedSystem|LinearICSystem|TimeResponseData)\b"
        ),
        "python-control repr",
    ),
    (re.compile(r"\b(TransferFunction|StateSpace)\s*\("), "python-control repr"),
    (re.compile(r"<control\.[\w.]+"), "python-control repr"),
    (re.compile(r"\b(array|matrix)\(\s*\["), "numpy repr"),
    (re.compile(r"\bnp\.(float|int|complex|bool_?|str_)\d*\("), "numpy repr"),
    (re.compile(r"\bdtype\s*="), "numpy repr"),
    (
        re.compile(
            r"\(\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*[-+]\s*(\d+\.?\d*|\.\d+)(e[-+]?\d+)?j\s*\)"
        ),
        "complex repr",
    ),
]

#: A minus sign (hyphen-minus, Unicode minus, hyphen) before a zero that has no other digit.
NEGATIVE_ZERO = re.compile(r"(?<![\w)\].])[-\u2212\u2010]0(?:\.0*)?(?:e[-+]?\d+)?(?![\d.])")

#: ``$...$`` (or ``$$...$$``) with something math-like inside.
RAW_MATH = re.compile(r"\${1,2}[^$\s][^$]*?\${1,2}|\$\$")

IMAGE_FILE = re.compile(r"^[\w./\\-]+\.(png|jpe?g|svg|gif|webp|pdf)$", re.IGNORECASE)

#: Header texts of a first column that is only an index.
INDEX_HEADERS = {"", "index", "unnamed: 0"}

#: Pages that are not part of the book's content.
SKIPPED_PAGES = {"genindex.html", "search.html", "py-modindex.html"}


def _excerpt(text: str, start: int, end: int, width: int = 30) -> str:
    left = max(0, start - width)
    snippet = text[left : end + width]
    snippet = re.sub(r"\s+", " ", snippet).strip()
    return f"{'…' if left else ''}{snippet}{'…' if end + width < len(text) else ''}"


def _article(soup: BeautifulSoup) -> Tag:
    return soup.find("article") or soup.find("main") or soup.body or soup


def _is_source_code(tag: Tag) -> bool:
    """A cell input, or a code block written in the page's source (not an output)."""
    classes = tag.get("class") or []
    if "cell_input" in classes:
        return True
    if tag.name == "div" and any(c.startswith("highlight-") for c in classes):
        return tag.find_parent(class_="cell_output") is None and "output" not in classes
    return False


def _strip(article: Tag) -> None:
    for tag in article.find_all(["script", "style", "noscript"]):
        tag.decompose()
    for tag in article.find_all(_is_source_code):
        if not tag.decomposed:
            tag.decompose()
    for tag in article.select("a.headerlink"):
        tag.decompose()


def _is_math(node) -> bool:
    for parent in node.parents:
        classes = parent.get("class") or []
        if "math" in classes or parent.name in ("math", "mjx-container"):
            return True
    return False


def _is_code(node) -> bool:
    return any(parent.name in ("code", "kbd", "samp") for parent in node.parents) and not any(
        (parent.get("class") or []) and "output" in parent.get("class") for parent in node.parents
    )


def _text_problems(article: Tag) -> list[str]:
    problems = []
    text = article.get_text(" ")
    for pattern, what in REPR_PATTERNS:
        for match in pattern.finditer(text):
            problems.append(f"{what}: {_excerpt(text, match.start(), match.end())}")
    for match in NEGATIVE_ZERO.finditer(text):
        where = _excerpt(text, match.start(), match.end())
        problems.append(f"negative zero {match.group()!r}: {where}")
    outside = " ".join(
        str(node)
        for node in article.find_all(string=True)
        if isinstance(node, NavigableString) and not _is_math(node) and not _is_code(node)
    )
    for match in RAW_MATH.finditer(outside):
        problems.append(f"raw math: {_excerpt(outside, match.start(), match.end())}")
    return problems


def _cell_text(cell: Tag) -> str:
    return re.sub(r"\s+", " ", cell.get_text(" ")).strip()


def _table_problems(article: Tag) -> list[str]:
    problems = []
    for number, table in enumerate(article.find_all("table"), start=1):
        rows = table.find_all("tr")
        header_rows = [r for r in rows if r.find_parent("thead") is not None]
        body_rows = [r for r in rows if r.find_parent("thead") is None]
        if not header_rows and body_rows and not body_rows[0].find("td"):
            header_rows, body_rows = body_rows[:1], body_rows[1:]
        firsts = [row.find(["td", "th"]) for row in body_rows]
        if not firsts or any(cell is None for cell in firsts):
            continue
        values = [_cell_text(cell) for cell in firsts]
        if values != [str(i) for i in range(len(values))]:
            continue
        heads = [row.find(["td", "th"]) for row in header_rows]
        if all(h is None or _cell_text(h).casefold() in INDEX_HEADERS for h in heads):
            caption = table.find("caption")
            name = f" ({_cell_text(caption)[:40]})" if caption else ""
            problems.append(
                f"index column: table {number}{name} starts with a bare 0..{len(values) - 1} index"
            )
    return problems


def _image_problems(soup: BeautifulSoup) -> list[str]:
    problems = []
    for img in soup.find_all("img"):
        src = img.get("src", "")
        alt = img.get("alt")
        name = PurePosixPath(src).name
        if alt is None or not alt.strip():
            problems.append(f"image: no alt text: {src}")
        elif alt.strip() in (src, name) or IMAGE_FILE.match(alt.strip()):
            problems.append(f"image: alt text is a file name: {alt.strip()}")
    return problems


def check_html(html: str, page: str = "page.html") -> list[str]:
    """Problems of one rendered page, one line each.

    Parameters
    ----------
    html : str
        The page's HTML.
    page : str, default "page.html"
        Its name, put at the start of each line.

    Returns
    -------
    list of str
        ``"page: problem: excerpt"`` lines; empty if the page is clean.
    """
    soup = BeautifulSoup(html, "html.parser")
    problems = _image_problems(soup)
    article = _article(soup)
    _strip(article)
    problems += _table_problems(article)
    problems += _text_problems(article)
    return [f"{page}: {problem}" for problem in problems]


def check_tree(root) -> list[str]:
    """Problems of every page of a built book.

    Parameters
    ----------
    root : str or pathlib.Path
        The HTML output folder (``_build/html``).

    Returns
    -------
    list of str
        One line per problem, pages in path order.

    Raises
    ------
    FileNotFoundError
        If ``root`` holds no HTML page.
    """
    root = Path(root)
    pages = [
        path
        for path in sorted(root.rglob("*.html"))
        if not any(part.startswith("_") for part in path.relative_to(root).parts)
        and path.name not in SKIPPED_PAGES
    ]
    if not pages:
        raise FileNotFoundError(f"no HTML pages in {root}")
    problems = []
    for path in pages:
        page = path.relative_to(root).as_posix()
        problems += check_html(path.read_text(encoding="utf-8"), page)
    return problems


def main(argv: list[str] | None = None) -> int:
    """Command line: ``python tests/html_checks.py _build/html``.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``): the HTML folder.

    Returns
    -------
    int
        0 if clean, 1 if there are problems, 2 on a usage error.
    """
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python tests/html_checks.py HTML_DIR", file=sys.stderr)
        return 2
    try:
        problems = check_tree(argv[0])
    except FileNotFoundError as error:
        print(f"html_checks: {error}", file=sys.stderr)
        return 2
    for problem in problems:
        print(problem)
    if problems:
        print(f"html_checks: {len(problems)} problem(s)", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
