"""Every published value and claim of both documents, looked up by key."""

from __future__ import annotations

from . import (
    lab_report,
    thesis_calculus,
    thesis_fopid,
    thesis_model,
    thesis_pid,
    thesis_systems,
)
from .values import PublishedClaim, PublishedValue

__all__ = ["VALUES", "CLAIMS", "get", "value"]

#: Every published value, by key (the thesis' values join when its chapters land).
VALUES: dict[str, PublishedValue] = {
    **lab_report.VALUES,
    **thesis_model.VALUES,
    **thesis_pid.VALUES,
    **thesis_calculus.VALUES,
    **thesis_systems.VALUES,
    **thesis_fopid.VALUES,
}

#: Every published claim, by key.
CLAIMS: dict[str, PublishedClaim] = {
    **lab_report.CLAIMS,
    **thesis_model.CLAIMS,
    **thesis_pid.CLAIMS,
    **thesis_calculus.CLAIMS,
    **thesis_systems.CLAIMS,
    **thesis_fopid.CLAIMS,
}


def get(key: str) -> PublishedValue:
    """The published value with this key.

    Parameters
    ----------
    key : str
        Identifier of the value, e.g. ``"pendulum.ar_c1"`` (a key of :data:`VALUES`).

    Returns
    -------
    PublishedValue
        The number as the document states it, with its unit and source.

    Raises
    ------
    KeyError
        If no published value has this key; the message names the key.
    """
    try:
        return VALUES[key]
    except KeyError:
        raise KeyError(f"no published value {key!r}") from None


def value(key: str) -> float | complex:
    """The number of the published value with this key, as :func:`get` finds it.

    Parameters
    ----------
    key : str
        Identifier of the value (a key of :data:`VALUES`).

    Returns
    -------
    float or complex
        The value, in the unit its entry states.
    """
    return get(key).value
