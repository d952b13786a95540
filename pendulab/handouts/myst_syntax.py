"""The MyST block syntax the book's markdown uses, split into lines, code fences and directives.

Only as much of MyST as the handouts need to rewrite it as plain markdown
(:mod:`~pendulab.handouts.plain_markdown`) and to number its targets
(:mod:`~pendulab.handouts.targets`): directives fenced with backticks or colons
(```` ```{name} argument ```` ... ```` ``` ````), their ``:key: value`` (or
``---`` YAML) options, plain code fences (kept verbatim), ``(label)=``
targets, ATX headings and inline roles (``{name}`content```).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

__all__ = [
    "Directive",
    "CodeFence",
    "HEADING",
    "TARGET",
    "ROLE",
    "parse_blocks",
    "split_target",
]

#: A directive's opening fence: ```` ```{name} argument ```` or ``:::{name} argument``.
_DIRECTIVE = re.compile(
    r"^(?P<indent>[ \t]*)(?P<fence>`{3,}|:{3,})\{(?P<name>[A-Za-z][\w:.+-]*)\}"
    r"[ \t]*(?P<argument>.*?)[ \t]*$"
)
#: A plain code fence: ```` ```python ```` or ``~~~``.
_FENCE = re.compile(r"^(?P<indent>[ \t]*)(?P<fence>`{3,}|~{3,})(?P<info>.*)$")
_OPTION = re.compile(r"^[ \t]*:(?P<key>[\w-]+):(?:[ \t]+(?P<value>.*?))?[ \t]*$")
_YAML_OPTION = re.compile(r"^[ \t]*(?P<key>[\w-]+)[ \t]*:[ \t]*(?P<value>.*?)[ \t]*$")

#: A MyST target line, ``(label)=``.
TARGET = re.compile(r"^[ \t]*\((?P<label>[^()\s]+)\)=[ \t]*$")
#: An ATX heading, ``## Title``.
HEADING = re.compile(r"^(?P<hashes>#{1,6})[ \t]+(?P<title>.*?)(?:[ \t]+#+)?[ \t]*$")
#: An inline role ``{name}`content``` or a code span (kept as it is): group ``role`` tells.
ROLE = re.compile(
    r"\{(?P<role>[A-Za-z][\w:.+-]*)\}`(?P<content>[^`]*)`|(?P<code>`+)[^`].*?(?P=code)"
)
_EXPLICIT = re.compile(r"^(?P<text>.*?)\s*<(?P<target>[^<>]+)>$", re.S)


@dataclass
class Directive:
    """A MyST directive: ```` ```{name} argument ````, options, body.

    Attributes
    ----------
    name : str
        The directive's name, e.g. ``"exercise"``.
    argument : str
        The rest of the opening line (a title, a label, a path).
    options : dict
        ``:key: value`` options; a flag has the value ``""``.
    body : list of str
        The content lines, without the directive's indentation.
    indent : str
        The indentation of the opening line (inside a list item, say).
    """

    name: str
    argument: str = ""
    options: dict = field(default_factory=dict)
    body: list = field(default_factory=list)
    indent: str = ""


@dataclass
class CodeFence:
    """A plain fenced code block, kept verbatim (no roles are read inside it).

    Attributes
    ----------
    lines : list of str
        Its lines, fences included.
    """

    lines: list


def _closes(line: str, char: str, length: int) -> bool:
    """Whether ``line`` is a closing fence of at least ``length`` ``char``."""
    stripped = line.strip()
    return len(stripped) >= length and set(stripped) == {char}


def _dedent(line: str, indent: str) -> str:
    return line[len(indent) :] if line.startswith(indent) else line.lstrip()


def _split_options(body: list[str]) -> tuple[dict, list[str]]:
    """A directive's options (``:key: value`` lines or a ``---`` YAML block) and its content."""
    options: dict[str, str] = {}
    start = 0
    if body and body[0].strip() == "---":
        end = next((i for i in range(1, len(body)) if body[i].strip() == "---"), None)
        if end is not None:
            for line in body[1:end]:
                match = _YAML_OPTION.match(line)
                if match:
                    options[match["key"]] = match["value"].strip("'\"")
            start = end + 1
    else:
        while start < len(body) and (match := _OPTION.match(body[start])):
            options[match["key"]] = match["value"] or ""
            start += 1
    content = body[start:]
    if start and content and not content[0].strip():
        content = content[1:]
    return options, content


def parse_blocks(lines: list[str]) -> list:
    """Split markdown lines into text lines, :class:`CodeFence` and :class:`Directive` blocks.

    Parameters
    ----------
    lines : list of str
        A markdown cell's lines.

    Returns
    -------
    list
        In order: ``str`` for a line of text, :class:`CodeFence` for a plain code
        block, :class:`Directive` for a directive (its body is not parsed: call
        this again on ``body`` for nested directives). An unclosed fence runs to
        the end, as in CommonMark.
    """
    blocks: list = []
    i = 0
    while i < len(lines):
        line = lines[i]
        directive = _DIRECTIVE.match(line)
        fence = None if directive else _FENCE.match(line)
        if fence and fence["fence"][0] == "`" and "`" in fence["info"]:
            fence = None  # not a fence: a backtick fence's info string has no backticks
        if not (directive or fence):
            blocks.append(line)
            i += 1
            continue
        match = directive or fence
        char, length = match["fence"][0], len(match["fence"])
        end = next(
            (j for j in range(i + 1, len(lines)) if _closes(lines[j], char, length)), len(lines)
        )
        if fence:
            blocks.append(CodeFence(lines[i : end + 1]))
        else:
            indent = directive["indent"]
            options, body = _split_options([_dedent(x, indent) for x in lines[i + 1 : end]])
            name, argument = directive["name"], directive["argument"]
            blocks.append(Directive(name, argument, options, body, indent))
        i = end + 1
    return blocks


def split_target(content: str) -> tuple[str, str]:
    """A role's content as ``(text, target)``: ``"Chapter %s <ch-plant>"`` or just a target.

    Parameters
    ----------
    content : str
        What is between the role's backticks.

    Returns
    -------
    text : str
        The explicit text, ``""`` if none.
    target : str
        The label (or key, or path).
    """
    match = _EXPLICIT.match(content.strip())
    if match:
        return match["text"], match["target"].strip()
    return "", content.strip()
