"""What the command line prints: results as text or JSON, and its one-line errors."""

from __future__ import annotations

import json
import math

__all__ = ["BadInputError", "BUG_REPORT"]

BUG_REPORT = "please report this as a bug, with the command line that caused it"


class BadInputError(Exception):
    """Bad input found by the command line itself (printed as ``error: <message>``)."""


def _format_pole(p: complex) -> str:
    return f"{p.real:.4f} {'+' if p.imag >= 0 else '-'} {abs(p.imag):.4f}j"


def _not_finite(value, path: str = "") -> str | None:
    """The first field of a ``to_dict()`` tree that is NaN or infinite, or ``None``."""
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, list | tuple):
        items = enumerate(value)
    else:
        if isinstance(value, int | float) and not math.isfinite(value):
            return path or "result"
        return None
    for key, item in items:
        found = _not_finite(item, f"{path}[{key}]" if isinstance(key, int) else f"{path}.{key}")
        if found:
            return found.lstrip(".")
    return None


def _require_finite(result, files) -> dict:
    """``result.to_dict()``, after checking that every number in it is finite."""
    summary = result.to_dict()
    field = _not_finite(summary)
    if field is not None:
        names = ", ".join(str(f) for f in files) or "input"
        raise BadInputError(
            f"{names}: numerical failure ({field} is not finite); "
            "check the recordings' units and contents"
        )
    return summary


def _print_json(summary: dict) -> None:
    print(json.dumps(summary, indent=2, allow_nan=False))


def _format_value(value, unit: str, digits: int = 4) -> str:
    if value is None:
        return "n/a"
    text = f"{value:.{digits}e}" if abs(value) >= 1e6 else f"{value:.{digits}f}"
    return f"{text} {unit}".rstrip()
