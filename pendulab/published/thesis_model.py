"""What the thesis publishes about the pendulum and the cart-pole model (§2, and §3.1.1).

Every number is stored once, as printed, with its section: the parameters,
the MATLAB output of §3.1.1 (transfer-function coefficients, poles, zeros), the
numeric equations 3.1.2–3.1.3, the response criteria, and the figures' set-ups.
:func:`consistency_checks` recomputes the printed numbers from the other
printed numbers and the thesis' own (corrected) formulas, which is how its
errors show. Keys start with ``cartpole.`` (the cart-pole) or ``physics.``
(the pendulum physics of §2.1–2.5).

The thesis never prints ``g``. Its eq. 3.1.2 has ``10791/1100 = 9.81``
exactly, and ``g = 9.81 m/s²`` reproduces its MATLAB output; ``g = 9.8``
does not (:data:`GRAVITY` and the checks).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .values import THESIS, ConsistencyCheck, PublishedClaim, PublishedValue

if TYPE_CHECKING:
    import control as ct

__all__ = ["VALUES", "CLAIMS", "GRAVITY", "consistency_checks", "transfer_functions"]


def _thesis(key, value, unit, section, description, tolerance=0.05, **extra) -> PublishedValue:
    return PublishedValue(key, value, unit, THESIS, section, description, tolerance, **extra)


_MATLAB = "§3.1.1"  # the MATLAB output follows the parameters of 3.1.1, inside §2.8

_ENTRIES = [
    # §2.4 simple pendulum
    _thesis(
        "physics.sin_linear_1pct",
        14.0,
        "°",
        "§2.4",
        "largest angle where $\\sin\\theta \\approx \\theta$ is within 1 %",
        0.01,
        symbol="$\\theta$",
        printed="14",
    ),
    _thesis("physics.fig4_length", 1.0, "m", "§2.4, Fig. 4", "pendulum length", symbol="$\\ell$"),
    _thesis(
        "physics.fig4_initial_angle",
        0.1 * math.pi,
        "rad",
        "§2.4, Fig. 4",
        "initial angle",
        symbol="$\\theta(0)$",
        printed="0.1π",
    ),
    # §2.5 damped pendulum
    _thesis("physics.fig6_mass", 10.0, "kg", "§2.5, Fig. 6", "overdamped example: mass"),
    _thesis("physics.fig6_length", 1.0, "m", "§2.5, Fig. 6", "overdamped example: length"),
    _thesis(
        "physics.fig6_damping",
        100.0,
        "N·m·s/rad",
        "§2.5, Fig. 6",
        "overdamped example: damping coefficient (unit not printed)",
        symbol="$b$",
    ),
    _thesis(
        "physics.fig8_damping",
        0.7,
        "N·m·s/rad",
        "§2.5, Figs. 8–9",
        "underdamped example: friction coefficient (unit not printed)",
        symbol="$c$",
    ),
    # §2.7 the nonlinear simulation of Figs. 12–15
    _thesis(
        "cartpole.initial_angle",
        0.01,
        "rad",
        "§2.7.15",
        "initial pole angle of the Simulink simulations (Figs. 13, 15)",
        symbol="$\\theta(0)$",
    ),
    _thesis(
        "cartpole.fig14_window",
        0.05,
        "s",
        "§2.7.15, Fig. 14",
        "time range '(0:0.05)' of the approximately linear behaviour (or a MATLAB step)",
        printed="(0:0.05)",
    ),
    # §2.8 the test inputs
    _thesis(
        "cartpole.impulse",
        1.0,
        "N·s",
        "§2.8",
        "force impulse of the open-loop and design tests",
        symbol="$\\delta$",
        printed="1 N·s⁻¹",
    ),
    _thesis("cartpole.step", 0.2, "m", "§2.8", "step of the cart position", symbol="$u(t)$"),
    # §3.1.1 parameters (printed just before §3, inside §2.8.10)
    _thesis("cartpole.cart_mass", 0.5, "kg", "§3.1.1", "cart mass", symbol="$m_1$"),
    _thesis("cartpole.pole_mass", 0.2, "kg", "§3.1.1", "pole mass", symbol="$m_2$"),
    _thesis(
        "cartpole.cart_friction",
        0.1,
        "N·s/m",
        "§3.1.1",
        "cart friction (unit not printed)",
        symbol="$\\mu$",
    ),
    _thesis(
        "cartpole.inertia", 0.006, "kg·m²", "§3.1.1", "pole's moment of inertia", symbol="$I$"
    ),
    _thesis("cartpole.length", 0.3, "m", "§3.1.1", "pivot to centre of mass", symbol="$\\ell$"),
    # §3.1.1 eqs. 3.1.2-3.1.3, signed coefficients as printed
    _thesis(
        "cartpole.eq312_x_coeff",
        1100.0,
        "",
        "§3.1.1, eq. 3.1.2",
        "coefficient of $\\ddot x$ in $\\ddot\\phi = (1100\\ddot x - 10791\\phi)/484$",
        0.002,
    ),
    _thesis(
        "cartpole.eq312_phi_coeff",
        -10791.0,
        "",
        "§3.1.1, eq. 3.1.2",
        "coefficient of $\\phi$ in eq. 3.1.2",
        0.002,
    ),
    _thesis(
        "cartpole.eq312_denominator", 484.0, "", "§3.1.1, eq. 3.1.2", "denominator of eq. 3.1.2"
    ),
    _thesis(
        "cartpole.eq313_force_coeff",
        350.0,
        "",
        "§3.1.1, eq. 3.1.3",
        "coefficient of $F - \\mu\\dot x$ in "
        "$\\ddot x = (350(F - \\mu\\dot x) - 21\\ddot\\phi)/245$",
        0.002,
    ),
    _thesis(
        "cartpole.eq313_phi_coeff",
        -21.0,
        "",
        "§3.1.1, eq. 3.1.3",
        "coefficient of $\\ddot\\phi$ in eq. 3.1.3",
        0.002,
    ),
    _thesis(
        "cartpole.eq313_denominator", 245.0, "", "§3.1.1, eq. 3.1.3", "denominator of eq. 3.1.3"
    ),
    # §3.1.1 response criteria
    _thesis(
        "cartpole.spec_settling_time",
        5.0,
        "s",
        "§3.1.1",
        "settling time of $x$ and $\\theta$ for the impulse, less than",
        symbol="$t_s$",
        printed="5",
    ),
    _thesis(
        "cartpole.spec_rise_time",
        0.5,
        "s",
        "§3.1.1",
        "rise time of $x$, less than",
        symbol="$t_r$",
    ),
    _thesis(
        "cartpole.spec_impulse_angle",
        0.05,
        "rad",
        "§3.1.1",
        "largest pole angle for the impulse",
        symbol="$\\theta$",
    ),
    _thesis(
        "cartpole.spec_step_angle",
        0.35,
        "rad",
        "§3.1.1",
        "largest pole angle for the step",
        symbol="$\\theta$",
    ),
    # §3.1.1 MATLAB: tf(P_pend), tf(P_cart); coefficients are the monic ones times q^3
    _thesis(
        "cartpole.pend_num1",
        1.045e-05,
        "",
        _MATLAB,
        "MATLAB tf($P_\\mathrm{pend}$): numerator, coefficient of $s$",
        7e-4,
        printed="1.045e-05",
    ),
    _thesis(
        "cartpole.den3",
        2.3e-06,
        "",
        _MATLAB,
        "MATLAB tf($P_\\mathrm{pend}$), tf($P_\\mathrm{cart}$): denominator, coefficient of $s^3$ "
        "($s^4$ for $P_\\mathrm{cart}$)",
        0.03,
        printed="2.3e-06",
    ),
    _thesis(
        "cartpole.den2",
        4.182e-07,
        "",
        _MATLAB,
        "MATLAB denominator, coefficient of $s^2$ ($s^3$ for $P_\\mathrm{cart}$)",
        2e-4,
        printed="4.182e-07",
    ),
    _thesis(
        "cartpole.den1",
        -7.179e-05,
        "",
        _MATLAB,
        "MATLAB denominator, coefficient of $s$ ($s^2$ for $P_\\mathrm{cart}$)",
        1e-4,
        printed="-7.179e-05",
    ),
    _thesis(
        "cartpole.den0",
        -1.026e-05,
        "",
        _MATLAB,
        "MATLAB denominator, constant ($s$ for $P_\\mathrm{cart}$)",
        7e-4,
        printed="-1.026e-05",
    ),
    _thesis(
        "cartpole.cart_num2",
        4.182e-06,
        "",
        _MATLAB,
        "MATLAB tf($P_\\mathrm{cart}$): numerator, coefficient of $s^2$",
        2e-4,
        printed="4.182e-06",
    ),
    _thesis(
        "cartpole.cart_num0",
        -0.0001026,
        "",
        _MATLAB,
        "MATLAB tf($P_\\mathrm{cart}$): numerator, constant",
        7e-4,
        printed="-0.0001026",
    ),
    # §3.1.1 MATLAB: zpkdata
    _thesis(
        "cartpole.pole_unstable",
        5.568,
        "rad/s",
        _MATLAB,
        "open-loop pole in the right half-plane",
        2e-5,
        symbol="$p_1$",
        printed="5.5680",
    ),
    _thesis(
        "cartpole.pole_fast",
        -5.6069,
        "rad/s",
        _MATLAB,
        "open-loop fast stable pole",
        2e-5,
        symbol="$p_2$",
    ),
    _thesis(
        "cartpole.pole_slow",
        -0.1428,
        "rad/s",
        _MATLAB,
        "open-loop slow stable pole",
        5e-4,
        symbol="$p_3$",
    ),
    _thesis(
        "cartpole.cart_zero",
        4.9523,
        "rad/s",
        _MATLAB,
        "zeros of $P_\\mathrm{cart}$, ±",
        2e-5,
        symbol="$z$",
    ),
]

#: Every number of the thesis' §2 (and the model half of §3.1.1), by key.
VALUES: dict[str, PublishedValue] = {entry.key: entry for entry in _ENTRIES}

#: The gravity that reproduces the thesis' numbers (m/s²): eq. 3.1.2's 10791/1100.
GRAVITY = 9.81


def _claim(key: str, section: str, text: str) -> PublishedClaim:
    return PublishedClaim(key, THESIS, section, text)


_CLAIMS = [
    _claim(
        "physics.no_analytic_solution",
        "§2.4",
        "$\\ddot\\theta = -\\omega_0^2\\sin\\theta$ (eq. 2.4.4) is a partial differential "
        "equation without an analytic solution",
    ),
    _claim(
        "physics.harmonic_solution",
        "§2.4",
        "with $\\theta(0) = 0$, $\\theta(t) = -\\frac{\\dot\\theta_0}{\\omega_0}\\sin\\omega_0 t$ "
        "(eq. 2.4.14)",
    ),
    _claim(
        "physics.rod_period",
        "§2.4",
        "the rod pivoted at its end has the period $T = 2\\pi\\sqrt{2\\ell/(3g)}$ (eq. 2.4.15)",
    ),
    _claim(
        "physics.damping_torque",
        "§2.5",
        "the damping torque is inversely proportional to the angular velocity",
    ),
    _claim(
        "physics.regimes",
        "§2.5",
        "$\\gamma^2 > 4\\omega_0^2$: no oscillation; $\\gamma^2 < 4\\omega_0^2$: oscillation; "
        "$\\gamma^2 = 4\\omega_0^2$: back to equilibrium in the least time",
    ),
    _claim(
        "physics.damped_frequency",
        "§2.5",
        "the damped frequency is $\\omega' = \\sqrt{(4\\omega_0^2 - \\gamma^2)/2}$",
    ),
    _claim(
        "physics.damped_solution",
        "§2.5",
        "the underdamped pendulum with $\\theta(0) = 0$ moves as "
        "$\\theta(t) = -\\frac{\\dot\\theta_0}{\\omega'}\\sin\\omega' t$ (eq. 2.5.6)",
    ),
    _claim(
        "physics.overdamped_no_return",
        "§2.5",
        "an overdamped ideal pendulum does not return to its equilibrium, since "
        "$\\theta(t) \\to 0$ as $t \\to \\infty$",
    ),
    _claim(
        "physics.second_equilibrium",
        "§2.5",
        "$\\phi = n\\pi - \\pi/2$; for even $n$ a second, unstable equilibrium appears "
        "(eq. 2.5.7)",
    ),
    _claim(
        "cartpole.coulomb_mass_ratio",
        "§2.6.16",
        "the cart's Coulomb friction $-\\mu_1 m_1 g\\,\\mathrm{sgn}(\\dot x)$ assumes "
        "$m_1 \\ll m_2$",
    ),
    _claim(
        "cartpole.newton_equals_lagrange",
        "§2.7.15",
        "Lagrange's equations give the same equations of motion as Newton's (2.7.9, 2.7.10)",
    ),
    _claim(
        "cartpole.delta_a",
        "§2.7.15",
        "the determinant of eq. 2.7.14's matrix is "
        "$\\Delta_A = m_2\\ell(m_1 + m_2) - m_2^2\\ell\\cos^2\\theta$",
    ),
    _claim(
        "cartpole.linearization_point",
        "§2.7.17",
        "the inverted pendulum is linearized at $\\theta = \\pi + \\phi$, "
        "$\\cos\\theta \\approx -1$, $\\sin\\theta \\approx -\\phi$",
    ),
    _claim(
        "cartpole.eq2722",
        "§2.7.17",
        "$\\ddot\\phi = (\\ddot x m_2\\ell - m_2\\ell g\\phi)/(I + m_2\\ell)$ (eq. 2.7.22) "
        "and the matrix form 2.7.24",
    ),
    _claim(
        "cartpole.linear_follows_nonlinear",
        "§2.7.17",
        "the linearized system behaves very much like the real one for very small angles "
        "(Figs. 13, 15)",
    ),
    _claim("cartpole.p_pend_formula", "§2.8", "$P_1(s) = \\Phi(s)/U(s)$ is eq. 2.8.6"),
    _claim("cartpole.q_formula", "§2.8", "$q = (m_1 + m_2)(I + m_2\\ell^2) - (m_2\\ell)$"),
    _claim(
        "cartpole.p_cart_formula",
        "§2.8",
        "$P_2(s) = X(s)/U(s) = \\frac{(m_2\\ell/q)\\,s}{s^3 + \\dots}$ (eq. 2.8.7, the same "
        "expression as $P_1$)",
    ),
    _claim(
        "cartpole.state_space",
        "§2.8",
        "the linearized model is eq. 2.8.8, with denominators $I(m_1 + m_2) + m_1 m_2\\ell^2$",
    ),
    _claim("cartpole.impulse_unit", "§2.8", "the test impulse is $1\\ \\mathrm{N\\,s^{-1}}$"),
    _claim(
        "cartpole.same_poles",
        _MATLAB,
        "both transfer functions have the same poles, only their zeros differ",
    ),
    _claim(
        "cartpole.open_loop_unstable",
        _MATLAB,
        "the open loop is unstable: the pole at 5.5680 lies in the right half-plane",
    ),
    _claim(
        "cartpole.bode_margins",
        "§2.8.9",
        "the gain margin is how close $|\\beta G_{OL}(\\omega_{0\\,dB})|$ is to 1, the phase "
        "margin how close $-|\\beta G_{OL}(\\omega_{180})|$ is to 1 (Barkhausen)",
    ),
    _claim(
        "cartpole.negative_eigenvalues",
        "§2.8.10",
        "the system is stable if its eigenvalues are negative, unstable if they are positive",
    ),
    _claim(
        "cartpole.pole_angle_criterion",
        "§2.8.10",
        "a pole is stable if $3\\pi/2 > |\\arg p| > \\pi/2$",
    ),
]

#: Every claim of the thesis' §2, by key.
CLAIMS: dict[str, PublishedClaim] = {claim.key: claim for claim in _CLAIMS}


def _value(key: str) -> float:
    return float(VALUES[key].value)


def _check(key: str, recomputed, how: str, finding: str, tolerance: float = 0.002):
    return ConsistencyCheck(VALUES[key], recomputed, how, finding, tolerance)


def _printed_parameters() -> tuple[float, float, float, float, float]:
    return tuple(
        _value(f"cartpole.{name}")
        for name in ("cart_mass", "pole_mass", "cart_friction", "inertia", "length")
    )


def _q(squared: bool = True) -> float:
    M, m, _, inertia, l_ = _printed_parameters()
    return (M + m) * (inertia + m * l_**2) - ((m * l_) ** 2 if squared else m * l_)


def _monic_cubic(gravity: float, q: float) -> np.ndarray:
    """Denominator of eq. 2.8.6 with the printed parameters."""
    M, m, b, inertia, l_ = _printed_parameters()
    return np.array(
        [
            1.0,
            b * (inertia + m * l_**2) / q,
            -(M + m) * m * l_ * gravity / q,
            -b * m * gravity * l_ / q,
        ]
    )


def _poles(denominator) -> dict[str, complex]:
    roots = np.roots(denominator)
    roots = roots[np.argsort(-roots.real)]  # unstable, slow, fast
    return {"unstable": roots[0], "slow": roots[1], "fast": roots[2]}


def consistency_checks(section: str | None = None) -> list[ConsistencyCheck]:
    """The thesis' §2 numbers recomputed from its other numbers and its (corrected) formulas.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§3.1.1"``.

    Returns
    -------
    list of ConsistencyCheck
        In the order of the thesis; some values are checked several ways
        (``g = 9.81`` against ``g = 9.8``, ``q`` squared or as printed).
    """
    M, m, b, inertia, l_ = _printed_parameters()
    jp = inertia + m * l_**2
    q, q_printed = _q(), _q(squared=False)
    g_eq312 = -_value("cartpole.eq312_phi_coeff") / _value("cartpole.eq312_x_coeff")
    right = _poles(_monic_cubic(GRAVITY, q))
    g98 = _poles(_monic_cubic(9.8, q))
    wrong_q = _poles(_monic_cubic(GRAVITY, q_printed))
    printed_den = [_value(f"cartpole.den{k}") for k in (3, 2, 1, 0)]
    from_printed = _poles(printed_den)
    d312 = _value("cartpole.eq312_denominator")
    d313 = _value("cartpole.eq313_denominator")
    scale = q**3
    cubic = _monic_cubic(GRAVITY, q) * scale
    pole_how = "roots of eq. 2.8.6 with the printed parameters, $q = 0.0132$, $g = 9.81$"
    checks = [
        _check(
            "cartpole.eq312_phi_coeff",
            -_value("cartpole.eq312_x_coeff") * GRAVITY,
            "$-1100\\,g$ with $g = 9.81$",
            "The ratio of the two coefficients of eq. 3.1.2 is exactly 9.81: the thesis uses "
            "$g = 9.81$ m/s² (9.8 would give −10780).",
        ),
        _check(
            "cartpole.eq312_x_coeff",
            d312 * m * l_ / jp,
            "$484\\, m_2\\ell/(I + m_2\\ell^2)$ from eq. 2.7.21",
            f"Eq. 2.7.21 gives $\\ddot\\phi = 2.5\\ddot x + 24.525\\phi$; eq. 3.1.2 gives "
            f"{_value('cartpole.eq312_x_coeff') / d312:.4f} and "
            f"{_value('cartpole.eq312_phi_coeff') / d312:.4f}: its denominator is "
            f"{d312 / _value('cartpole.eq312_x_coeff') * m * l_:.4f} kg·m², neither "
            f"$I + m_2\\ell^2$ = {jp:.3f} nor $I + m_2\\ell$ = {inertia + m * l_:.3f}.",
        ),
        _check(
            "cartpole.eq312_phi_coeff",
            d312 * m * l_ * g_eq312 / jp,
            "$+484\\, m_2\\ell g/(I + m_2\\ell^2)$ from eq. 2.7.21",
            "The sign of $\\phi$ is wrong (as in eq. 2.7.22): with it the upright pendulum "
            "would oscillate stably instead of falling.",
        ),
        _check(
            "cartpole.eq313_force_coeff",
            d313 / (M + m),
            "$245/(m_1 + m_2)$ from eq. 2.7.23",
            "The force coefficient agrees with $1/(m_1 + m_2)$.",
        ),
        _check(
            "cartpole.eq313_phi_coeff",
            d313 * m * l_ / (M + m),
            "$+245\\, m_2\\ell/(m_1 + m_2)$ from eq. 2.7.23",
            "Eq. 2.7.23 has $+m_2\\ell\\ddot\\phi$; eq. 3.1.3 prints −21: a sign error.",
        ),
        _check(
            "cartpole.pend_num1",
            m * l_ / q * scale,
            "$(m_2\\ell/q)\\,q^3$",
            f"MATLAB printed eq. 2.8.6 multiplied through by $q^3$ = {scale:.4g}: the same "
            "transfer function.",
            tolerance=7e-4,
        ),
    ]
    for power, key in zip((3, 2, 1, 0), ("den3", "den2", "den1", "den0"), strict=True):
        checks.append(
            _check(
                f"cartpole.{key}",
                cubic[3 - power],
                f"coefficient of $s^{power}$ of eq. 2.8.6 times $q^3$, $g = 9.81$",
                "Eq. 2.8.6 with $q$ squared and $g = 9.81$ gives the printed coefficient.",
                tolerance=VALUES[f"cartpole.{key}"].tolerance,
            )
        )
    checks += [
        _check(
            "cartpole.den1",
            _monic_cubic(9.8, q)[2] * scale,
            "coefficient of $s$ of eq. 2.8.6 times $q^3$, $g = 9.8$",
            "With $g = 9.8$ the coefficient would print −7.172e-05.",
            tolerance=1e-4,
        ),
        _check(
            "cartpole.cart_num2",
            jp * q**2,
            "$((I + m_2\\ell^2)/q)\\,q^3$",
            "The numerator of the correct $P_{cart}$ (not the printed eq. 2.8.7), times $q^3$.",
            tolerance=2e-4,
        ),
        _check(
            "cartpole.cart_num0",
            -m * GRAVITY * l_ * q**2,
            "$-(m_2 g\\ell/q)\\,q^3$, $g = 9.81$",
            "The numerator of the correct $P_{cart}$, times $q^3$.",
            tolerance=7e-4,
        ),
    ]
    for name in ("unstable", "fast", "slow"):
        key = f"cartpole.pole_{name}"
        checks.append(
            _check(
                key,
                right[name].real,
                pole_how,
                "The MATLAB pole follows from eq. 2.8.6 with $g = 9.81$ and $q$ squared.",
                tolerance=VALUES[key].tolerance,
            )
        )
    for name in ("unstable", "fast"):
        key = f"cartpole.pole_{name}"
        checks.append(
            _check(
                key,
                g98[name].real,
                "the same with $g = 9.8$",
                f"$g = 9.8$ gives {g98['unstable'].real:.4f} and {g98['fast'].real:.4f}, "
                "not the printed poles.",
                tolerance=VALUES[key].tolerance,
            )
        )
    checks.append(
        _check(
            "cartpole.pole_unstable",
            complex(wrong_q["unstable"]),
            "the same with $q$ as printed, $(m_1 + m_2)(I + m_2\\ell^2) - m_2\\ell$",
            f"The printed $q$ = {q_printed:.4f} would give poles "
            f"{wrong_q['unstable'].real:.3f} ± {abs(wrong_q['unstable'].imag):.2f}j and "
            f"{wrong_q['fast'].real:.3f}: MATLAB used $q = {q:.4f}$, with $(m_2\\ell)^2$.",
            tolerance=VALUES["cartpole.pole_unstable"].tolerance,
        )
    )
    # The slow pole is about -a0/a1: it inherits the 0.05 % rounding of -1.026e-05.
    for name, tolerance in (("unstable", 3e-4), ("fast", 3e-4), ("slow", 1e-3)):
        checks.append(
            _check(
                f"cartpole.pole_{name}",
                from_printed[name].real,
                "roots of the printed MATLAB denominator",
                "The printed poles are the roots of the printed denominator, within the "
                "rounding of its coefficients.",
                tolerance=tolerance,
            )
        )
    checks += [
        _check(
            "cartpole.cart_zero",
            math.sqrt(m * GRAVITY * l_ / jp),
            "$\\sqrt{m_2 g\\ell/(I + m_2\\ell^2)}$, $g = 9.81$",
            "The zeros of the correct $P_{cart}$; the printed eq. 2.8.7 has a zero at 0 instead.",
            tolerance=VALUES["cartpole.cart_zero"].tolerance,
        ),
        _check(
            "cartpole.cart_zero",
            math.sqrt(-_value("cartpole.cart_num0") / _value("cartpole.cart_num2")),
            "roots of the printed MATLAB numerator of $P_\\mathrm{cart}$",
            "The printed zeros are the roots of the printed numerator, within its rounding.",
            tolerance=3e-4,
        ),
        _check(
            "cartpole.cart_zero",
            math.sqrt(m * 9.8 * l_ / jp),
            "the same with $g = 9.8$",
            "$g = 9.8$ would give ±4.9497.",
            tolerance=VALUES["cartpole.cart_zero"].tolerance,
        ),
    ]
    if section is not None:
        checks = [c for c in checks if c.published.section.startswith(section)]
    return checks


def transfer_functions() -> tuple[ct.TransferFunction, ct.TransferFunction]:
    """``P_pend`` and ``P_cart`` exactly as MATLAB printed them in §3.1.1.

    Returns
    -------
    P_pend : control.TransferFunction
        Force ``F`` (N) to pole angle ``theta`` (rad).
    P_cart : control.TransferFunction
        Force ``F`` (N) to cart position ``x`` (m).
    """
    den = [_value(f"cartpole.den{k}") for k in (3, 2, 1, 0)]
    import control as ct  # here, not at the top: pages that only read values skip it

    p_pend = ct.tf(
        [_value("cartpole.pend_num1"), 0.0],
        den,
        inputs="F",
        outputs="theta",
        name="P_pend (thesis)",
    )
    p_cart = ct.tf(
        [_value("cartpole.cart_num2"), 0.0, _value("cartpole.cart_num0")],
        [*den, 0.0],
        inputs="F",
        outputs="x",
        name="P_cart (thesis)",
    )
    return p_pend, p_cart
