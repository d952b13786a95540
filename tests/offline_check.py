"""Checks that the built book renders completely with no network, in headless Chromium.

Run on a built book::

    python tests/offline_check.py _build/html

Chromium (Debian's ``chromium``) is driven through its DevTools protocol over a pipe
(``--remote-debugging-pipe``: NUL-separated JSON on file descriptors 3 and 4), so no
Python package beyond the standard library is needed. If ``chromium`` is missing and we
run as root, it is installed with ``apt-get``; otherwise the check stops with one line.

Every page is loaded from ``file://`` with the network shut: a proxy that refuses every
connection, a host resolver that resolves nothing, and DevTools' offline emulation. Each
page is checked for:

- ``network``: a request that leaves ``file://`` (or ``data:``/``blob:``), blocked or not;
- ``load``: a local file (script, style sheet, image, font) that failed to load, and
  uncaught JavaScript errors;
- ``math``: MathJax did not load, a math element without MathJax output, a MathJax error,
  or raw ``$...$``, ``\\(...\\)``, ``\\[...\\]``, ``\\begin{...}`` left in the text;
- ``image``: an image that did not load (``naturalWidth`` is 0);
- ``width``: at a 1400 px wide window, an element wider than the content column, or
  whose content is wider than its box (it scrolls or is cut off), or a page that scrolls
  sideways;
- ``search``: the search page finds no result for a word of the book;
- ``link``: an internal link (``href``/``src`` to a local file or ``#anchor``) whose
  file or anchor does not exist (a static check of the HTML, no browser needed);
- ``toc``: a chapter of ``_toc.yml`` without its page.

A screenshot of each page goes to ``_build/screenshots/<page>.png`` (next to the HTML
folder). The script prints one line per finding, ``page: kind: detail``, then a one-line
summary, and exits with 1 if there is any finding, 0 otherwise, 2 on a usage error or
when Chromium cannot be had.
"""

from __future__ import annotations

import argparse
import os
import queue
import re
import shutil
import subprocess
import sys
import threading
import time
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

from offline_browser import (
    PAGE_JS,
    PAGE_TIMEOUT,
    SEARCH_JS,
    CDPError,
    Chromium,
    PageRun,
)

__all__ = [
    "Chromium",
    "check_links",
    "find_raw_math",
    "main",
    "page_findings",
    "pages_to_check",
    "toc_pages",
]

#: URL schemes that do not leave the machine.
LOCAL_SCHEMES = {"file", "data", "blob", "about", "chrome", "devtools"}
#: A word the search page must find.
SEARCH_WORD = "pendulum"

# Raw TeX left in rendered text. ``$...$`` follows pandoc's rule: the opening ``$`` is
# followed by a non-space, the closing one follows a non-space and is not followed by a
# digit (so "$5 and $10" is not math).
RAW_MATH = [
    (re.compile(r"\$\$.*?\$\$|\$\$", re.S), "$$"),
    (re.compile(r"(?<![\\$])\$(?=[^\s$])(?:[^$\n]*?[^\s\\$])?\$(?![\d$])"), "$...$"),
    (re.compile(r"\\\(.*?\\\)|\\\(|\\\)", re.S), "\\(...\\)"),
    (re.compile(r"\\\[.*?\\\]|\\\[|\\\]", re.S), "\\[...\\]"),
    (re.compile(r"\\begin\{[a-zA-Z*]+\}"), "\\begin{...}"),
]


def find_raw_math(text: str, width: int = 30) -> list[str]:
    """Raw TeX delimiters left in rendered text.

    Parameters
    ----------
    text : str
        Text a reader sees (code, and MathJax output, excluded).
    width : int, default 30
        Characters of context either side of each hit.

    Returns
    -------
    list of str
        ``"<delimiter>: <excerpt>"`` for each hit, in text order; empty if none.
    """
    hits = []
    for pattern, what in RAW_MATH:
        for match in pattern.finditer(text):
            left = max(0, match.start() - width)
            excerpt = re.sub(r"\s+", " ", text[left : match.end() + width]).strip()
            hits.append((match.start(), f"raw {what}: {excerpt}"))
    return [hit for _, hit in sorted(hits)]


# --------------------------------------------------------------------------------------
# Pages


def toc_pages(toc_file: Path) -> list[str]:
    """The pages of a Jupyter Book ``_toc.yml``, as built HTML paths.

    Parameters
    ----------
    toc_file : pathlib.Path
        The ``_toc.yml`` (``root``, ``chapters``, ``parts``, ``sections`` keys).

    Returns
    -------
    list of str
        ``"book/01_pendulum.html"``-like paths, relative to the HTML folder, in toc order.
    """
    import yaml

    data = yaml.safe_load(toc_file.read_text(encoding="utf-8")) or {}
    files: list[str] = []

    def walk(node) -> None:
        if isinstance(node, dict):
            for key in ("root", "file"):
                if isinstance(node.get(key), str):
                    files.append(node[key])
            for key in ("parts", "chapters", "sections"):
                for child in node.get(key) or []:
                    walk(child)
        elif isinstance(node, list):
            for child in node:
                walk(child)

    walk(data)
    pages = []
    for name in files:
        stem = re.sub(r"\.(md|ipynb|rst)$", "", name)
        pages.append(f"{stem}.html")
    return pages


def _is_content(path: Path, root: Path) -> bool:
    return not any(part.startswith("_") for part in path.relative_to(root).parts)


def pages_to_check(root: Path, toc_file: Path | None) -> tuple[list[str], list[str]]:
    """The pages to load: the toc's chapters first, then every other page of the book.

    Parameters
    ----------
    root : pathlib.Path
        The HTML folder.
    toc_file : pathlib.Path or None
        The book's ``_toc.yml``; None to take only the pages found.

    Returns
    -------
    pages : list of str
        Paths relative to ``root`` that exist, toc order first.
    findings : list of str
        A ``toc`` finding for each chapter of the toc without its page.
    """
    findings = []
    pages: list[str] = []
    if toc_file is not None:
        for page in toc_pages(toc_file):
            if (root / page).is_file():
                pages.append(page)
            else:
                findings.append(f"{page}: toc: chapter listed in {toc_file.name} was not built")
    for path in sorted(root.rglob("*.html")):
        page = path.relative_to(root).as_posix()
        if _is_content(path, root) and page not in pages:
            pages.append(page)
    return pages, findings


# --------------------------------------------------------------------------------------
# Internal links (static)


class _LinkParser(HTMLParser):
    """Collects ids (and ``<a name>``), links, and a meta refresh target of one page."""

    LINK_ATTRS = {
        "a": "href",
        "area": "href",
        "link": "href",
        "img": "src",
        "script": "src",
        "iframe": "src",
        "source": "src",
        "video": "src",
        "audio": "src",
        "embed": "src",
        "object": "data",
    }

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs) -> None:
        attrs = dict(attrs)
        if attrs.get("id"):
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("name"):
            self.ids.add(attrs["name"])
        name = self.LINK_ATTRS.get(tag)
        if name and attrs.get(name):
            if not (tag == "link" and attrs.get("rel") in ("preconnect", "dns-prefetch")):
                self.links.append(attrs[name].strip())
        if tag == "meta" and (attrs.get("http-equiv") or "").lower() == "refresh":
            match = re.search(r"url\s*=\s*['\"]?([^'\"]+)", attrs.get("content") or "", re.I)
            if match:
                self.links.append(match.group(1).strip())


def _parse(path: Path, cache: dict) -> _LinkParser:
    if path not in cache:
        parser = _LinkParser()
        parser.feed(path.read_text(encoding="utf-8", errors="replace"))
        parser.close()
        cache[path] = parser
    return cache[path]


def check_links(root) -> list[str]:
    """Internal links of every page whose file or anchor does not exist.

    Parameters
    ----------
    root : str or pathlib.Path
        The HTML folder (``_build/html``).

    Returns
    -------
    list of str
        ``"page: link: broken <url> (why)"`` lines, pages in path order; empty if none.
    """
    root = Path(root).resolve()
    cache: dict = {}
    findings = []
    for path in sorted(root.rglob("*.html")):
        if not _is_content(path, root):
            continue
        page = path.relative_to(root).as_posix()
        seen = set()
        for url in _parse(path, cache).links:
            if url in seen:
                continue
            seen.add(url)
            problem = _link_problem(path, url, root, cache)
            if problem:
                findings.append(f"{page}: link: broken {url} ({problem})")
    return findings


def _link_problem(page: Path, url: str, root: Path, cache: dict) -> str | None:
    parts = urlsplit(url)
    if parts.scheme or url.startswith("//") or not url:
        return None  # external (or empty): not ours to resolve
    target = page
    if parts.path:
        target = (page.parent / unquote(parts.path)).resolve()
        if root not in target.parents and target != root:
            return "leaves the book folder"
        if target.is_dir():
            target = target / "index.html"
        if not target.is_file():
            return f"no file {target.relative_to(root).as_posix()}"
    fragment = unquote(parts.fragment)
    if fragment and fragment != "top" and target.suffix == ".html":
        if fragment not in _parse(target, cache).ids:
            return f"no id {fragment!r} in {target.relative_to(root).as_posix()}"
    return None


# --------------------------------------------------------------------------------------
# Chromium over the DevTools protocol (pipe transport)


def find_chromium() -> str | None:
    """Path of a Chromium binary (``$CHROMIUM`` first), or None."""
    for name in (os.environ.get("CHROMIUM"), "chromium", "chromium-browser", "google-chrome"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def ensure_chromium() -> str:
    """Chromium's path, installing Debian's ``chromium`` with apt-get when missing and root.

    Returns
    -------
    str
        The binary's path.

    Raises
    ------
    RuntimeError
        With a one-line message if Chromium is missing and cannot be installed.
    """
    found = find_chromium()
    if found:
        return found
    if os.geteuid() != 0 or not shutil.which("apt-get"):
        raise RuntimeError(
            "chromium not found: install it (as root: apt-get update && apt-get install -y "
            "chromium) or set CHROMIUM to its path"
        )
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    print("offline_check: installing chromium with apt-get", file=sys.stderr)
    for command in (["apt-get", "update"], ["apt-get", "install", "-y", "chromium"]):
        result = subprocess.run(command, env=env, capture_output=True, text=True)
        if result.returncode != 0:
            last = (result.stderr.strip().splitlines() or ["?"])[-1]
            raise RuntimeError(f"{' '.join(command)} failed: {last}")
    found = find_chromium()
    if not found:
        raise RuntimeError("apt-get install -y chromium ran but no chromium is on PATH")
    return found


def _local(url: str) -> bool:
    return urlsplit(url).scheme.lower() in LOCAL_SCHEMES


def page_findings(page: str, log: dict, result: dict | None) -> list[str]:
    """The finding lines of one page, from what Chromium logged and what the page measured.

    Parameters
    ----------
    page : str
        The page's name, put at the start of each line.
    log : dict
        :meth:`PageRun.load`'s log: ``requests``, ``failed``, ``errors``, ``loaded``.
    result : dict or None
        What ``PAGE_JS`` returned (None if it did not run): ``mathjax``,
        ``math_elements``, ``unrendered``, ``merrors``, ``texts``, ``images``, ``fonts``,
        ``wide``, ``page_scroll``.

    Returns
    -------
    list of str
        ``"page: kind: detail"`` lines; empty if the page is clean.
    """
    findings = []
    for url in dict.fromkeys(log["requests"]):
        if not _local(url):
            findings.append(f"{page}: network: request to {url}")
    for url, error in dict.fromkeys(log["failed"]):
        if _local(url):
            findings.append(f"{page}: load: {url} failed ({error})")
    for error in dict.fromkeys(log["errors"]):
        findings.append(f"{page}: load: javascript error: {error.splitlines()[0]}")
    if not log["loaded"]:
        findings.append(f"{page}: load: no load event in {PAGE_TIMEOUT:g} s")
    if result is None:
        return findings
    if result["math_elements"] and not result["mathjax"]:
        count = result["math_elements"]
        findings.append(f"{page}: math: MathJax did not load ({count} math elements)")
    for excerpt in result["unrendered"]:
        findings.append(f"{page}: math: not rendered: {excerpt}")
    for message in result["merrors"]:
        findings.append(f"{page}: math: MathJax error: {message}")
    for text in result["texts"]:
        for hit in find_raw_math(text):
            findings.append(f"{page}: math: {hit}")
    for src in result["images"]:
        findings.append(f"{page}: image: did not load: {src}")
    for family in result["fonts"]:
        findings.append(f"{page}: load: font {family!r} did not load")
    for item in result["wide"]:
        where = f" in {item['where']}" if item["where"] else ""
        content, box = item["content"], item["box"]
        if item["kind"] == "wider":
            detail = f"wider than the {box} px column ({content} px)"
        else:
            detail = f"content {item['kind']} ({content} px of content in a {box} px box)"
        findings.append(f'{page}: width: {item["what"]}{where} {detail}: "{item["text"]}"')
    if result["page_scroll"]:
        wide = result["page_scroll"]
        findings.append(f"{page}: width: the page scrolls sideways ({wide} px wide)")
    return findings


def _redirect(path: Path) -> bool:
    head = path.read_text(encoding="utf-8", errors="replace")[:3000].lower()
    return 'http-equiv="refresh"' in head and "<article" not in head


def _check_one(tab: PageRun, root: Path, page: str, shots: Path) -> list[str]:
    findings = []
    log = tab.load((root / page).as_uri())
    result = None
    if log["loaded"]:
        try:
            result = tab.evaluate(PAGE_JS)
            tab.screenshot(shots / Path(page).with_suffix(".png"), result["height"])
        except CDPError as error:
            findings.append(f"{page}: load: {error}")
    tab.drain(log)
    return page_findings(page, log, result) + findings


def _check_search(tab: PageRun, root: Path, word: str, shots: Path) -> list[str]:
    if not (root / "search.html").is_file():
        return ["search.html: search: the book has no search page"]
    log = tab.load((root / "search.html").as_uri() + f"?q={word}")
    found = {"results": 0, "status": "the page did not load"}
    if log["loaded"]:
        found = tab.evaluate(SEARCH_JS)
        tab.screenshot(shots / "search-results.png", 0)
    tab.drain(log)
    findings = page_findings(f"search.html?q={word}", log, None)
    if not found["results"]:
        findings.append(f"search.html: search: no result for {word!r} ({found['status']})")
    return findings


def check_pages(root: Path, pages: list[str], shots: Path, binary: str, word: str, jobs: int = 1):
    """Load every page in Chromium, check it and take its screenshot; then search.

    Parameters
    ----------
    root : pathlib.Path
        The HTML folder.
    pages : list of str
        Pages to load, relative to ``root``; meta-refresh pages are skipped
        (:func:`check_links` checks their target).
    shots : pathlib.Path
        Screenshot folder: ``<page>.png`` (same sub-folders), and ``search-results.png``.
    binary : str
        Chromium's path.
    word : str
        A word the search page must find.
    jobs : int, default 1
        Tabs working at once (on 2 cores, 2 tabs are slower than one: rendering is CPU-bound).

    Returns
    -------
    findings : list of str
        One line per finding, in page order.
    timings : dict
        Seconds per page.
    """
    todo: queue.Queue = queue.Queue()
    for page in pages:
        if not _redirect(root / page):
            todo.put(page)
    results: dict[str, list[str]] = {}
    timings: dict[str, float] = {}
    browser = Chromium(binary)

    def work(tab: PageRun) -> None:
        while True:
            try:
                page = todo.get_nowait()
            except queue.Empty:
                return
            start = time.monotonic()
            try:
                results[page] = _check_one(tab, root, page, shots)
            except CDPError as error:
                results[page] = [f"{page}: load: {error}"]
            timings[page] = time.monotonic() - start

    try:
        try:
            tabs = [PageRun(browser) for _ in range(max(1, jobs))]
        except CDPError as error:
            raise CDPError(f"chromium did not start ({error}): {browser.log_tail()}") from None
        threads = [threading.Thread(target=work, args=(tab,)) for tab in tabs]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        start = time.monotonic()
        search = _check_search(tabs[0], root, word, shots)
        timings["search.html?q=" + word] = time.monotonic() - start
    finally:
        browser.close()
    findings = [line for page in pages for line in results.get(page, [])]
    return findings + search, timings


def main(argv: list[str] | None = None) -> int:
    """Command line: ``python tests/offline_check.py _build/html``.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 if clean, 1 if there are findings, 2 on a usage error or without Chromium.
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("html", type=Path, help="the built HTML folder (_build/html)")
    parser.add_argument("--toc", type=Path, help="the book's _toc.yml (default: found)")
    parser.add_argument("--screenshots", type=Path, help="default: HTML/../screenshots")
    parser.add_argument("--search-word", default=SEARCH_WORD)
    parser.add_argument("--jobs", type=int, default=1, help="tabs at once (default 1)")
    parser.add_argument("--links-only", action="store_true", help="only the static link check")
    args = parser.parse_args(argv)
    root = args.html.resolve()
    if not (root / "index.html").is_file() and not any(root.glob("**/*.html")):
        print(f"offline_check: no HTML pages in {args.html}", file=sys.stderr)
        return 2
    toc = args.toc
    if toc is None:
        for candidate in (Path("_toc.yml"), root.parent.parent / "_toc.yml"):
            if candidate.is_file():
                toc = candidate
                break
    start = time.monotonic()
    pages, findings = pages_to_check(root, toc)
    findings += check_links(root)
    timings: dict[str, float] = {}
    if not args.links_only:
        try:
            binary = ensure_chromium()
        except RuntimeError as error:
            print(f"offline_check: {error}", file=sys.stderr)
            return 2
        shots = (args.screenshots or root.parent / "screenshots").resolve()
        if shots.is_dir():
            for old in shots.rglob("*.png"):
                old.unlink()
        try:
            found, timings = check_pages(root, pages, shots, binary, args.search_word, args.jobs)
        except CDPError as error:
            print(f"offline_check: {error}", file=sys.stderr)
            return 2
        findings += found
    for finding in findings:
        print(finding, flush=True)
    slowest = max(timings.items(), key=lambda item: item[1], default=("-", 0.0))
    print(
        f"offline_check: {len(findings)} finding(s) on {len(pages)} page(s) "
        f"in {time.monotonic() - start:.1f} s (slowest {slowest[0]} {slowest[1]:.1f} s)"
        + ("" if args.links_only else f"; screenshots in {shots}"),
        flush=True,
    )
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
