"""What a document publishes: a number, a claim, and a check of one number against the others."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "LAB_REPORT",
    "THESIS",
    "STATUSES",
    "PublishedValue",
    "PublishedClaim",
    "ConsistencyCheck",
    "relative_difference",
]

LAB_REPORT = "lab report"
THESIS = "thesis"

#: The status words of every published-vs-reproduced table, and what each means.
STATUSES = {
    "reproduced": "our value is within the stated tolerance of the published one",
    "by construction": (
        "within tolerance, but only because the synthetic truth behind data/ was calibrated "
        "to the published number: agreement is not evidence"
    ),
    "differs": "outside the tolerance, for the reason in the table's note",
    "inconsistent": "the document's own numbers disagree with each other (see the note)",
    "not reproducible": "the document does not give what is needed to recompute it",
}


@dataclass(frozen=True)
class PublishedValue:
    """One number as a document states it.

    Attributes
    ----------
    key : str
        Identifier, e.g. ``"pendulum.ar_c1"``.
    value : float or complex
        The number as printed (in ``unit``).
    unit : str
        SI unit, written with Unicode exponents (``""`` if dimensionless).
    document : str
        :data:`LAB_REPORT` or :data:`THESIS`.
    section : str
        Where it is printed, e.g. ``"§2.2.1"`` or ``"§2.4.4, Table 1"``.
    description : str
        What the number is, in words.
    tolerance : float
        Relative difference below which a reproduction counts as reproduced.
    symbol : str
        The quantity as MyST math, e.g. ``"$-a$"``; empty if it has none.
    printed : str
        The number exactly as printed, where the float does not show it
        (``"0,5 s"``); empty otherwise.
    calibrated : bool
        True if the synthetic truth behind ``data/`` was calibrated so that
        the document's method reproduces this number: a match is then *by
        construction*.
    """

    key: str
    value: float | complex
    unit: str
    document: str
    section: str
    description: str
    tolerance: float = 0.05
    symbol: str = ""
    printed: str = ""
    calibrated: bool = False

    @property
    def decimals(self) -> int:
        """Decimal places the document prints: of :attr:`printed`, else of the value's repr.

        A symbolic :attr:`printed` (``"π/3"``) counts as four decimals; powers of
        ten count (``"2.3e-06"`` has seven).
        """
        if self.printed:
            text = self.printed.replace(",", ".").lower()
            try:
                float(text)
            except ValueError:
                return 4
            mantissa, _, exponent = text.partition("e")
            digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
            return max(0, digits - int(exponent or 0))
        value = self.value
        parts = [value.real, value.imag] if isinstance(value, complex) else [value]
        places = []
        for part in parts:
            text = repr(abs(float(part)))
            if "e" in text:
                mantissa, exponent = text.split("e")
                digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
                places.append(max(0, digits - int(exponent)))
            else:
                fraction = text.split(".")[1]
                places.append(0 if fraction == "0" else len(fraction))
        return max(places)


@dataclass(frozen=True)
class PublishedClaim:
    """A statement a document makes that is not a single number.

    Attributes
    ----------
    key : str
        Identifier, e.g. ``"pd.stable"``.
    document : str
        :data:`LAB_REPORT` or :data:`THESIS`.
    section : str
        Section of the document, e.g. ``"§3.5"``.
    text : str
        The claim, in English, as close to the document as possible.
    """

    key: str
    document: str
    section: str
    text: str


@dataclass(frozen=True)
class ConsistencyCheck:
    """A published number recomputed from other published numbers.

    Attributes
    ----------
    published : PublishedValue
        The published value being checked.
    recomputed : float or complex
        What the document's own formula and numbers give (same unit).
    how : str
        The formula used.
    finding : str
        One sentence: what the comparison shows.
    tolerance : float
        Relative difference still explained by the rounding of the printed
        numbers (default 0.2 %).
    """

    published: PublishedValue
    recomputed: float | complex
    how: str
    finding: str
    tolerance: float = 0.002

    @property
    def key(self) -> str:
        """The key of the value being checked."""
        return self.published.key

    @property
    def consistent(self) -> bool:
        """Whether the recomputed value is within :attr:`tolerance` of the published one."""
        return relative_difference(self.recomputed, self.published.value) <= self.tolerance


def relative_difference(ours: float | complex, theirs: float | complex) -> float:
    """``|ours - theirs| / |theirs|`` (``inf`` if ``theirs`` is zero and they differ).

    Parameters
    ----------
    ours : float or complex
        The reproduced value (same unit as ``theirs``).
    theirs : float or complex
        The published value, the reference.

    Returns
    -------
    float
        The relative difference (dimensionless); 0 if both are zero.
    """
    difference = abs(complex(ours) - complex(theirs))
    scale = abs(complex(theirs))
    if scale == 0:
        return 0.0 if difference == 0 else float("inf")
    return float(difference / scale)
