"""The printable student handout: a PDF when TeX is there, else one self-contained HTML file.

The PDF is nbconvert's: its LaTeX template, ``pandoc`` for the markdown and
``xelatex`` (both must be on ``PATH``; see :func:`tex_available`). Without them
the handout is nbconvert's HTML ("lab" template) with ``embed_images``, which
inlines every image as a ``data:`` URI, and a template that drops what the
"lab" template loads from the network: require.js, MathJax 2 and mermaid from
CDNs, the widgets' embedder. Math is typeset by MathJax 3 (the book's pinned
``node_modules/mathjax/es5/tex-svg.js``, ``make book`` installs it) inlined
into the file, configured to load nothing more (no ``autoload``/``require``
extensions, no menu; the book's math uses base and AMS macros only); where
that file is missing, the math stays as TeX source and the handout says so.
Either way the file opens and prints offline.

The printed handout shows the chapter as the student's notebook has it (stubs,
no solutions) with the book's stored outputs of the other cells, figures and
tables included, since paper cannot run a cell; the inputs that the book hides
(``remove-input``) are hidden here too, and so are the cells' prompts.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from nbconvert.exporters import HTMLExporter, PDFExporter
from nbconvert.preprocessors import TagRemovePreprocessor

__all__ = [
    "MATHJAX",
    "tex_available",
    "html_handout",
    "pdf_handout",
]

#: Where ``make book`` (``npm ci``) puts the book's MathJax, relative to the book's root.
MATHJAX = Path("node_modules/mathjax/es5/tex-svg.js")

#: MathJax 3's configuration: the book's delimiters, and nothing loaded at run time.
_MATHJAX_CONFIG = """<script>
window.MathJax = {
  loader: {paths: {mathjax: "."}},
  tex: {
    inlineMath: [["$", "$"], ["\\\\(", "\\\\)"]],
    displayMath: [["$$", "$$"], ["\\\\[", "\\\\]"]],
    processEscapes: true,
    processEnvironments: true,
    packages: {"[-]": ["autoload", "require"]}
  },
  options: {enableMenu: false},
  svg: {fontCache: "global"}
};
</script>
"""

_NO_MATHJAX = (
    '<p class="handout-note">The formulas are shown as TeX source: this handout was made '
    "without the book's MathJax (run <code>npm ci</code> or <code>make book</code> in the "
    "repository, then make the handouts again).</p>"
)

#: The "lab" template without its network references.
_TEMPLATE = """{%- extends 'index.html.j2' -%}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{% block jupyter_widgets %}{% endblock jupyter_widgets %}
{%- block html_head_js_mathjax -%}{{ resources.handout_mathjax }}{%- endblock -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{% block extra_css %}
<style type="text/css">
  main { max-width: 60rem; margin: 0 auto; }
  .handout-note { border: 1px solid #c60; padding: 0.5em; margin: 1em; }
  blockquote { border-left: 3px solid #999; margin-left: 0; padding-left: 1em; }
  @media print { .jp-Cell { break-inside: avoid; } }
</style>
{% endblock extra_css %}
{%- block body_header -%}
{{ super() }}
{{ resources.handout_note }}
{%- endblock body_header -%}
"""


#: nbconvert's LaTeX template with DejaVu fonts where installed: Latin Modern has no Greek
#: (the book's tables print π, τ, ω as text) and no subscript letters.
_LATEX_TEMPLATE = r"""((*- extends 'index.tex.j2' -*))
((* block packages *))
((( super() )))
\IfFontExistsTF{DejaVu Serif}{\setmainfont{DejaVu Serif}}{}
\IfFontExistsTF{DejaVu Sans}{\setsansfont{DejaVu Sans}}{}
\IfFontExistsTF{DejaVu Sans Mono}{\setmonofont{DejaVu Sans Mono}[Scale=0.9]}{}
((* endblock packages *))
"""


def tex_available() -> bool:
    """Whether nbconvert can make a PDF here: ``xelatex`` and ``pandoc`` are on ``PATH``.

    Returns
    -------
    bool
        True if both programs are found.
    """
    return shutil.which("xelatex") is not None and shutil.which("pandoc") is not None


def _hide_book_plumbing() -> TagRemovePreprocessor:
    return TagRemovePreprocessor(
        remove_input_tags={"remove-input"},
        remove_cell_tags={"remove-cell"},
        remove_all_outputs_tags={"remove-output"},
        enabled=True,
    )


def html_handout(nb, title: str, mathjax: Path | None = None) -> str:
    """One self-contained HTML page of a notebook (images inlined, no network references).

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The notebook, in plain markdown (:class:`~pendulab.handouts.plain_markdown.PlainMarkdown`).
    title : str
        The page's title.
    mathjax : pathlib.Path, optional
        MathJax 3's ``tex-svg.js``, inlined to typeset the math; without it (or
        if the file does not exist) the math is left as TeX.

    Returns
    -------
    str
        The HTML document.
    """
    exporter = HTMLExporter(
        template_name="lab",
        raw_template=_TEMPLATE,
        embed_images=True,
        exclude_input_prompt=True,
        exclude_output_prompt=True,
    )
    exporter.register_preprocessor(_hide_book_plumbing(), enabled=True)
    if mathjax is not None and Path(mathjax).is_file():
        script = Path(mathjax).read_text(encoding="utf-8")
        resources = {"handout_mathjax": f"{_MATHJAX_CONFIG}<script>{script}</script>"}
        resources["handout_note"] = ""
    else:
        resources = {"handout_mathjax": "", "handout_note": _NO_MATHJAX}
    nb = _titled(nb, title)
    body, _ = exporter.from_notebook_node(nb, resources=resources)
    return body


def pdf_handout(nb, title: str) -> bytes:
    """A notebook as a PDF, by nbconvert's LaTeX template, pandoc and xelatex.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The notebook, in plain markdown.
    title : str
        The document's title.

    Returns
    -------
    bytes
        The PDF.

    Raises
    ------
    ValueError
        If xelatex or pandoc is missing, or LaTeX fails (the message is one line).
    """
    from nbconvert.exporters.pdf import LatexFailed
    from nbconvert.utils.pandoc import PandocMissing

    exporter = PDFExporter(
        raw_template=_LATEX_TEMPLATE, exclude_input_prompt=True, exclude_output_prompt=True
    )
    exporter.register_preprocessor(_hide_book_plumbing(), enabled=True)
    try:
        body, _ = exporter.from_notebook_node(_titled(nb, title))
    except (LatexFailed, PandocMissing, OSError) as error:
        text = getattr(error, "output", None) or str(error)
        lines = [line.strip() for line in str(text).splitlines() if line.strip()]
        first = next((line for line in lines if line.startswith("!")), None)  # LaTeX's error
        first = first or (lines[0] if lines else type(error).__name__)
        raise ValueError(f"{title}: the PDF could not be made ({first})") from None
    return body


def _titled(nb, title: str):
    import copy

    nb = copy.deepcopy(nb)
    nb.metadata["title"] = title
    return nb
