"""What the thesis publishes about fractional-order systems (§5) and Bode's ideal loop (§6).

Filled in with chapter 9. Keys start with ``systems.`` (§5) or ``bode.`` (§6).
"""

from __future__ import annotations

from .values import ConsistencyCheck, PublishedClaim, PublishedValue

__all__ = ["VALUES", "CLAIMS", "consistency_checks"]

#: Every published value of these sections, by key.
VALUES: dict[str, PublishedValue] = {}

#: Every published claim of these sections, by key.
CLAIMS: dict[str, PublishedClaim] = {}


def consistency_checks(section: str | None = None) -> list[ConsistencyCheck]:
    """The printed numbers of these sections recomputed from the thesis' other printed numbers.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§5"``.

    Returns
    -------
    list of ConsistencyCheck
        In the order of the thesis.
    """
    return []
