"""The book's citations in the author-year form its HTML prints.

``{cite:p}`milidoni2024``` prints "[Milidoni and Nobili, 2024]" and
``{cite:t}`podlubny1999``` "Podlubny [1999]" in the book (sphinxcontrib-bibtex,
``bibtex_reference_style: author_year``); three authors or more are "Khalil
et al.". The handouts print the same from the ``.bib`` files of ``_config.yml``
with a reader of the few BibTeX fields it needs (``author``, ``editor``,
``year``) and of TeX's accents in names.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Reference", "read_bibliography", "citation_text"]

#: TeX accent command -> Unicode combining character.
_ACCENTS = {
    "'": "\u0301",
    "`": "\u0300",
    "^": "\u0302",
    '"': "\u0308",
    "~": "\u0303",
    "=": "\u0304",
    ".": "\u0307",
    "c": "\u0327",
    "v": "\u030c",
    "u": "\u0306",
    "H": "\u030b",
    "k": "\u0328",
}
#: TeX commands for letters.
_LETTERS = {"AA": "Å", "aa": "å", "o": "ø", "O": "Ø", "ss": "ß", "l": "ł", "L": "Ł", "i": "ı"}
_ACCENT = re.compile(r"\\([`'^\"~=.]|[cvuHk](?=[{\s]))\s*(?:\{(\\?\w)\}|(\\?\w))")
_LETTER = re.compile(r"\\(AA|aa|ss|O|o|L|l|i)(?![A-Za-z])")
_ENTRY = re.compile(r"@(?P<type>\w+)\s*\{\s*(?P<key>[^,\s]+)\s*,", re.S)
_FIELD = re.compile(r"(?P<name>\w+)\s*=\s*")


@dataclass(frozen=True)
class Reference:
    """One bibliography entry, as far as a citation needs it.

    Attributes
    ----------
    key : str
        The BibTeX key, e.g. ``"milidoni2024"``.
    names : tuple of str
        The authors' (or editors') last names.
    year : str
        The year as written.
    """

    key: str
    names: tuple
    year: str

    @property
    def authors(self) -> str:
        """The authors as cited: ``A``, ``A and B``, or ``A et al.``."""
        if len(self.names) > 2:
            return f"{self.names[0]} et al."
        return " and ".join(self.names) or self.key


def _tex_to_text(text: str) -> str:
    """TeX accents and letters as Unicode; braces removed."""
    text = _ACCENT.sub(
        lambda m: (m.group(2) or m.group(3)).lstrip("\\") + _ACCENTS[m.group(1)], text
    )
    text = _LETTER.sub(lambda m: _LETTERS[m.group(1)], text)
    text = text.replace("{", "").replace("}", "").replace("~", "\u00a0")
    return unicodedata.normalize("NFC", " ".join(text.split()))


def _value(text: str, start: int) -> tuple[str, int]:
    """A field's value at ``start``: ``{...}`` (nested), ``"..."`` or a bare word."""
    if text[start] == "{":
        depth = 0
        for i in range(start, len(text)):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            if depth == 0:
                return text[start + 1 : i], i + 1
        return text[start + 1 :], len(text)
    if text[start] == '"':
        end = text.find('"', start + 1)
        end = len(text) if end < 0 else end
        return text[start + 1 : end], end + 1
    match = re.match(r"[^,}\s]*", text[start:])
    return match.group(0), start + match.end()


def _fields(body: str) -> dict[str, str]:
    fields = {}
    position = 0
    while match := _FIELD.search(body, position):
        value, position = _value(body, match.end())
        fields[match["name"].lower()] = value
    return fields


def _last_name(name: str) -> str:
    """The last name of ``"Last, First"`` or ``"First Last"`` (a braced name as it is)."""
    name = name.strip()
    if name.startswith("{") and name.endswith("}") and "," not in name[1:-1]:
        return _tex_to_text(name)
    if "," in name:
        return _tex_to_text(name.split(",")[0])
    return _tex_to_text(name.split()[-1]) if name.split() else ""


def _split_names(value: str) -> list[str]:
    """BibTeX's ``and`` between names, at brace depth 0 only."""
    names, depth, start = [], 0, 0
    for match in re.finditer(r"[{}]|\sand\s", value):
        token = match.group(0)
        if token in "{}":
            depth += 1 if token == "{" else -1
        elif depth == 0:
            names.append(value[start : match.start()])
            start = match.end()
    names.append(value[start:])
    return [n for n in names if n.strip()]


def read_bibliography(paths: list[Path]) -> dict[str, Reference]:
    """The entries of BibTeX files, by key.

    Parameters
    ----------
    paths : list of pathlib.Path
        The ``.bib`` files; missing ones are skipped.

    Returns
    -------
    dict
        ``key -> Reference``.
    """
    references = {}
    for path in map(Path, paths):
        if not path.is_file():
            continue
        text = path.read_text(encoding="utf-8")
        matches = list(_ENTRY.finditer(text))
        for match, following in zip(matches, [*matches[1:], None], strict=True):
            if match["type"].lower() in ("comment", "preamble", "string"):
                continue
            body = text[match.end() : following.start() if following else len(text)]
            fields = _fields(body)
            people = fields.get("author") or fields.get("editor") or ""
            names = tuple(_last_name(n) for n in _split_names(people))
            references[match["key"]] = Reference(match["key"], names, fields.get("year", ""))
    return references


def citation_text(keys: str, references: dict[str, Reference], textual: bool = False) -> str:
    """What a ``{cite:p}`` (or, with ``textual``, ``{cite:t}``) role prints in the book.

    Parameters
    ----------
    keys : str
        The role's content: keys separated by commas.
    references : dict
        ``key -> Reference`` (:func:`read_bibliography`).
    textual : bool
        ``{cite:t}``: "Podlubny [1999]" instead of "[Podlubny, 1999]".

    Returns
    -------
    str
        The citation; an unknown key prints as ``[key]``.
    """
    parts = []
    for key in (k.strip() for k in keys.split(",") if k.strip()):
        ref = references.get(key)
        if ref is None:
            parts.append(f"[{key}]" if textual else key)
        elif textual:
            parts.append(f"{ref.authors} [{ref.year}]")
        else:
            parts.append(f"{ref.authors}, {ref.year}")
    return ", ".join(parts) if textual else "[" + "; ".join(parts) + "]"
