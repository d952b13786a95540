"""What the lab report publishes: its numbers, its claims, and checks of them against each other.

Every number is stored once, as printed, with its section. Values that the
synthetic truth behind ``data/`` was calibrated to are marked ``calibrated``:
the report's method reproduces them on our recordings *by construction*.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .values import LAB_REPORT, ConsistencyCheck, PublishedClaim, PublishedValue

if TYPE_CHECKING:
    pass

__all__ = ["VALUES", "CLAIMS", "consistency_checks", "transfer_function", "state_space"]


def _lab(key, value, unit, section, description, tolerance=0.05, **extra) -> PublishedValue:
    return PublishedValue(key, value, unit, LAB_REPORT, section, description, tolerance, **extra)


_ENTRIES = [
    # §2.1 signals and ranges
    _lab(
        "ranges.linear",
        30.0,
        "°",
        "§2.1",
        "range of the linear pendulum model, ±",
        symbol="$\\theta$",
    ),
    _lab(
        "ranges.arm_limit", 60.0, "°", "§2.1", "limit of the servo arm angle, ±", symbol="$\\phi$"
    ),
    _lab(
        "ranges.command_limit",
        float(np.pi / 3),
        "rad",
        "§2.1",
        "limit of the servo command, ±",
        symbol="$u$",
        printed="π/3",
    ),
    # §2.2.1 pendulum (the truth was calibrated to the AR(2) coefficients)
    _lab(
        "pendulum.ar_c1",
        1.9902,
        "",
        "§2.2.1",
        "AR(2) coefficient",
        0.005,
        symbol="$-a$",
        calibrated=True,
    ),
    _lab(
        "pendulum.ar_c2",
        -0.9964,
        "",
        "§2.2.1",
        "AR(2) coefficient",
        0.005,
        symbol="$-b$",
        calibrated=True,
    ),
    _lab(
        "pendulum.discrete_pole",
        0.9951 + 0.0785j,
        "",
        "§2.2.1",
        "discrete pole",
        0.01,
        symbol="$p_{d1}$",
        calibrated=True,
    ),
    _lab(
        "pendulum.pole_real",
        -0.1792,
        "rad/s",
        "§2.2.1",
        "continuous pole, real part",
        0.15,
        symbol="$\\mathrm{Re}\\,p_c$",
        calibrated=True,
    ),
    _lab(
        "pendulum.pole_imag",
        7.8748,
        "rad/s",
        "§2.2.1",
        "continuous pole, imaginary part",
        0.01,
        symbol="$\\mathrm{Im}\\,p_c$",
        calibrated=True,
    ),
    _lab(
        "pendulum.a1",
        0.3585,
        "1/s",
        "§2.2.1",
        "denominator coefficient",
        0.15,
        symbol="$a_1 = 2\\zeta\\omega_n$",
        calibrated=True,
    ),
    _lab(
        "pendulum.a0",
        62.04,
        "1/s²",
        "§2.2.1",
        "denominator constant",
        0.02,
        symbol="$a_0 = \\omega_n^2$",
        calibrated=True,
    ),
    # §2.3.1 servo
    _lab("servo.free_gain", 162.2, "1/s²", "§2.3.1", "tfest numerator", symbol="$\\gamma$"),
    _lab("servo.free_beta", 17.93, "1/s", "§2.3.1", "tfest denominator", symbol="$\\beta$"),
    _lab("servo.free_alpha", 153.3, "1/s²", "§2.3.1", "tfest denominator", symbol="$\\alpha$"),
    _lab(
        "servo.free_pole_real",
        -8.9646,
        "rad/s",
        "§2.3.1",
        "tfest pole, real part",
        symbol="$\\mathrm{Re}\\,p_{1,2}$",
    ),
    _lab(
        "servo.free_pole_imag",
        8.5406,
        "rad/s",
        "§2.3.1",
        "tfest pole, imaginary part",
        symbol="$\\mathrm{Im}\\,p_{1,2}$",
    ),
    _lab(
        "servo.rule_constant",
        4.0,
        "",
        "§2.3.1",
        "constant of the settling-time rule",
        symbol="$\\omega t_s$",
        printed="4",
    ),
    _lab("servo.settling_time", 1.3025, "s", "§2.3.1", "average settling time", symbol="$t_s$"),
    _lab(
        "servo.pole",
        -14.6789,
        "rad/s",
        "§2.3.1",
        "critically damped double pole",
        symbol="$p$",
        calibrated=True,
    ),
    _lab(
        "servo.gain",
        240.9646,
        "1/s²",
        "§2.3.1",
        "critically damped numerator",
        symbol="$\\gamma$",
        calibrated=True,
    ),
    # §2.4.1 full plant
    _lab(
        "plant.first_servo_pole",
        -19.0476,
        "rad/s",
        "§2.4.1",
        "servo pole in the first expression of $G(s)$",
        symbol="$p$",
    ),
    _lab(
        "plant.first_numerator",
        240.9646,
        "1/s²",
        "§2.4.1",
        "factor of $K$ in the numerator of the first expression of $G(s)$",
        symbol="$\\gamma$",
    ),
    _lab(
        "plant.numerator",
        -222.15,
        "1/s²",
        "§2.4.1",
        "numerator of $G(s)$",
        symbol="$K\\gamma$",
        calibrated=True,
    ),
    # §2.4.2 state space (row, column from 1)
    _lab(
        "ss.A21",
        -61.8768,
        "1/s²",
        "§2.4.2",
        "pendulum stiffness",
        symbol="$A_{21} = -g/l$",
        calibrated=True,  # -a0 of the AR(2) pendulum, to which the truth was calibrated
    ),
    _lab("ss.A22", -0.3136, "1/s", "§2.4.2", "pendulum damping", symbol="$A_{22} = -b/(m l^2)$"),
    _lab(
        "ss.A23", 222.1301, "1/s²", "§2.4.2", "coupling to the arm", symbol="$A_{23} = -K\\alpha$"
    ),
    _lab(
        "ss.A24",
        26.9333,
        "1/s",
        "§2.4.2",
        "coupling to the arm's rate",
        symbol="$A_{24} = -K\\beta$",
    ),
    _lab("ss.A43", -272.0799, "1/s²", "§2.4.2", "servo stiffness", symbol="$A_{43} = -\\alpha$"),
    _lab("ss.A44", -38.9897, "1/s", "§2.4.2", "servo damping", symbol="$A_{44} = -\\beta$"),
    _lab("ss.B2", -222.1488, "1/s²", "§2.4.2", "input to the pendulum", symbol="$B_2 = K\\gamma$"),
    _lab(
        "ss.B4",
        240.9646,
        "1/s²",
        "§2.4.2",
        "input to the servo",
        symbol="$B_4 = \\gamma$",
        calibrated=True,  # the servo's gamma, to which the truth was calibrated
    ),
    # §2.4.3 delay (the truth's worst dead time is 0.06 s)
    _lab(
        "delay.worst",
        0.06,
        "s",
        "§2.4.3",
        "worst observed dead time",
        symbol="$\\tau$",
        calibrated=True,
    ),
    # §2.4.4 Table 1: percent error over the first 5 s of steps of pi/6 and pi/9 at t = 1 s
    _lab(
        "steps.large",
        float(np.pi / 6),
        "rad",
        "§2.4.4, Table 1",
        "larger step command, ±",
        symbol="$u$",
        printed="π/6",
    ),
    _lab(
        "steps.small",
        float(np.pi / 9),
        "rad",
        "§2.4.4, Table 1",
        "smaller step command, ±",
        symbol="$u$",
        printed="π/9",
    ),
    _lab(
        "steps.time",
        1.0,
        "s",
        "§2.4.4, Table 1",
        "time of the steps, the 1 s of $h(t - 1)$",
        printed="1",
    ),
    _lab("table1.window", 5.0, "s", "§2.4.4, Table 1 caption", "window of the error", printed="5"),
    _lab(
        "table1.header_window",
        0.5,
        "s",
        "§2.4.4, Table 1 header",
        "window of the error, as the header prints it",
        printed="0,5",
    ),
    _lab("table1.plus_pi_6", 2.53, "%", "§2.4.4, Table 1", "error of the $u = +\\pi/6$ step"),
    _lab(
        "table1.minus_pi_6",
        1.20,
        "%",
        "§2.4.4, Table 1",
        "error of the $u = -\\pi/6$ step",
        printed="1.20",
    ),
    _lab(
        "table1.minus_pi_9",
        6.90,
        "%",
        "§2.4.4, Table 1",
        "error of the $u = -\\pi/9$ step",
        printed="6.90",
    ),
    _lab("table1.plus_pi_9", 13.04, "%", "§2.4.4, Table 1", "error of the $u = +\\pi/9$ step"),
    # §3.1 design limits
    _lab(
        "limits.total_delay", 0.065, "s", "§3.1", "dead time plus half a sample", symbol="$\\tau$"
    ),
    _lab(
        "limits.pade_validity",
        15.38,
        "rad/s",
        "§3.1",
        "frequency up to which the Padé approximation is valid",
        symbol="$\\omega$",
    ),
    _lab("limits.phase_budget", 30.0, "°", "§3.1", "phase the delay may cost at crossover"),
    _lab("limits.phase_margin_target", 60.0, "°", "§3.1", "phase margin the budget secures"),
    _lab(
        "limits.crossover_30deg",
        8.0,
        "rad/s",
        "§3.1",
        "largest crossover with at most 30° of delay phase",
        symbol="$\\omega_c$",
        printed="8",
    ),
    # §3.2–3.5 controllers
    _lab(
        "control.ghat_numerator",
        -222.15,
        "1/s²",
        "§3.2",
        "numerator of $\\hat G(s)$, as printed",
    ),
    _lab("control.kp", -0.4, "", "§3.3", "proportional gain", symbol="$k_p$"),
    _lab("control.ki", -5.0, "1/s", "§3.4", "integral gain", symbol="$k_i$"),
    _lab(
        "control.calibration_samples",
        100.0,
        "",
        "§3.4",
        "samples averaged to calibrate the gyro",
        printed="100",
    ),
    _lab(
        "control.pi_reference",
        5.0,
        "°",
        "§3.4.1",
        "reference step of the PI simulation",
        symbol="$\\theta_r$",
        printed="5",
    ),
    _lab(
        "control.pi_steady_error",
        5.0,
        "°",
        "§3.4.1",
        "steady error after the PI step",
        symbol="$e = \\theta_r - \\theta$",
        printed="5",
    ),
    _lab("control.kd", -0.01, "s", "§3.5", "derivative gain", symbol="$k_d$"),
]

#: Every number the lab report publishes, by key.
VALUES: dict[str, PublishedValue] = {entry.key: entry for entry in _ENTRIES}


def _value(key: str) -> float | complex:
    return VALUES[key].value


def _check(key: str, recomputed, how: str, finding: str, tolerance: float = 0.002):
    return ConsistencyCheck(VALUES[key], recomputed, how, finding, tolerance)


_CLAIMS = [
    PublishedClaim(
        "p.stable", LAB_REPORT, "§3.3", "$k_p = -0.4$ stabilizes the plant, with its delay"
    ),
    PublishedClaim(
        "pi.theta_returns",
        LAB_REPORT,
        "§3.4.1",
        "after a 5° reference step, $\\theta$ returns to 0",
    ),
    PublishedClaim(
        "pi.u_ramps", LAB_REPORT, "§3.4.1", "the command $u$ then varies linearly with time"
    ),
    PublishedClaim(
        "pi.bias_drift",
        LAB_REPORT,
        "§3.4",
        "without gyro-bias compensation the servo moves slowly at rest under PI; "
        "averaging the first 100 samples fixes it",
    ),
    PublishedClaim(
        "pd.stable", LAB_REPORT, "§3.5", "the PD loop ($k_d = -0.01$) is stable (Fig. 15)"
    ),
    PublishedClaim(
        "pd.noise",
        LAB_REPORT,
        "§3.5",
        "the derivative amplifies measurement noise; regularizing poles would reduce it",
    ),
    PublishedClaim("pd.formula", LAB_REPORT, "§3.5", "the PD controller is $C(s) = k_p + k_i s$"),
]

#: Every claim of the lab report, by key.
CLAIMS: dict[str, PublishedClaim] = {claim.key: claim for claim in _CLAIMS}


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
        _check(
            "pendulum.discrete_pole",
            complex(z),
            "roots of $z^2 + a z + b$",
            "The discrete poles follow from the printed AR coefficients $-a$ and $-b$.",
        ),
        _check(
            "pendulum.pole_real",
            s.real,
            "$\\mathrm{Re}\\,(\\ln z)/T_s = \\ln b/(2T_s)$ from the printed $b$",
            "The real part follows from the printed $b$ within its rounding.",
            tolerance=rounding_real,
        ),
        _check(
            "pendulum.pole_imag",
            s.imag,
            "$\\mathrm{Im}\\,(\\ln z)/T_s$ from the printed coefficients",
            "The imaginary part follows from the coefficients within rounding.",
        ),
        _check(
            "pendulum.a1",
            -2 * pole.real,
            "$-2\\,\\mathrm{Re}\\,p_c$",
            "The denominator's s coefficient is twice the pole's real part.",
        ),
        _check(
            "pendulum.a0",
            abs(pole) ** 2,
            "$|p_c|^2$",
            "The constant term is the squared pole magnitude.",
        ),
        _check(
            "servo.free_pole_real",
            -_value("servo.free_beta") / 2,
            "$-\\beta/2$",
            "The tfest poles follow from its denominator.",
        ),
        _check(
            "servo.free_pole_imag",
            float(np.sqrt(_value("servo.free_alpha") - _value("servo.free_beta") ** 2 / 4)),
            "$\\sqrt{\\alpha - \\beta^2/4}$",
            "The tfest poles follow from its denominator.",
        ),
        _check(
            "servo.pole",
            -4.0 / settling,
            "$p = -4/t_s$ with the printed $t_s$",
            f"The printed $t_s$ = {settling} s gives $p$ = {-4 / settling:.3f} rad/s, not "
            f"{servo_pole}; $p$ = {servo_pole} needs $t_s$ = {-4 / servo_pole:.4f} s, and "
            f"even $t_s$ measured from the step at 1 s (0.3025 s) gives "
            f"{-4 / (settling - 1):.2f} rad/s.",
        ),
        _check(
            "plant.first_servo_pole",
            servo_pole,
            "the servo pole of §2.3.1",
            "The first expression of $G(s)$ in §2.4.1 uses $(s + 19.0476)^2$ ($t_s$ = 0.21 s "
            "under the same rule), the final one $(s + 14.6789)^2$: they are different models.",
        ),
        _check(
            "ss.A21",
            -(abs(pole) ** 2),
            "$-|p_c|^2$ from §2.2.1",
            "Row 2 of $A$ uses -61.8768, not the -62.04 of the pendulum model.",
        ),
        _check(
            "ss.A22",
            2 * pole.real,
            "$2\\,\\mathrm{Re}\\,p_c$ from §2.2.1",
            "Row 2 of $A$ uses -0.3136, not the -0.3585 of the pendulum model.",
        ),
        _check(
            "ss.A43",
            -(servo_pole**2),
            "$-p^2$ with $p$ = -14.6789",
            "Row 4 of $A$ has $\\alpha$ = 272.08, not $p^2$ = 215.47: its servo poles are real "
            "and distinct (about -9.1 and -29.9 rad/s), not the double pole of §2.3.1.",
        ),
        _check(
            "ss.A44",
            2 * servo_pole,
            "$2p$ with $p$ = -14.6789",
            "Row 4 of $A$ has $\\beta$ = 38.99, not $-2p$ = 29.36.",
        ),
        _check(
            "ss.A23",
            -K * A43,
            "$-K\\alpha$ with $\\alpha$ from row 4",
            f"Row 2 implies $\\alpha$ = {_value('ss.A23') / -K:.2f}, row 4 says {A43:.2f}: "
            "the matrix is not even consistent with itself.",
        ),
        _check(
            "ss.A24",
            -K * A44,
            "$-K\\beta$ with $\\beta$ from row 4",
            f"Row 2 implies $\\beta$ = {_value('ss.A24') / -K:.2f}, row 4 says {A44:.2f}.",
        ),
        _check(
            "ss.B2",
            K * gamma,
            "$K\\gamma$ with $K$ from §2.4.1",
            "$B$ agrees with the transfer function's numerator.",
        ),
    ]
    dead_time = settling - 0.2725  # the dead time that makes -4 / (t_s - 1 s - dead time) = p
    tau = _value("limits.total_delay")
    checks += [
        _check(
            "servo.pole",
            -4.0 / (settling - 1.03),
            "$p = -4/(t_s - 1.03\\,\\mathrm{s})$, with $t_s$ read from the start of the recording",
            "A hypothesis that explains the published pole: the printed $t_s$ counted from "
            "the start of the recording, minus the step at 1 s and about "
            f"{1000 * (dead_time - 1):.0f} ms of dead time, gives the published $p$.",
            tolerance=0.001,
        ),
        _check(
            "limits.pade_validity",
            1.0 / tau,
            "$1/\\tau$ with $\\tau$ = 0.065 s",
            "The 15.38 rad/s is exactly $1/\\tau$: an inversion of the published delay, not a "
            "property of the Padé approximation.",
        ),
        _check(
            "limits.crossover_30deg",
            float(np.deg2rad(_value("limits.phase_budget")) / tau),
            "$30^\\circ/\\tau$",
            "The rule's crossover follows from the published $\\tau$; the report rounds it to 8.",
            tolerance=0.5 / 8.0,
        ),
        _check(
            "control.ghat_numerator",
            -_value("plant.numerator"),
            "$\\hat G = -G$ (§3.1) with the numerator -222.15 of $G$",
            "§3.1 defines $\\hat G = -G$, whose numerator is +222.15, but §3.2 prints $\\hat G$ "
            "with -222.15: the sign is that of $G$.",
        ),
        _check(
            "plant.first_numerator",
            _value("servo.gain"),
            "$\\gamma$ of §2.3.1",
            "The first expression's numerator factor is the servo's $\\gamma$.",
        ),
        _check(
            "table1.header_window",
            _value("table1.window"),
            "the 5 s of Table 1's caption",
            "Table 1's header says 0,5 s where its caption and the text say 5 s.",
        ),
    ]
    if section is not None:
        checks = [c for c in checks if c.published.section.startswith(section)]
    return checks


def transfer_function():
    """``G(s)`` exactly as printed at the end of §2.4.1 (without the delay).

    Returns
    -------
    control.TransferFunction
        From the servo command ``u`` (rad) to the pendulum angle ``theta``
        (rad).
    """
    pole = _value("servo.pole")
    den = np.polymul(
        [1.0, -2 * pole, pole**2], [1.0, _value("pendulum.a1"), _value("pendulum.a0")]
    )
    import control as ct  # here, not at the top: pages that only read values skip it

    return ct.tf(
        [_value("plant.numerator"), 0.0, 0.0], den, inputs="u", outputs="theta", name="G (report)"
    )


def state_space():
    """The four-state model exactly as printed in §2.4.2.

    Returns
    -------
    control.StateSpace
        States ``theta``, ``theta_dot``, ``phi``, ``phi_dot`` (rad, rad/s,
        rad, rad/s); input the servo command ``u`` (rad), output ``theta``
        (rad).
    """
    v = _value
    A = [
        [0.0, 1.0, 0.0, 0.0],
        [v("ss.A21"), v("ss.A22"), v("ss.A23"), v("ss.A24")],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, v("ss.A43"), v("ss.A44")],
    ]
    B = [[0.0], [v("ss.B2")], [0.0], [v("ss.B4")]]
    import control as ct  # here, not at the top: pages that only read values skip it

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
