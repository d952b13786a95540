"""What the thesis publishes about its integer-order PID (§3.3–3.4) and its disturbance (§8).

Every number is stored once, as printed, with its section: the gains of each
controller it simulates (P with ``Kp`` = 10 and 50, PID 100/1/20, the
root-locus PID 150.8/260/21.45), the closed loop ``G1(s)`` it prints, the
root-locus design (settling rule, damping, zeros, target pole, gain and time
constants) and the Simulink pulse that is the 1 N·s disturbance. The model,
the response criteria and eqs. 3.1.2–3.1.3 are in
:mod:`~pendulab.published.thesis_model`. :func:`consistency_checks`
recomputes printed numbers from other printed numbers. Keys start with
``pid.``, ``rootlocus.`` or ``pulse.``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from . import thesis_model
from .thesis_model import _claim, _thesis
from .values import ConsistencyCheck, PublishedClaim, PublishedValue

if TYPE_CHECKING:
    import control as ct

__all__ = ["VALUES", "CLAIMS", "consistency_checks", "closed_loop_transfer_function"]


_ENTRIES = [
    # §3.3 the controllers of Figs. 23-31
    _thesis(
        "pid.p_kp_low",
        10.0,
        "N/rad",
        "§3.3, Fig. 23",
        "proportional gain that does not stabilize",
        symbol="$K_p$",
        printed="10",
    ),
    _thesis(
        "pid.p_kp_high",
        50.0,
        "N/rad",
        "§3.3, Fig. 24",
        "proportional gain with a persistent oscillation",
        symbol="$K_p$",
        printed="50",
    ),
    _thesis("pid.kp", 100.0, "N/rad", "§3.3", "PID proportional gain", symbol="$k_p$"),
    _thesis("pid.ki", 1.0, "N/(rad·s)", "§3.3", "PID integral gain", symbol="$k_i$"),
    _thesis("pid.kd", 20.0, "N·s/rad", "§3.3", "PID derivative gain", symbol="$k_d$"),
    _thesis(
        "pid.claimed_settling_time",
        0.5,
        "s",
        "§3.3",
        "settling time the PID 100/1/20 is said to meet, less than",
        symbol="$t_s$",
    ),
    # §3.3 G1(s), printed after the PID 100/1/20
    _thesis(
        "pid.g1_num2",
        1.045e-05,
        "",
        "§3.3",
        "$G_1(s)$: numerator, coefficient of $s^2$",
        7e-4,
        printed="1.045e-05",
    ),
    _thesis(
        "pid.g1_den4",
        2.3e-06,
        "",
        "§3.3",
        "$G_1(s)$: denominator, coefficient of $s^4$",
        0.03,
        printed="2.3e-06",
    ),
    _thesis(
        "pid.g1_den3",
        0.00022,
        "",
        "§3.3",
        "$G_1(s)$: denominator, coefficient of $s^3$",
        0.03,
        printed="0.00022",
    ),
    _thesis(
        "pid.g1_den2",
        0.001496,
        "",
        "§3.3",
        "$G_1(s)$: denominator, coefficient of $s^2$",
        5e-4,
        printed="0.001496",
    ),
    _thesis(
        "pid.g1_den1",
        0.002708,
        "",
        "§3.3",
        "$G_1(s)$: denominator, coefficient of $s$",
        5e-4,
        printed="0.002708",
    ),
    # §3.4 the root-locus design
    _thesis(
        "rootlocus.settling_constant",
        4.0,
        "",
        "§3.4",
        "constant of the settling-time rule $T_s \\approx 4/(\\zeta\\omega_n)$",
        printed="4",
    ),
    _thesis(
        "rootlocus.decay_rate",
        0.8,
        "1/s",
        "§3.4",
        "required decay rate",
        symbol="$\\zeta\\omega_n$",
        printed="4/5",
    ),
    _thesis("rootlocus.zeta", 0.95, "", "§3.4", "chosen damping ratio", 0.01, symbol="$\\zeta$"),
    _thesis(
        "rootlocus.omega_n",
        -0.824,
        "rad/s",
        "§3.4",
        "natural frequency from $-4/4.75$, also the bound $\\sigma$ the zeros must be left of",
        0.002,
        symbol="$\\omega_n$",
        printed="−0.824",
    ),
    _thesis("rootlocus.zero_1", -3.0, "rad/s", "§3.4", "first controller zero", printed="−3"),
    _thesis("rootlocus.zero_2", -4.0, "rad/s", "§3.4", "second controller zero", printed="−4"),
    _thesis(
        "rootlocus.omega_d",
        1.2,
        "rad/s",
        "§3.4",
        "damped frequency $\\omega_n\\sqrt{1 - \\zeta^2}$",
        0.05,
        symbol="$\\omega_d$",
    ),
    _thesis(
        "rootlocus.target",
        -3.38 + 1.2j,
        "rad/s",
        "§3.4",
        "target closed-loop pole (and its conjugate)",
        0.02,
        symbol="$p$",
    ),
    _thesis(
        "rootlocus.k",
        260.0,
        "N/(rad·s)",
        "§3.4",
        "gain of $C(s) = k(1 + T_1 s)(1 + T_2 s)/s$ from Control System Designer",
        symbol="$k$",
        printed="260",
    ),
    _thesis(
        "rootlocus.time_constant_1",
        0.33,
        "s",
        "§3.4",
        "time constant of the zero at −3",
        symbol="$T_1$",
    ),
    _thesis(
        "rootlocus.time_constant_2",
        0.25,
        "s",
        "§3.4",
        "time constant of the zero at −4",
        symbol="$T_2$",
    ),
    _thesis("rootlocus.kp", 150.8, "N/rad", "§3.4", "root-locus PID", 0.01, symbol="$K_p$"),
    _thesis("rootlocus.ki", 260.0, "N/(rad·s)", "§3.4", "root-locus PID", 0.01, symbol="$K_i$"),
    _thesis("rootlocus.kd", 21.45, "N·s/rad", "§3.4", "root-locus PID", 0.01, symbol="$K_d$"),
    # §8 the Simulink pulse (the 1 N·s disturbance of every comparison)
    _thesis("pulse.amplitude", 1000.0, "N", "§8", "height of the disturbance pulse", 0.001),
    _thesis("pulse.period", 10.0, "s", "§8", "period of the pulse generator", 0.001),
    _thesis(
        "pulse.width_percent",
        0.01,
        "%",
        "§8",
        "pulse width, percent of the period",
        0.001,
        printed="0.01",
    ),
]

#: Every number of the thesis' §3.3–3.4 and of its §8 pulse, by key.
VALUES: dict[str, PublishedValue] = {entry.key: entry for entry in _ENTRIES}


_CLAIMS = [
    _claim(
        "pid.not_for_nonminimum_phase",
        "§3.2",
        "a PID is of no use for a system without minimum phase, that is, a non-causal system",
    ),
    _claim(
        "pid.p_locus",
        "§3.3",
        "the 4 poles move along the asymptotes as the gain $K_i$ goes from 0 to infinity "
        "(of the P controller)",
    ),
    _claim("pid.p10_unstable", "§3.3, Fig. 23", "P with $K_p = 10$ does not stabilize the pole"),
    _claim(
        "pid.p50_oscillates",
        "§3.3, Fig. 24",
        "with $K_p = 50$ the pole oscillates about equilibrium without reaching stability: "
        "a steady-state error",
    ),
    _claim(
        "pid.integrator_removes_pole",
        "§3.3",
        "multiplying by $1/s$ removes a pole, since the multiplicity of the denominator falls",
    ),
    _claim(
        "pid.pi_unstable",
        "§3.3, Figs. 26–27",
        "a PI reduces the steady-state error but the system stays unstable (gains not printed)",
    ),
    _claim(
        "pid.stable_meets_criteria",
        "§3.3, Fig. 29",
        "the PID $k_p = 100$, $k_i = 1$, $k_d = 20$ is stable and meets the criteria "
        "(settling time $< 0.5$ s, largest amplitude $< 0.05$ rad)",
    ),
    _claim(
        "pid.g1_is_pid_100",
        "§3.3",
        "$G_1(s)$ is the closed loop of that PID",
    ),
    _claim(
        "pid.cart_drift",
        "§3.3, Fig. 31",
        "the angle is stabilized but the cart moves at a constant velocity in the negative "
        "direction",
    ),
    _claim(
        "rootlocus.k_limits",
        "§3.4",
        "as $k \\to 0$, $P(s) = 0$ gives the open-loop zeros; as $k \\to \\infty$, $Q(s)$ "
        "gives the closed-loop zeros",
    ),
    _claim(
        "rootlocus.asymptotes",
        "§3.4",
        "asymptote angles $(2q + 1)/(n - m) \\times 180°$ with $q = n - m - 1$",
    ),
    _claim(
        "rootlocus.zeros_move_right",
        "§3.4",
        "real zeros move the two dominant poles to the right half-plane side "
        "('se puede pasar los polos al lado derecho colocando ceros reales')",
    ),
    _claim(
        "rootlocus.zeta_bounds_angle",
        "§3.4",
        "$\\zeta \\approx 0.95$ ensures the pole does not move more than 0.05 rad",
    ),
    _claim(
        "rootlocus.zeta_negative",
        "§3.4",
        "$\\zeta$ is the cosine of an angle between $\\pi/2$ and $3\\pi/2$, so its values "
        "are negative",
    ),
    _claim(
        "rootlocus.target_on_locus",
        "§3.4",
        "the target $p = -3.38 \\pm 1.2i$ is where the criteria cross the root locus",
    ),
    _claim(
        "rootlocus.magnitude_condition",
        "§3.4",
        "$C(s) = k\\prod|s - z_i|/\\prod|s - p_i|$, so the gain at the target is "
        "$k = \\prod|s - p_i|/\\prod|s - z_i|$",
    ),
    _claim(
        "rootlocus.satisfactory",
        "§3.4, Fig. 37",
        "the compensated response to the impulse is satisfactory",
    ),
    _claim(
        "windup.held_pendulum",
        "§3.4",
        "holding the pole at $\\theta(0) \\neq 0$ winds the integrator up; with the actuator "
        "saturated the overshoot is much larger, a source of instability",
    ),
    _claim(
        "windup.clamping",
        "§3.4, Fig. 38",
        "clamping switches the integrator off when the command is saturated and has the "
        "sign of the error",
    ),
    _claim(
        "filter.block_algebra",
        "§3.4, Fig. 41",
        "$s\\omega/(s + \\omega) = 1/(1 + \\omega/s)$, the filtered derivative with $N = \\omega$",
    ),
]

#: Every claim of the thesis' §3.2–3.4, by key.
CLAIMS: dict[str, PublishedClaim] = {claim.key: claim for claim in _CLAIMS}


def _value(key: str) -> float | complex:
    if key in VALUES:
        return VALUES[key].value
    return thesis_model.VALUES[key].value


def _check(key: str, recomputed, how: str, finding: str, tolerance: float = 0.002):
    entry = VALUES[key] if key in VALUES else thesis_model.VALUES[key]
    return ConsistencyCheck(entry, recomputed, how, finding, tolerance)


def _closed_loop_denominator(kp: float, ki: float, kd: float) -> np.ndarray:
    """``s D(s) + N (kd s^2 + kp s + ki) s`` from the printed MATLAB ``P_pend = N s / D(s)``."""
    n = float(_value("cartpole.pend_num1"))
    d = np.array([float(_value(f"cartpole.den{k}")) for k in (3, 2, 1, 0)])
    return np.polyadd(np.polymul(d, [1.0, 0.0]), n * np.array([kd, kp, ki, 0.0]))


def consistency_checks(section: str | None = None) -> list[ConsistencyCheck]:
    """The thesis' §3.3–3.4 numbers recomputed from its other printed numbers.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§3.4"``.

    Returns
    -------
    list of ConsistencyCheck
        In the order of the thesis; some values are checked several ways.
    """
    k = float(_value("rootlocus.k"))
    T1, T2 = float(_value("rootlocus.time_constant_1")), float(_value("rootlocus.time_constant_2"))
    z1, z2 = float(_value("rootlocus.zero_1")), float(_value("rootlocus.zero_2"))
    zeta = float(_value("rootlocus.zeta"))
    rate = _value("rootlocus.settling_constant") / _value("cartpole.spec_settling_time")
    omega_n = rate / zeta
    target = complex(_value("rootlocus.target"))
    stated = _closed_loop_denominator(
        float(_value("pid.kp")), float(_value("pid.ki")), float(_value("pid.kd"))
    )
    rounded = _closed_loop_denominator(150.0, 260.0, 21.0)
    designed = _closed_loop_denominator(
        float(_value("rootlocus.kp")), float(_value("rootlocus.ki")), float(_value("rootlocus.kd"))
    )
    checks = [
        _check(
            "pid.claimed_settling_time",
            _value("cartpole.spec_settling_time"),
            "the settling criterion of §3.1.1",
            "§3.3 says the PID meets a settling time under 0.5 s; the criterion of §3.1.1 is "
            "5 s (0.5 s is the criterion for the cart's rise time).",
        ),
        _check(
            "pid.g1_num2",
            _value("cartpole.pend_num1"),
            "the numerator of the printed $P_{pend}$, times $s$",
            "The numerator is that of $P_{pend}$ times $s$, as $P/(1 + CP)$ gives.",
            tolerance=7e-4,
        ),
    ]
    for power, key in ((3, "pid.g1_den3"), (2, "pid.g1_den2"), (1, "pid.g1_den1")):
        tolerance = VALUES[key].tolerance
        checks += [
            _check(
                key,
                stated[4 - power],
                f"coefficient of $s^{power}$ of $s D + N(k_d s^2 + k_p s + k_i)s$, PID 100/1/20",
                "$G_1$ is not the closed loop of the PID 100/1/20 printed just before it "
                f"(that gives {stated[1]:.4g} s³ + {stated[2]:.4g} s² + {stated[3]:.3g} s).",
                tolerance=tolerance,
            ),
            _check(
                key,
                rounded[4 - power],
                "the same with $K_p = 150$, $K_i = 260$, $K_d = 21$ (the gains of eq. 8.1)",
                "$G_1$ is the closed loop of the root-locus PID rounded to 150/260/21, the gains "
                "§8 uses (within the rounding of the printed 1.045e-05, ±0.05 %).",
                tolerance=max(tolerance, 1e-3),
            ),
        ]
    checks += [
        _check(
            "pid.g1_den2",
            designed[2],
            "the same with the printed 150.8/260/21.45",
            f"With $K_p = 150.8$ the coefficient would be {designed[2]:.5g}: $G_1$ used 150.",
            tolerance=VALUES["pid.g1_den2"].tolerance,
        ),
        _check(
            "rootlocus.decay_rate",
            rate,
            "$4/T_s$ with the 5 s criterion",
            "The required decay rate follows from the settling rule.",
        ),
        _check(
            "rootlocus.omega_n",
            -omega_n,
            "$-4/4.75 = -(4/5)/0.95$, keeping the thesis' sign",
            f"$4/4.75$ is {omega_n:.4f}, not 0.824 (a digit transposition); and $\\omega_n$ "
            "is a magnitude, never negative: the bound on the real part is "
            f"$\\sigma < -\\zeta\\omega_n$ = −{rate:g}.",
        ),
        _check(
            "rootlocus.omega_d",
            omega_n * math.sqrt(1 - zeta**2),
            "$\\omega_n\\sqrt{1 - \\zeta^2}$ with $\\omega_n$ = 0.842, $\\zeta$ = 0.95",
            f"The thesis' own $\\omega_n$ and $\\zeta$ give $\\omega_d$ = "
            f"{omega_n * math.sqrt(1 - zeta**2):.3f} rad/s, not 1.2.",
            tolerance=VALUES["rootlocus.omega_d"].tolerance,
        ),
        _check(
            "rootlocus.target",
            complex(-rate, omega_n * math.sqrt(1 - zeta**2)),
            "$-\\zeta\\omega_n + j\\omega_n\\sqrt{1 - \\zeta^2}$ from the thesis' $\\zeta$, $T_s$",
            "The specification gives −0.8 ± 0.263j; the target −3.38 ± 1.2j is read off the "
            "figure, not derived.",
            tolerance=VALUES["rootlocus.target"].tolerance,
        ),
        _check(
            "rootlocus.zeta",
            -target.real / abs(target),
            "$\\cos(\\pi - \\arg p)$ of the target",
            f"The target has $\\zeta$ = {-target.real / abs(target):.3f} (about the 0.95 "
            f"chosen) but $\\omega_n$ = {abs(target):.2f} rad/s: a settling time of about "
            f"{4 / -target.real:.2f} s, far inside the 5 s criterion.",
            tolerance=0.01,
        ),
        _check(
            "rootlocus.time_constant_1",
            -1.0 / z1,
            "$-1/z_1$ with $z_1 = -3$",
            "0.33 s is 1/3 rounded to two decimals.",
            tolerance=0.011,
        ),
        _check(
            "rootlocus.time_constant_2",
            -1.0 / z2,
            "$-1/z_2$ with $z_2 = -4$",
            "0.25 s is exactly 1/4.",
        ),
        _check(
            "rootlocus.kp",
            k * (T1 + T2),
            "$k(T_1 + T_2)$ with the printed time constants",
            "Expanding $260(1 + 0.33s)(1 + 0.25s)/s$ gives the printed $K_p$.",
        ),
        _check(
            "rootlocus.kp",
            k * (-1 / z1 - 1 / z2),
            "$k(1/3 + 1/4)$ with the zeros −3 and −4",
            "With the zeros exactly at −3 and −4, $K_p$ = 151.67: the rounded 0.33 s moved the "
            "zero to −1/0.33 = −3.03.",
        ),
        _check(
            "rootlocus.kd",
            k * T1 * T2,
            "$k T_1 T_2$ with the printed time constants",
            "Expanding the printed $C(s)$ gives the printed $K_d$.",
        ),
        _check(
            "rootlocus.kd",
            k / (z1 * z2),
            "$k/(z_1 z_2)$ with the zeros −3 and −4",
            "With the zeros exactly at −3 and −4, $K_d$ = 21.67 (1 % more).",
        ),
        _check(
            "rootlocus.ki",
            k,
            "$k$: the time-constant gain is the integral gain",
            "$k = 260$ of the time-constant form is $K_i$; the root-locus gain of "
            "$K(s - z_1)(s - z_2)/s$ is $K = K_d$.",
        ),
        _check(
            "cartpole.impulse",
            _value("pulse.amplitude")
            * _value("pulse.period")
            * _value("pulse.width_percent")
            / 100,
            "1000 N × 0.01 % of 10 s",
            "The Simulink pulse of §8 is 1000 N for 1 ms: an impulse of 1 N·s (a force times a "
            "time), not the N·s⁻¹ printed in §2.8.",
            tolerance=1e-9,
        ),
    ]
    if section is not None:
        checks = [c for c in checks if c.published.section.startswith(section)]
    return checks


def closed_loop_transfer_function() -> ct.TransferFunction:
    """``G1(s)`` exactly as printed in §3.3.

    Returns
    -------
    control.TransferFunction
        From the disturbance force (N) to the pole angle (rad), with the
        pole-zero pair at the origin as printed.
    """
    v = _value
    import control as ct  # here, not at the top: pages that only read values skip it

    return ct.tf(
        [v("pid.g1_num2"), 0.0, 0.0],
        [v("pid.g1_den4"), v("pid.g1_den3"), v("pid.g1_den2"), v("pid.g1_den1"), 0.0],
        inputs="d",
        outputs="theta",
        name="G1 (thesis)",
    )
