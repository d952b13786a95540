"""The book's MyST rewritten as plain markdown: directives, roles, and myst-nb's plumbing."""

from __future__ import annotations

import pytest
from handout_book import PNG, TABLE_OUTPUT, executed, glue_output, markdown, notebook

from pendulab.handouts.bibliography import Reference
from pendulab.handouts.plain_markdown import (
    MarkdownContext,
    PlainMarkdown,
    format_glue,
    to_plain_markdown,
)
from pendulab.handouts.targets import Target

TARGETS = {
    "ch-plant": Target("chapter", "3", "The full plant"),
    "sec-hyp": Target("section", "2.4.2", "A hypothesis"),
    "fig-servo": Target("figure", "2.1", "The step"),
    "tbl-servo": Target("table", "2.3", "Fits"),
    "eq-servo": Target("equation", "2.2", ""),
    "ex-02-1": Target("exercise", "2.1", ""),
    "ex-02-2": Target("exercise", "2.2", "Asymmetry"),
}
REFERENCES = {
    "milidoni2024": Reference("milidoni2024", ("Milidoni", "Nobili"), "2024"),
    "podlubny1999": Reference("podlubny1999", ("Podlubny",), "1999"),
    "khalil2014": Reference("khalil2014", ("Khalil", "Al Horani", "Yousef"), "2014"),
}
GLUE = {"ratio": "0.31234", "text.pole": "'−14.66'", "count": "3.0", "secret": "42.0"}


def context(student: bool = False) -> MarkdownContext:
    return MarkdownContext(TARGETS, REFERENCES, GLUE, {"secret"}, student)


def plain(text: str, student: bool = False) -> str:
    return to_plain_markdown(text, context(student))


# --------------------------------------------------------------------------- directives
def test_an_exercise_becomes_bold_exercise_and_its_number():
    text = "```{exercise}\n:label: ex-02-1\n\n**Your servo.** Record a step.\n```"
    assert plain(text) == "**Exercise\u00a02.1**\n\n**Your servo.** Record a step."


def test_an_exercise_with_a_title_and_nested_fences():
    text = (
        "````{exercise} Asymmetry\n:label: ex-02-2\n\nRun\n\n```bash\npython -m pendulab\n```\n"
        "````"
    )
    assert plain(text) == (
        "**Exercise\u00a02.2 (Asymmetry)**\n\nRun\n\n```bash\npython -m pendulab\n```"
    )


def test_the_gated_solution_directives():
    start = "```{solution-start} ex-02-1\n:class: dropdown\n```"
    assert plain(start) == "**Solution to Exercise\u00a02.1**"
    assert plain(start, student=True) == "**Your solution to Exercise\u00a02.1**"
    assert plain("```{solution-end}\n```") == ""


def test_a_non_gated_solution_is_hidden_from_the_student():
    text = "```{solution} ex-02-2\nThe answer is 42.\n```"
    assert plain(text) == "**Solution to Exercise\u00a02.2**\n\nThe answer is 42."
    assert (
        plain(text, student=True) == "**Your solution to Exercise\u00a02.2**\n\nYOUR ANSWER HERE"
    )


def test_admonitions_become_quoted_blocks():
    text = "```{admonition} Running this notebook\n:class: tip\nClone it.\n\nThen run.\n```"
    assert plain(text) == "> **Running this notebook**\n>\n> Clone it.\n>\n> Then run."
    assert plain(":::{note}\nA note.\n:::") == "> **Note**\n>\n> A note."


def test_math_gets_the_books_number_as_a_tag():
    labelled = "```{math}\n:label: eq-servo\n\n\\frac{a}{b}\n```"
    assert plain(labelled) == "$$\n\\frac{a}{b}\n\\tag{2.2}\n$$"
    assert plain("```{math}\nx = 1\n```") == "$$\nx = 1\n$$"


def test_a_table_output_gets_its_number_and_caption():
    table = ":::{table} Fits of $p$.\n:name: tbl-servo\n:align: center\n\n| a |\n|---|\n| 1 |\n:::"
    assert plain(table) == "**Table\u00a02.3.** Fits of $p$.\n\n| a |\n|---|\n| 1 |"


def test_targets_comments_and_block_breaks_are_dropped():
    assert plain("(ch-servo)=\n# Servo\n% a comment\n+++\ntext") == "# Servo\ntext"


def test_code_fences_are_kept_verbatim():
    text = "```python\nx = '{numref}`fig-servo`'\n```"
    assert plain(text) == text


# --------------------------------------------------------------------------- roles
@pytest.mark.parametrize(
    ("role", "printed"),
    [
        ("{numref}`fig-servo`", "Fig.\u00a02.1"),
        ("{numref}`tbl-servo`", "Table\u00a02.3"),
        ("{numref}`Chapter %s <ch-plant>`", "Chapter 3"),
        ("{numref}`Section\u00a0%s <sec-hyp>`", "Section\u00a02.4.2"),
        ("{numref}`{name} <ch-plant>`", "The full plant"),
        ("{eq}`eq-servo`", "(2.2)"),
        ("{ref}`sec-hyp`", "A hypothesis"),
        ("{ref}`the hypothesis <sec-hyp>`", "the hypothesis"),
        ("{cite:p}`milidoni2024`", "[Milidoni and Nobili, 2024]"),
        ("{cite:t}`podlubny1999`", "Podlubny [1999]"),
        ("{cite:p}`khalil2014,podlubny1999`", "[Khalil et al., 2014; Podlubny, 1999]"),
        ("{glue:text}`ratio:.3f`", "0.312"),
        ("{glue:text}`text.pole`", "−14.66"),
        ("{glue:text}`count:.0f`", "3"),
        ("{glue}`ratio`", "0.31234"),
        ("{math}`x^2`", "$x^2$"),
        ("{doc}`the data <data>`", "the data"),
        ("{numref}`fig-missing`", "`fig-missing`"),
        ("{glue:text}`missing:.2f`", "`missing`"),
    ],
)
def test_roles_print_what_the_book_prints(role, printed):
    assert plain(f"see {role}.") == f"see {printed}."


def test_a_value_glued_in_a_solution_is_not_shown_to_the_student():
    assert plain("{glue:text}`secret:.0f`") == "42"
    assert plain("{glue:text}`secret:.0f`", student=True) == "…"


def test_roles_inside_code_spans_stay_as_written():
    text = "write `{numref}`\u200b or ``{eq}`x` `` here"
    assert plain(text) == text


def test_format_glue_is_myst_nbs_format_plain_text():
    from myst_nb.core.variables import format_plain_text

    for text, spec in [("0.31234", ".3f"), ("'−14.66'", ""), ("3.0", ".0f"), ("'a'", "s")]:
        assert format_glue(text, spec) == format_plain_text(text, spec)


# --------------------------------------------------------------------------- the preprocessor
def _preprocess(cells, student=False, resources=None):
    nb = notebook(cells)
    PlainMarkdown(context=context(student)).preprocess(nb, resources or {})
    return nb


def test_glue_outputs_go_and_plumbing_cells_are_collapsed():
    glue_only = executed("glue", [glue_output("ratio", 0.3)], 1, tags=["remove-input"])
    mixed = executed("show", [glue_output("ratio", 0.3), {"output_type": "stream"}], 2)
    mixed.outputs[1] = {"output_type": "stream", "name": "stdout", "text": "hi\n"}
    nb = _preprocess([glue_only, mixed])
    assert nb.cells[0].outputs == []
    assert nb.cells[0].metadata.jupyter == {"outputs_hidden": True, "source_hidden": True}
    assert [o["output_type"] for o in nb.cells[1].outputs] == ["stream"]
    assert "jupyter" not in nb.cells[1].metadata


def test_markdown_outputs_are_converted():
    table = {"output_type": "execute_result", "execution_count": 1, "metadata": {}}
    table["data"] = {"text/markdown": TABLE_OUTPUT.replace("tbl-alpha-numbers", "tbl-servo")}
    nb = _preprocess([executed("display.table(t)", [table], 1)])
    assert nb.cells[0].outputs[0]["data"]["text/markdown"].startswith("**Table\u00a02.3.** Two")


def test_a_figure_cell_is_followed_by_its_caption_unless_it_was_a_solution():
    image = {"output_type": "display_data", "metadata": {}, "data": {"image/png": PNG}}
    figure = {"figure": {"caption": "The step, {glue:text}`ratio:.2f`.", "name": "fig-servo"}}
    cells = [
        executed("plot()", [image], 1, mystnb=figure),
        executed("plot()", [], 2, mystnb=figure),
    ]
    nb = _preprocess(cells, resources={"solution_cells": [1]})
    assert [c.cell_type for c in nb.cells] == ["code", "markdown", "code"]
    assert nb.cells[1].source == "**Fig.\u00a02.1.** The step, 0.31."


def test_a_markdown_cell_left_empty_is_dropped():
    nb = _preprocess([markdown("```{solution-end}\n```"), markdown("kept"), markdown("")])
    assert [c.source for c in nb.cells] == ["kept", ""]
