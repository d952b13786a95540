"""What the thesis publishes about its fractional PID against the integer one (§6.1.3–§10).

Every number is stored once, as printed, with its section: the effect tables
(§6.1.3 and §8; a cell that is a word, "Crece", is the sign of the change,
+1 or −1), the controller classes and factored ``C(s)`` of §7, the tuning path
of ``(λ, μ)``, eq. 8.1, the ``G(s)`` after it and the IOPID-vs-FOPID table of
§8, and the iso-damping band and Oustaloup filter of §9. The Simulink pulse is
:mod:`~pendulab.published.thesis_pid`'s ``pulse.`` values. Statements are claims.
:func:`consistency_checks` uses the thesis' own numbers and formulas only. Keys
start with ``effects.``, ``fopid.`` (§7, §8, §10) or ``stability.`` (§9).
"""

from __future__ import annotations

import math

from . import thesis_model, thesis_pid
from .thesis_model import _claim, _thesis
from .values import ConsistencyCheck, PublishedClaim, PublishedValue

__all__ = [
    "VALUES",
    "CLAIMS",
    "consistency_checks",
    "implied_improvements",
    "printed_controller",
    "printed_loop",
]

_EFFECTS_6 = "§6.1.3, table after Fig. 44"
_EFFECTS_8 = "§8, table of effects"
_CLASSES = "§7, table"
_EQ81 = "§8, eq. 8.1"
_G = "§8, G(s) after eq. 8.1"
_COMPARISON = "§8, table IOPID vs FOPID"
_FIG48, _FIG49 = "§9, Fig. 48", "§9, Fig. 49"
_BAND = "{} end of the iso-damping band of the FOPID loop"
_CUT = "{} cut-off frequency of the Oustaloup filter"


def _entry(key, value, unit, section, description, printed="", symbol="", tolerance=0.01):
    return _thesis(
        key, float(value), unit, section, description, tolerance, printed=printed, symbol=symbol
    )


_SIGN = "(+1 grows, −1 falls)"
_OVERSHOOT = "overshoot (unit not printed)"
_SLOPE = "change of the magnitude slope by the {} action, printed without the per decade"

_ENTRIES = [
    # §6.1.3 the table closing the section: integral and derivative actions
    *(
        _entry(f"effects.{key}", value, unit, _EFFECTS_6, description, printed)
        for key, value, unit, description, printed in (
            ("integral_rise_time", 1, "", f"integral action, rise time {_SIGN}", "incrementa"),
            ("derivative_overshoot", -1, "", f"derivative action, overshoot {_SIGN}", "reduce"),
            ("derivative_settling_time", -1, "", f"derivative, settling time {_SIGN}", "reduce"),
            ("integral_magnitude_slope", -20, "dB/dec", _SLOPE.format("integral"), "−20 dB"),
            ("integral_phase", -math.pi / 2, "rad", "phase change, integral action", "−π/2"),
            ("derivative_magnitude_slope", 20, "dB/dec", _SLOPE.format("derivative"), "+20 dB"),
            ("derivative_phase", math.pi / 2, "rad", "phase change, derivative action", "+π/2"),
        )
    ),
    # §7 the factored C(s) after eq. 7.2, and the table of controller classes
    _entry(
        "fopid.factored_middle_order",
        1,
        "",
        "§7, after eq. 7.2",
        "power of $s$ of the middle term of the numerator of the factored $C(s)$, less $\\lambda$",
        "sδ_f s^λ/ω_f",
    ),
    *(
        _entry(f"fopid.table_{name}", number, "", _CLASSES, description, printed)
        for name, number, description, printed in (
            ("iopi_lambda", 1, "order $\\lambda$ of the IOPI", "1"),
            ("iopi_mu", 0, "order $\\mu$ of the IOPI", "0"),
            ("iopid_lambda", 1, "order $\\lambda$ of the IOPID", "1"),
            ("iopid_mu", 1, "order $\\mu$ of the IOPID", "1"),
            ("fopi_lambda_max", 1, "upper end of the order $\\lambda$ of the FOPI", "(0,1)"),
            ("fopi_mu", 0, "order $\\mu$ of the FOPI", "0"),
            ("fopid_lambda_max", 1, "upper end of the order $\\lambda$ of the FOPID", "(0,1)"),
            ("fopid_mu_max", 1, "upper end of the order $\\mu$ of the FOPID", "(0,1)"),
        )
    ),
    # §8 the trial-and-error path of (λ, μ)
    *(
        _entry(
            f"fopid.trial{trial}_{name}",
            number,
            "",
            "§8",
            f"order of the {'integral' if name == 'lambda' else 'derivative'}, trial {trial}",
            symbol="$\\lambda$" if name == "lambda" else "$\\mu$",
        )
        for trial, name, number in (
            *((1, "lambda", 1), (1, "mu", 1), (2, "lambda", 0.5), (2, "mu", 0.5)),
            *((3, "lambda", 0.35), (3, "mu", 1.5), (4, "mu", 1.1)),
        )
    ),
    # §8 eq. 8.1: C(s) = (260 + 21 s^1.1 + 150 s^0.35)/s^0.35
    *(
        _entry(f"fopid.eq81_{name}", number, unit, _EQ81, description)
        for name, number, unit, description in (
            ("ki", 260, "N/(rad·s^λ)", "constant of the numerator"),
            ("kd", 21, "N·s^μ/rad", "coefficient of the second term"),
            ("kd_power", 1.1, "", "power of $s$ of the second term"),
            ("kp", 150, "N/rad", "coefficient of the third term"),
            ("kp_power", 0.35, "", "power of $s$ of the third term"),
            ("lambda", 0.35, "", "power of $s$ of the denominator"),
        )
    ),
    # §8 the G(s) printed after eq. 8.1 (coefficients as rounded as P_pend's 1.045e-05)
    *(
        _entry(f"fopid.g_num_{name}", number, "", _G, f"numerator, {words}", printed, "", tol)
        for name, number, words, printed, tol in (
            ("kd", 0.00021945, "first coefficient", "0.00021945", 7e-4),
            ("kd_power", 2.1, "power of $s$ of the first term", "", 0.01),
            ("ki", 0.002717, "second coefficient", "0.002717", 7e-4),
            ("ki_power", 0.65, "power of $s$ of the second term", "", 0.01),
            ("kp", 0.0015675, "third coefficient", "0.0015675", 7e-4),
            ("kp_power", 1, "power of $s$ of the third term", "", 0.01),
        )
    ),
    *(
        _entry(
            f"fopid.g_den{power}",
            number,
            "",
            _G,
            f"denominator, coefficient of $s^{power}$" if power else "denominator, constant",
            printed,
            tolerance=thesis_model.VALUES[f"cartpole.den{power}"].tolerance,
        )
        for power, number, printed in (
            *((3, 2.3e-06, "2.3e-06"), (2, 4.182e-07, "4.182e-07")),
            *((1, -7.179e-05, "-7.179e-05"), (0, -1.026e-05, "-1.026e-05")),
        )
    ),
    # §8 the comparison table; the times are printed with a ∼, the rise times in ms
    *(
        _entry(
            f"fopid.{who}_{name}",
            number,
            unit,
            _COMPARISON,
            f"{who.upper()}: {words}",
            printed,
            symbol,
            0.05,
        )
        for who, name, number, unit, words, printed, symbol in (
            ("iopid", "overshoot", 5.959e-3, "", _OVERSHOOT, "5.959e-03", ""),
            ("fopid", "overshoot", 4.497e-3, "", _OVERSHOOT, "4.497e-03", ""),
            ("iopid", "settling_time", 2.056, "s", "settling time", "", "$T_s$"),
            ("fopid", "settling_time", 1.761, "s", "settling time", "", "$T_s$"),
            ("iopid", "rise_time", 0.20326, "s", "rise time", "", "$T_r$"),
            ("fopid", "rise_time", 0.20282, "s", "rise time", "0.202820", "$T_r$"),
        )
    ),
    # §8 the table of the effects of increasing λ and μ
    *(
        _entry(
            f"effects.{order}_{name}",
            number,
            "",
            _EFFECTS_8,
            f"effect of increasing {symbol} on the {name.replace('_', ' ')} {_SIGN}",
            "Crece" if number > 0 else "Decrece",
        )
        for order, symbol, signs in (
            ("lambda", "$\\lambda$", (-1, 1, 1)),
            ("mu", "$\\mu$", (-1, -1, -1)),
        )
        for name, number in zip(("rise_time", "overshoot", "settling_time"), signs, strict=True)
    ),
    # §9 iso-damping band (read off Fig. 48, hence ±50 %) and the Oustaloup filter of Fig. 49
    *(
        _entry(f"stability.{key}", value, unit, section, description, printed, symbol, tolerance)
        for key, value, unit, section, description, printed, symbol, tolerance in (
            ("isodamping_high", 1e3, "rad/s", _FIG48, _BAND.format("upper"), "≈ 10³", "", 0.5),
            ("isodamping_low", 50, "rad/s", _FIG48, _BAND.format("lower"), "≈ 50", "", 0.5),
            ("oustaloup_order", 5, "", _FIG49, "order of the Oustaloup filter", "5", "$N$", 0.01),
            ("oustaloup_low", 1e-4, "rad/s", _FIG49, _CUT.format("lower"), "0.0001", "", 0.01),
            ("oustaloup_high", 1e4, "rad/s", _FIG49, _CUT.format("upper"), "10000", "", 0.01),
        )
    ),
]

#: Every number of the thesis' §6.1.3 effect table and of §7–§9, by key.
VALUES: dict[str, PublishedValue] = {entry.key: entry for entry in _ENTRIES}


def _value(key: str) -> float:
    entry = VALUES.get(key) or thesis_pid.VALUES.get(key) or thesis_model.VALUES[key]
    return float(entry.value)


def implied_improvements() -> dict[str, float]:
    """The relative changes the comparison table of §8 implies, FOPID against IOPID.

    Returns
    -------
    dict of str to float
        ``(FOPID − IOPID)/IOPID`` (dimensionless) of ``"overshoot"``,
        ``"settling_time"`` and ``"rise_time"``, from the printed numbers:
        negative is an improvement.
    """
    return {
        name: _value(f"fopid.fopid_{name}") / _value(f"fopid.iopid_{name}") - 1.0
        for name in ("overshoot", "settling_time", "rise_time")
    }


_IMPLIED = implied_improvements()

_IMPLIED_TEXT = "(implied by the table) the FOPID's {} is {:.{}f} % below the IOPID's"

# The statements of §6.1.3–§10, by section, each as close to the thesis as English allows.
_CLAIM_TEXTS: dict[str, dict[str, str]] = {
    _EFFECTS_6: {
        "effects.integral_slows": (
            "in the time domain the integral action slows the response down: its rise time grows"
        ),
        "effects.derivative_time": (
            "the derivative action reduces the overshoot and the settling time"
        ),
        "effects.integral_s_plane": (
            "in the $s$-plane the integral action moves the poles to the left"
        ),
        "effects.derivative_s_plane": (
            "in the $s$-plane the derivative action moves the zeros and poles to the left"
        ),
        "effects.frequency": (
            "in the frequency domain (the row says Nyquist) the integral action reduces the "
            "magnitude by 20 dB and the phase by $\\pi/2$; the derivative action increases both "
            "by as much"
        ),
    },
    "§7": {
        "fopid.three_modules": (
            "like the integer PID, the fractional PID has three modules (proportional, "
            "integral, derivative), each with its gain, and two more parameters, the exponents"
        ),
        "fopid.exponent_roles": (
            "$\\lambda$ is the fractional exponent of the derivative control and $\\mu$ that of "
            "the integral control"
        ),
        "fopid.bode_slopes": (
            "the controller lets one choose the slopes of the Bode gain and phase at high and "
            "at low frequencies"
        ),
    },
    "§7, eq. 7.1": {
        "fopid.eq71": (
            "$u(t) = K_p e(t) + K_i \\mathcal{D}^{-\\lambda} e(t) + K_d \\mathcal{D}^{\\mu} e(t)$"
        ),
    },
    "§7, eq. 7.2": {
        "fopid.eq72": "$\\mathcal{L}\\{u(t)\\} = K_p + K_i/s^{\\lambda} + K_d s^{\\mu} = C(s)$",
    },
    "§7, after eq. 7.2": {
        "fopid.factored": (
            "therefore $C(s) = k((s/\\omega_f)^{\\lambda+\\mu} + s\\delta_f s^{\\lambda}/\\omega_f"
            " + 1)/s^{\\lambda}$"
        ),
    },
    "§7, Fig. 46": {
        "fopid.point_to_plane": (
            "choosing $\\lambda$ and $\\mu$ extends the four control points of the classical PID "
            "to the quarter plane"
        ),
    },
    _CLASSES: {
        "fopid.classes": (
            "IOPI is $\\lambda = 1$, $\\mu = 0$; IOPID $\\lambda = \\mu = 1$; FOPI "
            "$\\lambda \\in (0, 1)$, $\\mu = 0$; FOPID $\\lambda, \\mu \\in (0, 1)$"
        ),
    },
    "§8": {
        "fopid.tuning_optimization": (
            "tuning is an optimization; a global minimum is not essential, any solution that "
            "meets the conditions fairly well is useful"
        ),
        "fopid.same_gains": (
            "trial and error shows the superiority of the fractional PID and the effect of "
            "$\\mu$ and $\\lambda$, keeping $K_p$, $K_i$, $K_d$ equal to the values of the "
            "previous section for both controllers"
        ),
        "fopid.pulse_no_delay": (
            "the pulse generator has no phase delay (its amplitude, period and width are the "
            "pulse values of §8)"
        ),
        "fopid.disturbance_probe": (
            "an input disturbance on the control signal and an output probe on the angle give "
            "the linearization and the Bode diagrams"
        ),
        "fopid.fomcon": "the fractional PID block is part of the FOMCON toolbox",
        "fopid.trial1_integer": "starting with $\\lambda = \\mu = 1$ gives an integer-order PID",
        "fopid.trial2_result": (
            "with $\\lambda = \\mu = 0.5$ the settling time falls, but the rise time grows and "
            "the overshoot grows by several orders of magnitude"
        ),
        "fopid.trial3_result": (
            "with $\\lambda = 0.35$, $\\mu = 1.5$ the overshoot falls to a satisfactory level, "
            "but the settling time is about that of the integer control, through an oscillation "
            "caused by an overcompensation of the integral action"
        ),
        "fopid.trial4_reason": (
            "the derivative action can be reduced to $\\mu = 1.1$ to obtain the final response"
        ),
        "fopid.satisfactory": "the response obtained is satisfactory in every category",
    },
    "§8, Fig. 47": {
        "fopid.step_input": (
            "the two systems are connected in parallel to the same step input, which ensures "
            "equal conditions (the caption of Fig. 47 says an impulse)"
        ),
    },
    _EQ81: {
        "fopid.eq81": "the final controller is $C(s) = (260 + 21s^{1.1} + 150s^{0.35})/s^{0.35}$",
    },
    _G: {"fopid.g_follows": "$G(s)$, printed after eq. 8.1, follows from it ('∴')"},
    _COMPARISON: {
        "fopid.superior": (
            "the results show that, correctly tuned, the fractional control is superior to the "
            "integer-order control in every respect"
        ),
        "fopid.implied_overshoot": _IMPLIED_TEXT.format(
            "overshoot", -100 * _IMPLIED["overshoot"], 1
        ),
        "fopid.implied_settling_time": _IMPLIED_TEXT.format(
            "settling time", -100 * _IMPLIED["settling_time"], 1
        ),
        "fopid.implied_rise_time": _IMPLIED_TEXT.format(
            "rise time", -100 * _IMPLIED["rise_time"], 2
        ),
    },
    _EFFECTS_8: {
        "effects.lambda_row": (
            "increasing $\\lambda$ decreases the rise time and increases the overshoot and the "
            "settling time"
        ),
        "effects.mu_row": (
            "increasing $\\mu$ decreases the rise time, the overshoot and the settling time"
        ),
    },
    "§9": {
        "stability.riemann_surface": (
            "the stability of a fractional-order control is evaluated on the Riemann surface, a "
            "generalization of the Laplace plane, where Matignon's criterion bounds the stable "
            "region"
        ),
        "stability.direct_comparison": (
            "the two controls are compared directly by Bode diagrams and root loci, after an "
            "Oustaloup filter"
        ),
        "stability.oustaloup_similar": (
            "an Oustaloup filter (eq. 4.4.1) of order $N = 5$ from $\\omega_b$ = 0.0001 to "
            "$\\omega_h$ = 10000 rad/s behaves like the fractional transfer function between "
            "the cut-off frequencies"
        ),
    },
    _FIG48: {
        "stability.fig48": (
            "Fig. 48 has the Bode diagrams of the uncompensated open loop (blue), the loop with "
            "the classical PID (red) and the loop with the fractional PID (yellow)"
        ),
        "stability.isodamping": (
            "the system compensated with the fractional PID has the iso-damping property over a "
            "wide band, from $\\omega \\approx 10^3$ down to $\\omega \\approx 50$ rad/s"
        ),
    },
    _FIG49: {
        "stability.completely_stable": (
            "the function is completely stable, some gains giving an oscillatory response "
            "(root locus of the Oustaloup approximation)"
        ),
    },
    "§10": {
        "fopid.conclusion_linear_region": (
            "the pendulum can be kept in equilibrium against different inputs as long as the "
            "control keeps it within the conditions of the linearization"
        ),
        "fopid.conclusion_pid": (
            "an integer-order PID tuned to the system's parameters and the specifications keeps "
            "the pendulum in equilibrium; the tuning requires solving second-order differential "
            "equations; it is a regulator whose reference is the only equilibrium"
        ),
        "fopid.conclusion_robustness": (
            "the FOPID's extra freedom of tuning improves the control in several criteria, "
            "mainly the robustness to disturbances"
        ),
        "fopid.conclusion_no_analytic": (
            "fractional-order equations have no analytic solution, the main reason they are less "
            "used than integer-order ones; numerical methods approximate them by integer-order "
            "ones"
        ),
        "fopid.conclusion_pole_placement": (
            "the PID was tuned by pole placement; the fractional control used the same gains and "
            "a trial-and-error tuning in Simulink"
        ),
        "fopid.conclusion_superiority": (
            "without a rigorous tuning, the fractional control was shown superior to the integer "
            "one in both the control criteria and stability"
        ),
    },
}

_CLAIMS = [
    _claim(key, section, text)
    for section, texts in _CLAIM_TEXTS.items()
    for key, text in texts.items()
]

#: Every claim of the thesis' §6.1.3 effect table and of §7–§10, by key.
CLAIMS: dict[str, PublishedClaim] = {claim.key: claim for claim in _CLAIMS}


def printed_controller() -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """Eq. 8.1 exactly as printed: numerator and denominator terms.

    Returns
    -------
    num, den : list of (float, float)
        ``(coefficient, power of s)`` pairs, the form
        :class:`~pendulab.fractional.FractionalTF` takes: 260 + 21 s^1.1 + 150 s^0.35
        over s^0.35 (N/rad).
    """
    v = _value
    num = [
        (v("fopid.eq81_ki"), 0.0),
        (v("fopid.eq81_kd"), v("fopid.eq81_kd_power")),
        (v("fopid.eq81_kp"), v("fopid.eq81_kp_power")),
    ]
    return num, [(1.0, v("fopid.eq81_lambda"))]


def printed_loop() -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """The ``G(s)`` printed after eq. 8.1, exactly: numerator and denominator terms.

    Returns
    -------
    num, den : list of (float, float)
        ``(coefficient, power of s)`` pairs, the form
        :class:`~pendulab.fractional.FractionalTF` takes; ``G`` is the open loop
        ``P_pend(s) C(s)`` from the error (rad) to the angle (rad), see
        :func:`consistency_checks`.
    """
    v = _value
    num = [(v(f"fopid.g_num_{n}"), v(f"fopid.g_num_{n}_power")) for n in ("kd", "ki", "kp")]
    return num, [(v(f"fopid.g_den{k}"), float(k)) for k in (3, 2, 1, 0)]


def _check(key: str, recomputed, how: str, finding: str, tolerance: float = 0.01):
    """A check; the default tolerance is for orders and signs, which are exact."""
    return ConsistencyCheck(VALUES[key], recomputed, how, finding, tolerance)


def consistency_checks(section: str | None = None) -> list[ConsistencyCheck]:
    """The printed numbers of §6.1.3–§9 recomputed from the thesis' other printed numbers.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§8"``.

    Returns
    -------
    list of ConsistencyCheck
        In the order of the thesis; some values are checked several ways.
    """
    v = _value
    lam, mu = v("fopid.eq81_lambda"), v("fopid.trial4_mu")
    kd_power = v("fopid.eq81_kd_power")
    n_pend = v("cartpole.pend_num1")  # P_pend = n_pend s / D(s), §3.1.1
    closed_s = v("cartpole.den1") + n_pend * v("fopid.eq81_kp")
    width = v("pulse.period") * v("pulse.width_percent") / 100  # s
    rise_gap = v("fopid.iopid_rise_time") - v("fopid.fopid_rise_time")
    trial34 = math.copysign(1.0, (v("fopid.fopid_settling_time") - v("fopid.iopid_settling_time")))
    trial34 *= math.copysign(1.0, mu - v("fopid.trial3_mu"))
    # Trial 2 -> 3: T_s grew back to about the IOPID's while μ grew (the table: T_s falls), so
    # λ, which fell, must have raised it: the sign of ∂T_s/∂λ is that of the fall of λ.
    trial23 = math.copysign(1.0, v("fopid.trial3_lambda") - v("fopid.trial2_lambda"))
    checks: list[ConsistencyCheck] = []
    for action, power in (("integral", -1), ("derivative", 1)):
        checks += [
            _check(
                f"effects.{action}_magnitude_slope",
                20 * power * math.log10(10.0),
                f"$20\\log_{{10}}|(10j)^{{{power}}}| - 20\\log_{{10}}|j^{{{power}}}|$, "
                "the thesis' $KJ^{\\alpha}$ at $\\alpha = \\pm 1$",
                "The slope is 20 dB per decade, as §6.1.1 and §6.1.3 write; the table drops the "
                "per decade. At order α it is 20α dB/dec.",
                tolerance=1e-9,
            ),
            _check(
                f"effects.{action}_phase",
                power * math.pi / 2,
                f"$\\arg (j\\omega)^{{{power}}}$",
                "The phase of the integer action; at order α it is απ/2.",
                tolerance=1e-9,
            ),
        ]
    checks += [
        _check(
            "effects.integral_rise_time",
            -1.0,
            "§6.1.1: 'a reduction of the rise time'",
            "§6.1.1 says the integral action reduces the rise time; the table closing §6.1.3 "
            "says it increases it.",
        ),
        _check(
            "fopid.factored_middle_order",
            0.0,
            "$(K_d s^{\\lambda+\\mu} + K_p s^{\\lambda} + K_i)/s^{\\lambda}$, eq. 7.2 over "
            "$s^{\\lambda}$",
            "Eq. 7.2 needs $s^{\\lambda}$ in the middle term, giving $K_p$; the printed "
            "$s\\delta_f s^{\\lambda}/\\omega_f$ has $s^{\\lambda+1}$ and gives a derivative "
            "$s$ and no proportional term ($2\\delta_f$ for $s\\delta_f$ would give "
            "$K_p = 2k\\delta_f/\\omega_f$).",
        ),
        *(
            _check(
                f"fopid.trial1_{o}",
                v(f"fopid.table_iopid_{o}"),
                "the IOPID of §7's table",
                "λ = μ = 1 is the IOPID of the table.",
            )
            for o in ("lambda", "mu")
        ),
        _check(
            "fopid.table_fopid_mu_max",
            mu,
            "the $\\mu$ of the tuned FOPID, §8",
            "The tuned FOPID has μ = 1.1 (and the third trial μ = 1.5), outside the table's "
            "FOPID range (0, 1).",
        ),
        _check(
            "fopid.eq81_kp",
            v("rootlocus.kp"),
            "the root-locus $K_p$ of §3.4",
            "'The gains of the previous section' are 150.8/260/21.45; eq. 8.1 has 150/260/21, "
            "the gains the G1 of §3.3 also used: truncated, not equal.",
            tolerance=0.002,
        ),
        _check(
            "fopid.eq81_ki",
            v("rootlocus.ki"),
            "the root-locus $K_i$ of §3.4",
            "The integral gain is that of §3.4.",
            tolerance=0.002,
        ),
        _check(
            "fopid.eq81_kd",
            v("rootlocus.kd"),
            "the root-locus $K_d$ of §3.4",
            "Eq. 8.1 has 21, not the 21.45 of §3.4 (2.1 % less).",
            tolerance=0.002,
        ),
        _check(
            "fopid.eq81_lambda",
            v("fopid.trial3_lambda"),
            "the $\\lambda$ of the third trial, kept in the fourth",
            "The denominator's power is the λ = 0.35 of the tuning.",
        ),
        _check(
            "fopid.eq81_kp_power",
            lam,
            "$K_p s^{\\lambda}/s^{\\lambda} = K_p$",
            "The proportional term is right: $150s^{0.35}/s^{0.35}$.",
        ),
        _check(
            "fopid.eq81_kd_power",
            lam + mu,
            "$K_d s^{\\mu} = K_d s^{\\lambda+\\mu}/s^{\\lambda}$, eq. 7.2 with λ = 0.35, μ = 1.1",
            "Over $s^{0.35}$ the derivative term needs $21s^{1.45}$ in the numerator; the "
            "printed $21s^{1.1}$ is a derivative of order 0.75.",
        ),
        _check(
            "fopid.trial4_mu",
            kd_power - lam,
            "eq. 8.1 expanded: $150 + 260s^{-0.35} + 21s^{0.75}$",
            "Eq. 8.1 as printed has μ = 0.75, not the 1.1 of the tuning.",
        ),
    ]
    for name in ("kd", "ki", "kp"):
        gain = v(f"fopid.eq81_{name}")
        checks.append(
            _check(
                f"fopid.g_num_{name}",
                n_pend * gain,
                f"1.045e-05 × {gain:g}: the numerator of $P_{{pend}}$ times the gain",
                "The coefficient is the numerator of the printed $P_{pend}$ times the gain "
                "of eq. 8.1.",
                tolerance=1e-9,
            )
        )
    checks += [
        _check(
            "fopid.g_num_kd_power",
            1.0 + kd_power - lam,
            "$s \\cdot s^{1.1}/s^{0.35}$: $P_{pend}$ times eq. 8.1 as printed",
            "Eq. 8.1 as printed gives $s^{1.75}$: G(s) was not computed from it.",
        ),
        _check(
            "fopid.g_num_kd_power",
            1.0 + mu,
            "$s \\cdot s^{\\mu}$, μ = 1.1: $P_{pend}$ times eq. 7.2",
            "G(s) is $P_{pend}(s)(150 + 260s^{-0.35} + 21s^{1.1})$, the FOPID of eq. 7.2 with "
            "λ = 0.35, μ = 1.1: right, where eq. 8.1 is not.",
        ),
        *(
            _check(f"fopid.g_num_{n}_power", 1.0 + p - lam, how, f"The {w} term of $P_{{pend}}C$.")
            for n, p, how, w in (
                ("ki", 0.0, "$s \\cdot 260/s^{0.35}$", "integral"),
                (
                    "kp",
                    v("fopid.eq81_kp_power"),
                    "$s \\cdot 150s^{0.35}/s^{0.35}$",
                    "proportional",
                ),
            )
        ),
    ]
    for power in (3, 2, 1, 0):
        checks.append(
            _check(
                f"fopid.g_den{power}",
                v(f"cartpole.den{power}"),
                "the denominator of the printed $P_{pend}$, §3.1.1",
                "The denominator is that of $P_{pend}$ alone: G(s) is the open loop "
                "$P_{pend}C$, not a closed loop.",
                tolerance=1e-9,
            )
        )
    checks += [
        _check(
            "fopid.g_den1",
            closed_s,
            "coefficient of $s$ of $D + N_p s^{0.65}(150s^{0.35} + 260 + 21s^{1.45})$",
            f"A closed loop would have {closed_s:.5g} here, as the G1 of §3.3 has 0.001496: "
            "G(s) is not the closed loop.",
            tolerance=VALUES["fopid.g_den1"].tolerance,
        ),
        _check(
            "fopid.fopid_rise_time",
            v("fopid.iopid_rise_time"),
            "the IOPID's rise time; tolerance the pulse width over it",
            f"The rise times differ by {1e3 * rise_gap:.2f} ms "
            f"({-100 * _IMPLIED['rise_time']:.2f} %), less than the {1e3 * width:g} ms "
            "width of the disturbance pulse: the table does not show a faster rise.",
            tolerance=width / v("fopid.iopid_rise_time"),
        ),
        _check(
            "effects.lambda_rise_time",
            v("effects.integral_rise_time"),
            "the integral action of the table closing §6.1.3",
            "More integral order lowers the rise time here and raises it in §6.1.3's table "
            "(§6.1.1 agrees with this table).",
        ),
        _check(
            "effects.mu_overshoot",
            v("effects.derivative_overshoot"),
            "the derivative action of the table closing §6.1.3",
            "Both tables: the derivative lowers the overshoot.",
        ),
        _check(
            "effects.mu_settling_time",
            v("effects.derivative_settling_time"),
            "the derivative action of the table closing §6.1.3",
            "Both tables: the derivative lowers the settling time.",
        ),
        _check(
            "effects.mu_settling_time",
            trial34,
            "trials 3 → 4: μ from 1.5 to 1.1, $T_s$ from about the IOPID's 2.056 s to 1.761 s",
            "Lowering μ lowered the settling time, the opposite of the table; §8 lowers μ to "
            "shorten it.",
        ),
        _check(
            "effects.lambda_settling_time",
            trial23,
            "trials 2 → 3: λ down, μ up, $T_s$ up from below to about the IOPID's",
            "With the μ row, the table predicts a shorter settling time for trial 3 (both "
            "changes shorten it); §8 reports a longer one, so λ would have to act the other way.",
        ),
    ]
    if section is not None:
        checks = [c for c in checks if c.published.section.startswith(section)]
    return checks
