"""Numbers the two source documents publish, each once, with where it comes from.

A published value is something to compare against, never something to print
as ours. :func:`comparison_table` puts a reproduced value beside each one;
:func:`consistency_checks` recomputes published numbers from *other*
published numbers, which is how the documents' internal errors are found.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

__all__ = [
    "LAB_REPORT",
    "THESIS",
    "PublishedValue",
    "VALUES",
    "get",
    "relative_difference",
    "comparison_table",
    "ConsistencyCheck",
    "consistency_checks",
    "consistency_table",
    "lab_report_transfer_function",
    "lab_report_state_space",
    "PublishedClaim",
    "CLAIMS",
    "claims_table",
]

LAB_REPORT = "lab report"
THESIS = "thesis"


@dataclass(frozen=True)
class PublishedValue:
    """One number as a document states it.

    Attributes
    ----------
    key : str
        Identifier, e.g. ``"pendulum.ar_c1"``.
    value : float or complex
        The number as printed.
    unit : str
        SI unit (``""`` if dimensionless).
    document : str
        :data:`LAB_REPORT` or :data:`THESIS`.
    section : str
        Section of the document, e.g. ``"§2.2.1"``.
    description : str
        What the number is, in words.
    tolerance : float
        Relative difference below which a reproduction counts as "reproduced".
    """

    key: str
    value: float | complex
    unit: str
    document: str
    section: str
    description: str
    tolerance: float = 0.05


def _lab(key, value, unit, section, description, tolerance=0.05) -> PublishedValue:
    return PublishedValue(key, value, unit, LAB_REPORT, section, description, tolerance)


_ENTRIES = [
    # §2.2.1 pendulum
    _lab("pendulum.ar_c1", 1.9902, "", "§2.2.1", "AR(2) coefficient -a", 0.005),
    _lab("pendulum.ar_c2", -0.9964, "", "§2.2.1", "AR(2) coefficient -b", 0.005),
    _lab("pendulum.discrete_pole", 0.9951 + 0.0785j, "", "§2.2.1", "discrete pole p_d1", 0.01),
    _lab("pendulum.pole_real", -0.1792, "rad/s", "§2.2.1", "continuous pole, real part", 0.15),
    _lab("pendulum.pole_imag", 7.8748, "rad/s", "§2.2.1", "continuous pole, imaginary part", 0.01),
    _lab(
        "pendulum.a1", 0.3585, "1/s", "§2.2.1", "denominator s coefficient (2 zeta omega_n)", 0.15
    ),
    _lab("pendulum.a0", 62.04, "1/s^2", "§2.2.1", "denominator constant (omega_n^2)", 0.02),
    # §2.3.1 servo
    _lab("servo.free_gain", 162.2, "rad/s^2", "§2.3.1", "tfest numerator gamma"),
    _lab("servo.free_beta", 17.93, "1/s", "§2.3.1", "tfest denominator beta"),
    _lab("servo.free_alpha", 153.3, "1/s^2", "§2.3.1", "tfest denominator alpha"),
    _lab("servo.free_pole_real", -8.9646, "rad/s", "§2.3.1", "tfest pole, real part"),
    _lab("servo.free_pole_imag", 8.5406, "rad/s", "§2.3.1", "tfest pole, imaginary part"),
    _lab("servo.settling_time", 1.3025, "s", "§2.3.1", "average settling time"),
    _lab("servo.pole", -14.6789, "rad/s", "§2.3.1", "critically damped double pole p"),
    _lab("servo.gain", 240.9646, "rad/s^2", "§2.3.1", "critically damped numerator gamma"),
    # §2.4.1 full plant
    _lab(
        "plant.first_servo_pole",
        -19.0476,
        "rad/s",
        "§2.4.1",
        "servo pole in the first expression of G(s)",
    ),
    _lab("plant.numerator", -222.15, "rad/s^2", "§2.4.1", "numerator K gamma of G(s)"),
    # §2.4.2 state space (row, column from 1)
    _lab("ss.A21", -61.8768, "1/s^2", "§2.4.2", "A[2,1] = -g/l"),
    _lab("ss.A22", -0.3136, "1/s", "§2.4.2", "A[2,2] = -b/(m l^2)"),
    _lab("ss.A23", 222.1301, "1/s^2", "§2.4.2", "A[2,3] = -K alpha"),
    _lab("ss.A24", 26.9333, "1/s", "§2.4.2", "A[2,4] = -K beta"),
    _lab("ss.A43", -272.0799, "1/s^2", "§2.4.2", "A[4,3] = -alpha"),
    _lab("ss.A44", -38.9897, "1/s", "§2.4.2", "A[4,4] = -beta"),
    _lab("ss.B2", -222.1488, "rad/s^2", "§2.4.2", "B[2] = K gamma"),
    _lab("ss.B4", 240.9646, "rad/s^2", "§2.4.2", "B[4] = gamma"),
    # §2.4.3 delay
    _lab("delay.worst", 0.06, "s", "§2.4.3", "worst observed dead time"),
    # §2.4.4 Table 1: percent error over the first 5 s
    _lab("table1.plus_pi_6", 2.53, "%", "§2.4.4", "Table 1 error, u = +pi/6"),
    _lab("table1.minus_pi_6", 1.20, "%", "§2.4.4", "Table 1 error, u = -pi/6"),
    _lab("table1.minus_pi_9", 6.90, "%", "§2.4.4", "Table 1 error, u = -pi/9"),
    _lab("table1.plus_pi_9", 13.04, "%", "§2.4.4", "Table 1 error, u = +pi/9"),
    # §3.1 design limits
    _lab("limits.total_delay", 0.065, "s", "§3.1", "dead time plus half a sample"),
    _lab(
        "limits.pade_validity",
        15.38,
        "rad/s",
        "§3.1",
        "frequency up to which the Padé approximation is valid",
    ),
    _lab(
        "limits.crossover_30deg",
        8.0,
        "rad/s",
        "§3.1",
        "largest crossover with at most 30 degrees of delay phase",
    ),
    # §3.3–3.5 controllers
    _lab("control.kp", -0.4, "", "§3.3", "proportional gain"),
    _lab("control.ki", -5.0, "1/s", "§3.4", "integral gain"),
    _lab("control.kd", -0.01, "s", "§3.5", "derivative gain"),
]

#: Every published value, by key.
VALUES: dict[str, PublishedValue] = {entry.key: entry for entry in _ENTRIES}


def get(key: str) -> PublishedValue:
    """The published value with this key.

    Parameters
    ----------
    key : str
        Identifier of the value, e.g. ``"pendulum.ar_c1"`` (a key of
        :data:`VALUES`).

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


def _format(value: float | complex, digits: int = 6) -> str:
    value = complex(value)
    if value.imag == 0:
        return f"{value.real:.{digits}g}"
    sign = "+" if value.imag >= 0 else "-"
    return f"{value.real:.{digits}g} {sign} {abs(value.imag):.{digits}g}j"


def comparison_table(rows: list[tuple]) -> pd.DataFrame:
    """Published vs reproduced, one row per published number.

    Parameters
    ----------
    rows : list of tuples
        ``(key, ours)``, ``(key, ours, why)`` or ``(key, ours, why, method)``.
        ``why`` is a one-sentence explanation shown when the difference
        exceeds the value's tolerance; a row whose difference exceeds the
        tolerance and has no ``why`` is marked "differs: unexplained", so
        nothing is hidden. ``method`` names how ours was obtained, when one
        quantity is reproduced in more than one way.

    Returns
    -------
    pandas.DataFrame
        Columns: quantity, section, published, reproduced, unit, difference (%),
        status, and ``method`` if any row gives one.
    """
    records = []
    with_method = any(len(row) > 3 for row in rows)
    for row in rows:
        key, ours = row[0], row[1]
        why = row[2] if len(row) > 2 else None
        entry = get(key)
        difference = relative_difference(ours, entry.value)
        if difference <= entry.tolerance:
            status = "reproduced"
        else:
            status = f"differs: {why}" if why else "differs: unexplained"
        records.append(
            {
                "quantity": entry.description,
                "section": entry.section,
                "published": _format(entry.value),
                "reproduced": _format(ours),
                "unit": entry.unit,
                "difference (%)": round(100 * difference, 2),
                "status": status,
            }
        )
        if with_method:
            records[-1]["method"] = row[3] if len(row) > 3 else ""
    return pd.DataFrame.from_records(records)


@dataclass(frozen=True)
class ConsistencyCheck:
    """A published number recomputed from other published numbers.

    Attributes
    ----------
    key : str
        The published value being checked.
    recomputed : float or complex
        What the document's own formula and numbers give.
    how : str
        The formula used.
    finding : str
        One sentence: what the comparison shows when it is inconsistent.
    tolerance : float
        Relative difference still explained by the rounding of the printed
        numbers (default 0.2 %).
    """

    key: str
    recomputed: float | complex
    how: str
    finding: str
    tolerance: float = 0.002

    @property
    def published(self) -> PublishedValue:
        """The :class:`PublishedValue` being checked, looked up by :attr:`key`."""
        return get(self.key)

    @property
    def consistent(self) -> bool:
        """Whether the recomputed value is within :attr:`tolerance` of the published one."""
        return relative_difference(self.recomputed, self.published.value) <= self.tolerance


def _value(key: str) -> float | complex:
    return get(key).value


def consistency_checks(section: str | None = None) -> list[ConsistencyCheck]:
    """Internal consistency of the lab report, computed only from its own numbers.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§2.3"``.

    Returns
    -------
    list of ConsistencyCheck
        One check per published value that the report's other numbers
        determine, in the order of the report.
    """
    c1, c2 = _value("pendulum.ar_c1"), _value("pendulum.ar_c2")
    ts = 0.01
    z = np.roots([1.0, -c1, -c2]).astype(complex)
    z = z[np.argmax(z.imag)]
    s = np.log(z) / ts
    # b is printed with 4 decimals: +/- 5e-5 moves ln(b)/(2 Ts) by 5e-5 / (2 b Ts).
    rounding_real = 5e-5 / (2 * abs(c2) * ts) / abs(_value("pendulum.pole_real"))
    pole = complex(_value("pendulum.pole_real"), _value("pendulum.pole_imag"))
    servo_pole = _value("servo.pole")
    gamma = _value("servo.gain")
    settling = _value("servo.settling_time")
    K = _value("plant.numerator") / gamma
    A43, A44 = -_value("ss.A43"), -_value("ss.A44")  # alpha, beta as printed in row 4
    checks = [
        ConsistencyCheck(
            "pendulum.discrete_pole",
            complex(z),
            "roots of z^2 - c1 z - c2",
            "The discrete poles follow from the printed AR coefficients.",
        ),
        ConsistencyCheck(
            "pendulum.pole_real",
            s.real,
            "Re ln(z)/Ts = ln(b)/(2 Ts) from the printed b",
            "The real part does not follow from the printed b even allowing for its rounding.",
            tolerance=rounding_real,
        ),
        ConsistencyCheck(
            "pendulum.pole_imag",
            s.imag,
            "Im ln(z)/Ts from the printed coefficients",
            "The imaginary part follows from the coefficients within rounding.",
        ),
        ConsistencyCheck(
            "pendulum.a1",
            -2 * pole.real,
            "-2 Re(p_c)",
            "The denominator's s coefficient is twice the pole's real part.",
        ),
        ConsistencyCheck(
            "pendulum.a0",
            abs(pole) ** 2,
            "|p_c|^2",
            "The constant term is the squared pole magnitude.",
        ),
        ConsistencyCheck(
            "servo.free_pole_real",
            -_value("servo.free_beta") / 2,
            "-beta/2",
            "The tfest poles follow from its denominator.",
        ),
        ConsistencyCheck(
            "servo.free_pole_imag",
            float(np.sqrt(_value("servo.free_alpha") - _value("servo.free_beta") ** 2 / 4)),
            "sqrt(alpha - beta^2/4)",
            "The tfest poles follow from its denominator.",
        ),
        ConsistencyCheck(
            "servo.pole",
            -4.0 / settling,
            "p = -4 / t_s with the printed t_s",
            f"The printed t_s = {settling} s gives p = {-4 / settling:.3f} rad/s, not "
            f"{servo_pole}; p = {servo_pole} needs t_s = {-4 / servo_pole:.4f} s, and even "
            f"t_s measured from the step at 1 s (0.3025 s) gives {-4 / (settling - 1):.2f} rad/s.",
        ),
        ConsistencyCheck(
            "plant.first_servo_pole",
            servo_pole,
            "the servo pole of §2.3.1",
            "The first expression of G(s) in §2.4.1 uses (s + 19.0476)^2 (t_s = 0.21 s under "
            "the same rule), the final one (s + 14.6789)^2: they are different models.",
        ),
        ConsistencyCheck(
            "ss.A21",
            -(abs(pole) ** 2),
            "-|p_c|^2 from §2.2.1",
            "Row 2 of A uses -61.8768, not the -62.04 of the pendulum model.",
        ),
        ConsistencyCheck(
            "ss.A22",
            2 * pole.real,
            "2 Re(p_c) from §2.2.1",
            "Row 2 of A uses -0.3136, not the -0.3585 of the pendulum model.",
        ),
        ConsistencyCheck(
            "ss.A43",
            -(servo_pole**2),
            "-p^2 with p = -14.6789",
            "Row 4 of A has alpha = 272.08, not p^2 = 215.47: its servo poles are real and "
            "distinct (about -9.1 and -29.9 rad/s), not the double pole of §2.3.1.",
        ),
        ConsistencyCheck(
            "ss.A44",
            2 * servo_pole,
            "2p with p = -14.6789",
            "Row 4 of A has beta = 38.99, not -2p = 29.36.",
        ),
        ConsistencyCheck(
            "ss.A23",
            -K * A43,
            "-K alpha with alpha from row 4",
            f"Row 2 implies alpha = {_value('ss.A23') / -K:.2f}, row 4 says {A43:.2f}: "
            "the matrix is not even consistent with itself.",
        ),
        ConsistencyCheck(
            "ss.A24",
            -K * A44,
            "-K beta with beta from row 4",
            f"Row 2 implies beta = {_value('ss.A24') / -K:.2f}, row 4 says {A44:.2f}.",
        ),
        ConsistencyCheck(
            "ss.B2",
            K * gamma,
            "K gamma with K from §2.4.1",
            "B agrees with the transfer function's numerator.",
        ),
    ]
    if section is not None:
        checks = [c for c in checks if c.published.section.startswith(section)]
    return checks


def consistency_table(section: str | None = None) -> pd.DataFrame:
    """:func:`consistency_checks` as a table: published, recomputed, status and finding.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g.
        ``"§2.3"``.

    Returns
    -------
    pandas.DataFrame
        Columns: quantity, section, published, recomputed from the document,
        how, difference (%) and status (``"consistent"`` or
        ``"inconsistent: "`` followed by the finding). Values are printed in
        their published units.
    """
    records = []
    for check in consistency_checks(section):
        entry = check.published
        records.append(
            {
                "quantity": entry.description,
                "section": entry.section,
                "published": _format(entry.value),
                "recomputed from the document": _format(check.recomputed),
                "how": check.how,
                "difference (%)": round(
                    100 * relative_difference(check.recomputed, entry.value), 2
                ),
                "status": "consistent" if check.consistent else f"inconsistent: {check.finding}",
            }
        )
    return pd.DataFrame.from_records(records)


def lab_report_transfer_function():
    """``G(s)`` exactly as printed at the end of §2.4.1 (without the delay).

    Returns
    -------
    control.TransferFunction
        From the servo command ``u`` (rad) to the pendulum angle ``theta``
        (rad).
    """
    import control as ct

    pole = _value("servo.pole")
    den = np.polymul(
        [1.0, -2 * pole, pole**2], [1.0, _value("pendulum.a1"), _value("pendulum.a0")]
    )
    return ct.tf(
        [_value("plant.numerator"), 0.0, 0.0], den, inputs="u", outputs="theta", name="G (report)"
    )


def lab_report_state_space():
    """The four-state model exactly as printed in §2.4.2.

    Returns
    -------
    control.StateSpace
        States ``theta``, ``theta_dot``, ``phi``, ``phi_dot`` (rad, rad/s,
        rad, rad/s); input the servo command ``u`` (rad), output ``theta``
        (rad).
    """
    import control as ct

    v = _value
    A = [
        [0.0, 1.0, 0.0, 0.0],
        [v("ss.A21"), v("ss.A22"), v("ss.A23"), v("ss.A24")],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, v("ss.A43"), v("ss.A44")],
    ]
    B = [[0.0], [v("ss.B2")], [0.0], [v("ss.B4")]]
    return ct.ss(
        A,
        B,
        [[1.0, 0.0, 0.0, 0.0]],
        [[0.0]],
        inputs="u",
        outputs="theta",
        states=["theta", "theta_dot", "phi", "phi_dot"],
        name="state space (report)",
    )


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


_CLAIMS = [
    PublishedClaim(
        "p.stable", LAB_REPORT, "§3.3", "kp = -0.4 stabilizes the plant, with its delay"
    ),
    PublishedClaim(
        "pi.theta_returns", LAB_REPORT, "§3.4.1", "after a 5° reference step, theta returns to 0"
    ),
    PublishedClaim(
        "pi.u_ramps", LAB_REPORT, "§3.4.1", "the command u then varies linearly with time"
    ),
    PublishedClaim(
        "pi.bias_drift",
        LAB_REPORT,
        "§3.4",
        "without gyro-bias compensation the servo moves slowly at rest under PI; "
        "averaging the first 100 samples fixes it",
    ),
    PublishedClaim(
        "pd.stable", LAB_REPORT, "§3.5", "the PD loop (kd = -0.01) is stable (Fig. 15)"
    ),
    PublishedClaim(
        "pd.noise",
        LAB_REPORT,
        "§3.5",
        "the derivative amplifies measurement noise; regularizing poles would reduce it",
    ),
    PublishedClaim("pd.formula", LAB_REPORT, "§3.5", "the PD controller is C(s) = kp + ki s"),
]

#: Every published claim, by key.
CLAIMS: dict[str, PublishedClaim] = {claim.key: claim for claim in _CLAIMS}


def claims_table(rows: list[tuple]) -> pd.DataFrame:
    """Claims against evidence, one row per claim.

    Parameters
    ----------
    rows : list of tuples
        ``(key, evidence, holds)``: the key of a claim in :data:`CLAIMS`, our
        evidence in one sentence, and whether the claim holds (``True``,
        ``False`` or ``None`` for partly).

    Returns
    -------
    pandas.DataFrame
        Columns: claim, section, our evidence and status (``"reproduced"``,
        ``"does not hold"`` or ``"partly"``).

    Raises
    ------
    KeyError
        If a key is not in :data:`CLAIMS`.
    ValueError
        If ``holds`` is not ``True``, ``False`` or ``None``.
    """
    records = []
    for key, evidence, holds in rows:
        claim = CLAIMS[key]
        if holds not in (True, False, None):
            raise ValueError(
                f"claim {key!r}: holds must be True, False or None (partly), got {holds!r}"
            )
        status = {True: "reproduced", False: "does not hold", None: "partly"}[holds]
        records.append(
            {
                "claim": claim.text,
                "section": claim.section,
                "our evidence": evidence,
                "status": status,
            }
        )
    return pd.DataFrame.from_records(records)
