"""The book's MyST as plain markdown, readable in JupyterLab or VS Code without extensions.

What is converted, and why (a handout is read outside Sphinx, where MyST is
printed as it is written):

* sphinx-exercise's ``{exercise}`` becomes **Exercise 2.1** and its statement;
  ``{solution-start}`` **Solution to Exercise 2.1** (**Your solution to ...** in
  the student's copy), ``{solution-end}`` nothing, a non-gated ``{solution}``
  its heading and body (in the student's copy the body is a solution, so it is
  replaced by nbgrader's ``YOUR ANSWER HERE`` even without markers);
* admonitions (``{admonition}``, ``{note}``, ``{tip}``, ...) become a quoted
  block under a bold title; ``{math}`` a ``$$`` block with a ``tag`` (the
  book's number) when labelled; ``{table}`` (also in the markdown outputs of
  :func:`pendulab.display.table`) a bold "Table 2.1." and its caption above the
  table; ``{figure}`` an image and its caption; ``{code-block}`` a code fence;
  any other directive its content;
* roles are resolved to the text the book prints, because a raw role hides the
  number it stands for: ``{numref}`` "Fig. 2.1", "Table 2.3" or its explicit
  "Chapter %s" text, ``{eq}`` "(2.1)", ``{ref}`` the target's title,
  ``{cite:p}``/``{cite:t}`` "[Milidoni and Nobili, 2024]"/"Podlubny [1999]",
  ``{glue:text}`` (and ``{glue}``) the glued value formatted as myst-nb does,
  ``{math}`` ``$...$``, any other role its text. A glued value computed inside a
  solution is not shown in the student's copy ("…"); a label or key that the
  book does not define is printed as code, so it stays visible;
* ``(label)=`` targets, ``%`` comments and ``+++`` breaks are dropped;
* in code cells, myst-nb's glue outputs (``metadata.scrapbook``, shown by
  JupyterLab as "no renderer" notices) are dropped; a cell that only glues gets
  ``jupyter.outputs_hidden`` and a ``remove-input`` cell ``jupyter.source_hidden``
  (JupyterLab collapses them, as the book hides them); a figure cell is followed
  by a markdown cell with its caption ("**Fig. 2.1.** ..."), since a notebook
  shows no ``mystnb.figure`` caption.

Plain markdown with ``$...$``/``$$...$$`` math is also what nbconvert's HTML and
LaTeX exporters read, so the printable handout needs no further conversion.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import nbformat
from nbconvert.preprocessors import Preprocessor
from traitlets import Any, Bool

from .bibliography import citation_text
from .myst_syntax import ROLE, TARGET, CodeFence, Directive, parse_blocks, split_target
from .solutions import TEXT_STUB

if TYPE_CHECKING:
    from .targets import Target

__all__ = ["MarkdownContext", "to_plain_markdown", "PlainMarkdown", "glue_values", "format_glue"]

#: The book's ``numfig_format`` (``_config.yml``) and sphinx-exercise's for exercises.
NUMFIG_FORMAT = {
    "figure": "Fig.\u00a0%s",
    "table": "Table\u00a0%s",
    "code-block": "Listing\u00a0%s",
    "section": "Section\u00a0%s",
    "chapter": "Section\u00a0%s",
    "exercise": "Exercise\u00a0%s",
    "equation": "(%s)",
}
ADMONITIONS = (
    "attention caution danger error hint important note seealso tip warning topic "
    "sidebar margin dropdown epigraph"
).split()
_DROPPED = ("bibliography", "tableofcontents", "glossary", "toctree", "raw", "only")


@dataclass
class MarkdownContext:
    """What the conversion resolves roles against.

    Attributes
    ----------
    targets : dict
        ``label -> Target`` (:func:`~pendulab.handouts.targets.index_targets`).
    references : dict
        ``key -> Reference`` (:func:`~pendulab.handouts.bibliography.read_bibliography`).
    glue : dict
        ``key -> text/plain`` of the chapter's glued values (:func:`glue_values`).
    hidden : set
        Glue keys not to show (computed inside a solution).
    student : bool
        The student's copy: solutions are not shown.
    numfig_format : dict
        ``kind -> "Fig. %s"``, the book's numbered-reference formats.
    """

    targets: dict = field(default_factory=dict)
    references: dict = field(default_factory=dict)
    glue: dict = field(default_factory=dict)
    hidden: set = field(default_factory=set)
    student: bool = False
    numfig_format: dict = field(default_factory=lambda: dict(NUMFIG_FORMAT))

    def target(self, label: str) -> Target | None:
        """The target of a label.

        Parameters
        ----------
        label : str
            A label of the book, e.g. ``"fig-servo-free"``.

        Returns
        -------
        Target or None
            Its target; None if the book does not define it.
        """
        return self.targets.get(label)


def format_glue(text: str, spec: str) -> str:
    """A glued ``text/plain`` value formatted as ``{glue:text}`key:spec``` prints it.

    myst-nb's rule (``myst_nb.core.variables.format_plain_text``): the text is
    read as a Python literal (so quotes go), then formatted by the last letter
    of ``spec``: ``s`` as text, ``d``-like as an integer, ``f``-like as a float.

    Parameters
    ----------
    text : str
        The ``text/plain`` data, e.g. ``"30.0"`` or ``"'−7.74 ± 5.96j'"``.
    spec : str
        The format spec after the key, ``""`` for none.

    Returns
    -------
    str
        The formatted value.
    """
    import ast

    try:
        value = ast.literal_eval(text)
    except (SyntaxError, ValueError):
        value = text
    if not spec:
        return str(value)
    kind = spec[-1]
    if kind == "s":
        value = str(value)
    elif kind in "bcdoxX":
        value = int(value)
    elif kind in "eEfFgGn%":
        value = float(value)
    return format(value, spec)


def glue_values(nb) -> tuple[dict[str, str], set[str]]:
    """The values a notebook glues (from its stored outputs), and those glued in solutions.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        An executed notebook.

    Returns
    -------
    values : dict
        ``key -> text/plain``.
    in_solutions : set
        The keys glued by a cell that holds a solution region.
    """
    from .solutions import has_solution

    values, in_solutions = {}, set()
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for output in cell.get("outputs", []):
            scrapbook = output.get("metadata", {}).get("scrapbook")
            if not scrapbook:
                continue
            data = output.get("data", {})
            text = data.get(f"{scrapbook.get('mime_prefix', '')}text/plain")
            if text is None:
                continue
            values[scrapbook["name"]] = text if isinstance(text, str) else "".join(text)
            if has_solution(cell):
                in_solutions.add(scrapbook["name"])
    return values, in_solutions


# --------------------------------------------------------------------------- roles
def _numbered(target: Target | None, kind: str, context: MarkdownContext) -> str | None:
    if target is None or not target.number:
        return None
    return context.numfig_format.get(target.kind, context.numfig_format.get(kind, "%s"))


def _role(name: str, content: str, context: MarkdownContext) -> str:
    """The text that the role ``{name}`content``` prints."""
    text, label = split_target(content)
    if name == "numref":
        target = context.target(label)
        pattern = text or _numbered(target, "section", context)
        if target is None or pattern is None or not target.number:
            return text.replace("%s", "").strip() or (target.title if target else f"`{label}`")
        number = target.number
        return (
            pattern.replace("%s", number)
            .replace("{number}", number)
            .replace("{name}", target.title)
        )
    if name == "eq":
        target = context.target(label)
        return f"({target.number})" if target and target.number else f"(`{label}`)"
    if name == "ref":
        target = context.target(label)
        title = target.title or _role("numref", label, context) if target else ""
        return text or title or f"`{label}`"
    if name.startswith("cite"):
        return citation_text(label, context.references, textual=name in ("cite:t", "cite:ts"))
    if name in ("glue", "glue:text", "glue:any", "glue:md"):
        key, _, spec = label.split("::")[-1].partition(":")
        if key in context.hidden and context.student:
            return "…"
        if key not in context.glue:
            return f"`{key}`"
        try:
            return format_glue(context.glue[key], spec if name != "glue:md" else "")
        except (TypeError, ValueError):
            return context.glue[key]
    if name == "math":
        return f"${content}$"
    return text or label


def convert_inline(line: str, context: MarkdownContext) -> str:
    """One line of text with its roles resolved (code spans are kept as they are).

    Parameters
    ----------
    line : str
        A line of markdown.
    context : MarkdownContext
        What the roles are resolved against.

    Returns
    -------
    str
        The line in plain markdown.
    """

    def replace(match) -> str:
        if match["role"] is None:
            return match.group(0)
        return _role(match["role"], match["content"], context)

    return ROLE.sub(replace, line)


# --------------------------------------------------------------------------- directives
def _quoted(title: str, body: list[str]) -> list[str]:
    lines = [f"> **{title}**", ">"] if title else []
    return lines + [f"> {line}" if line.strip() else ">" for line in body]


def _trim(lines: list[str]) -> list[str]:
    while lines and not lines[0].strip():
        lines = lines[1:]
    while lines and not lines[-1].strip():
        lines = lines[:-1]
    return lines


def _directive(block: Directive, context: MarkdownContext) -> list[str]:
    """A directive as plain markdown lines (its indentation is added by the caller)."""
    name, argument = block.name, convert_inline(block.argument, context)
    label = block.options.get("label") or block.options.get("name") or ""
    target = context.target(label) if label else None
    if name in ("code-block", "code", "sourcecode", "code-cell"):
        return ["```" + block.argument.split()[0] if block.argument else "```", *block.body, "```"]
    if name in _DROPPED:
        return []
    if name == "math":
        lines = [line for line in block.body if line.strip()]
        tag = [f"\\tag{{{target.number}}}"] if target and target.number else []
        return ["$$", *lines, *tag, "$$"]
    body = _trim(_convert_blocks(parse_blocks(block.body), context))
    if name == "exercise":
        number = f"\u00a0{target.number}" if target and target.number else ""
        title = f"Exercise{number}" + (f" ({argument})" if argument else "")
        return [f"**{title}**", "", *body]
    if name in ("solution-start", "solution", "solution-end"):
        if name == "solution-end":
            return body
        exercise = context.target(block.argument.strip())
        which = (
            f"Exercise\u00a0{exercise.number}" if exercise and exercise.number else "the exercise"
        )
        heading = f"**{'Your solution' if context.student else 'Solution'} to {which}**"
        if name == "solution" and context.student:
            body = [TEXT_STUB]
        return [heading, "", *body]
    if name == "admonition" or name in ADMONITIONS:
        return _quoted(argument or name.capitalize(), body)
    if name in ("table", "list-table", "csv-table"):
        pattern = _numbered(target, "table", context)
        heading = f"**{pattern.replace('%s', target.number)}.** " if pattern else ""
        return [f"{heading}{argument}".rstrip(), "", *body] if heading or argument else body
    if name in ("figure", "image"):
        alt = block.options.get("alt", "")
        pattern = _numbered(target, "figure", context)
        caption = " ".join(body).strip()
        heading = f"**{pattern.replace('%s', target.number)}.** " if pattern else ""
        return [f"![{alt}]({block.argument})", *(["", heading + caption] if caption else [])]
    return body


def _convert_blocks(blocks: list, context: MarkdownContext) -> list[str]:
    lines: list[str] = []
    for block in blocks:
        if isinstance(block, CodeFence):
            lines.extend(block.lines)
        elif isinstance(block, Directive):
            converted = _directive(block, context)
            lines.extend(block.indent + line if line.strip() else line for line in converted)
        elif TARGET.match(block) or block.startswith("%") or block.strip() == "+++":
            continue
        else:
            lines.append(convert_inline(block, context))
    return lines


def to_plain_markdown(text: str, context: MarkdownContext) -> str:
    """The book's MyST markdown as plain markdown (see the module's docstring).

    Parameters
    ----------
    text : str
        A markdown cell's source, or a markdown output.
    context : MarkdownContext
        Targets, references and glued values to resolve the roles with.

    Returns
    -------
    str
        Plain markdown; ``""`` if nothing is left (``{solution-end}``).
    """
    lines = _trim(_convert_blocks(parse_blocks(text.split("\n")), context))
    collapsed: list[str] = []
    for line in lines:  # no runs of blank lines where targets or directives were
        if line.strip() or (collapsed and collapsed[-1].strip()):
            collapsed.append(line)
    return "\n".join(collapsed)


# --------------------------------------------------------------------------- preprocessor
class PlainMarkdown(Preprocessor):
    """Rewrite a notebook's MyST as plain markdown and tidy myst-nb's plumbing (in place).

    Parameters
    ----------
    context : MarkdownContext
        What roles are resolved against.
    captions : bool
        Add a markdown cell with the caption after each figure cell.
    **kw
        Other traits, as for any nbconvert preprocessor.
    """

    context = Any(help="The MarkdownContext to resolve roles against")
    captions = Bool(True, help="Follow each figure cell by a cell with its caption").tag(
        config=True
    )

    def preprocess(self, nb, resources: dict) -> tuple:
        """Convert every markdown cell and output; drop cells left empty.

        Parameters
        ----------
        nb : nbformat.NotebookNode
            The notebook.
        resources : dict
            nbconvert's resources; ``resources["solution_cells"]`` (from
            :class:`~pendulab.handouts.solutions.ClearSolutions`) lists cells that
            get no caption cell.

        Returns
        -------
        nb : nbformat.NotebookNode
            The notebook.
        resources : dict
            The same resources.
        """
        context = self.context or MarkdownContext()
        stubbed = set(resources.get("solution_cells", []))
        cells = []
        for index, cell in enumerate(nb.cells):
            if cell.cell_type == "markdown":
                had_text = bool(cell.source.strip())
                cell.source = to_plain_markdown(cell.source, context)
                if cell.source.strip() or not had_text:
                    cells.append(cell)
                continue
            cells.append(cell)
            if cell.cell_type != "code":
                continue
            self._tidy_code_cell(cell, context)
            figure = cell.metadata.get("mystnb", {}).get("figure", {})
            if self.captions and figure.get("caption") and index not in stubbed:
                cells.append(self._caption_cell(figure, context))
        nb.cells = cells
        return nb, resources

    def preprocess_cell(self, cell, resources: dict, index: int) -> tuple:
        """Convert one cell (for use outside :meth:`preprocess`; adds no caption cell).

        Parameters
        ----------
        cell : nbformat.NotebookNode
            The cell, changed in place.
        resources : dict
            nbconvert's resources.
        index : int
            The cell's index.

        Returns
        -------
        cell : nbformat.NotebookNode
            The cell.
        resources : dict
            The same resources.
        """
        context = self.context or MarkdownContext()
        if cell.cell_type == "markdown":
            cell.source = to_plain_markdown(cell.source, context)
        elif cell.cell_type == "code":
            self._tidy_code_cell(cell, context)
        return cell, resources

    @staticmethod
    def _tidy_code_cell(cell, context: MarkdownContext) -> None:
        outputs = cell.get("outputs", [])
        kept = [o for o in outputs if not o.get("metadata", {}).get("scrapbook")]
        jupyter = {}
        if outputs and not kept:
            jupyter["outputs_hidden"] = True
        if "remove-input" in cell.metadata.get("tags", []):
            jupyter["source_hidden"] = True
        if jupyter:
            cell.metadata.setdefault("jupyter", {}).update(jupyter)
        for output in kept:
            markdown = output.get("data", {}).get("text/markdown")
            if markdown:
                output["data"]["text/markdown"] = to_plain_markdown(markdown, context)
        cell.outputs = kept

    @staticmethod
    def _caption_cell(figure: dict, context: MarkdownContext):
        target = context.target(figure.get("name", ""))
        caption = to_plain_markdown(figure["caption"], context)
        if target and target.number:
            caption = (
                f"**{context.numfig_format['figure'].replace('%s', target.number)}.** {caption}"
            )
        return nbformat.v4.new_markdown_cell(caption, metadata={"tags": ["figure-caption"]})
