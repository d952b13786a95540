"""Numbers the two source documents publish, each once, with where it comes from.

A published value is something to compare against, never something to print
as ours. :func:`comparison_table` puts a reproduced value beside each one;
:func:`consistency_checks` recomputes published numbers from *other*
published numbers, which is how the documents' internal errors are found.

* :mod:`~pendulab.published.values`: the types and the status words;
* :mod:`~pendulab.published.lab_report`: the lab report's numbers, claims and checks;
* :mod:`~pendulab.published.registry`: lookup by key across documents;
* :mod:`~pendulab.published.tables`: the book's published-vs-reproduced tables.
"""

from . import thesis_calculus, thesis_fopid, thesis_model, thesis_pid, thesis_systems
from .lab_report import consistency_checks
from .lab_report import state_space as lab_report_state_space
from .lab_report import transfer_function as lab_report_transfer_function
from .registry import CLAIMS, VALUES, get, value
from .tables import PublishedTable, Row, claims_table, comparison_table, format_value
from .tables import consistency_table as _consistency_table
from .values import (
    LAB_REPORT,
    STATUSES,
    THESIS,
    ConsistencyCheck,
    PublishedClaim,
    PublishedValue,
    relative_difference,
)

__all__ = [
    "LAB_REPORT",
    "THESIS",
    "STATUSES",
    "PublishedValue",
    "PublishedClaim",
    "ConsistencyCheck",
    "VALUES",
    "CLAIMS",
    "get",
    "value",
    "relative_difference",
    "Row",
    "PublishedTable",
    "format_value",
    "comparison_table",
    "consistency_checks",
    "consistency_table",
    "claims_table",
    "lab_report_transfer_function",
    "lab_report_state_space",
]


def consistency_table(
    section: str | None = None,
    *,
    document: str = LAB_REPORT,
    label: str | None = None,
    caption: str = "",
) -> PublishedTable:
    """A document checked against itself: its consistency checks as a table.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§2.3"``.
    document : str, default LAB_REPORT
        :data:`LAB_REPORT` (:func:`consistency_checks`) or :data:`THESIS` (the
        checks of :mod:`~pendulab.published.thesis_model`,
        :mod:`~pendulab.published.thesis_pid`, :mod:`~pendulab.published.thesis_calculus`,
        :mod:`~pendulab.published.thesis_systems` and :mod:`~pendulab.published.thesis_fopid`).
    label : str, optional
        MyST target name.
    caption : str
        The table's caption.

    Returns
    -------
    PublishedTable
    """
    if document == LAB_REPORT:
        checks = consistency_checks(section)
    elif document == THESIS:
        checks = [
            *thesis_model.consistency_checks(section),
            *thesis_pid.consistency_checks(section),
            *thesis_calculus.consistency_checks(section),
            *thesis_systems.consistency_checks(section),
            *thesis_fopid.consistency_checks(section),
        ]
    else:
        raise ValueError(f"unknown document {document!r}; expected {LAB_REPORT!r} or {THESIS!r}")
    return _consistency_table(checks, label=label, caption=caption)
