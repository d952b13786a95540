"""What the thesis publishes about fractional calculus (§4) and fractional control actions (§6.1).

Every number is stored once, as printed, with its section: the worked example
I^{1/2} x³ = 32/(35√π), the Grünwald–Letnikov weights of the Cauchy
integrals, the powers of h in eqs. 4.3.6–4.3.7, and the exponents and delays
of the control actions of §6.1 (in units of α and of T, which the thesis
leaves symbolic). The statements of §4.1–4.4 and §6.1 are claims.
:func:`consistency_checks` recomputes the printed numbers from the thesis'
other printed expressions. The functions ``printed_*`` are the thesis'
formulas exactly as printed, errors included, for the chapter to set beside
the correct ones. Keys start with ``calculus.`` (§4–4.3), ``oustaloup.``
(§4.4) or ``action.`` (§6.1).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike
from scipy import special

from .thesis_model import _claim, _thesis
from .values import ConsistencyCheck, PublishedClaim, PublishedValue

if TYPE_CHECKING:
    import control as ct

__all__ = [
    "VALUES",
    "CLAIMS",
    "consistency_checks",
    "printed_gl_integral",
    "printed_rl_transform",
    "printed_caputo_transform",
    "printed_oustaloup",
    "printed_square_wave_action",
    "printed_trapezoid_action",
]

_ENTRIES = [
    # §4.3 the worked example after the Riemann-Liouville integral
    _thesis(
        "calculus.half_integral_x3",
        32 / (35 * math.sqrt(math.pi)),
        "",
        "§4.3",
        "the worked example of the Riemann–Liouville integral, at $x = 1$",
        1e-6,
        symbol="$I^{1/2}x^3$",
        printed="32/(35√π)",
    ),
    # §4.3 the Cauchy integrals from eq. 4.3.7
    _thesis(
        "calculus.gl_ratio_order3",
        0.5,
        "",
        "§4.3",
        "weight $\\Gamma(3 + l)/(l!\\,\\Gamma(3))$ of the sum for $D^{-3}$",
        0.01,
        printed="1/2!",
    ),
    _thesis(
        "calculus.gl_ratio_order4",
        1 / 6,
        "",
        "§4.3",
        "weight $\\Gamma(4 + l)/(l!\\,\\Gamma(4))$ of the sum for $D^{-4}$",
        0.01,
        printed="1/3!",
    ),
    _thesis(
        "calculus.repeat_order",
        3.0,
        "",
        "§4.3",
        "order α of 'De nuevo para α = 3', the step that derives $D^{-4}$",
        0.01,
        printed="3",
    ),
    _thesis(
        "calculus.eq436_h_power",
        -1.0,
        "",
        "§4.3, eq. 4.3.6",
        "power of $h = (x - a)/n$ in the prefactor of the integral, in units of α",
        0.01,
        printed="(n/(x − a))^α",
    ),
    _thesis(
        "calculus.eq437_h_power",
        2.0,
        "",
        "§4.3, eq. 4.3.7",
        "power of $h$ in front of the sum at α = 1",
        0.01,
        printed="h^α·Σ…·h",
    ),
    # §6.1 the control actions
    _thesis(
        "action.square_exponent",
        -1.0,
        "",
        "§6.1.1, eq. 6.1.2",
        "exponent of $(t - kT)$ in the integral action on the square wave, in units of α",
        0.01,
        printed="−α",
    ),
    _thesis(
        "action.trapezoid_delay_3",
        1.0,
        "",
        "§6.1.3",
        "delay of the third power in the action on the trapezoid, in units of $T$",
        0.01,
        printed="(t − T)^(1−α) u₀(t − 2T)",
    ),
    _thesis(
        "action.trapezoid_delay_4",
        1.0,
        "",
        "§6.1.3",
        "delay of the fourth power in the action on the trapezoid, in units of $T$",
        0.01,
        printed="(t − T)^(1−α) u₀(t − 3T)",
    ),
]

#: Every number of the thesis' §4 and §6.1, by key.
VALUES: dict[str, PublishedValue] = {entry.key: entry for entry in _ENTRIES}


_CLAIMS = [
    _claim(
        "calculus.gamma_domain",
        "§4, eq. 4.1",
        "$\\Gamma(\\alpha) = \\int_0^\\infty t^{\\alpha-1}e^{-t}\\,dt = (\\alpha - 1)!$ "
        "for $\\alpha \\geq 0$",
    ),
    _claim(
        "calculus.beta_domain",
        "§4, eq. 4.2",
        "$B(x, y) = \\int_0^1 t^{x-1}(1 - t)^{y-1}\\,dt = \\Gamma(x)\\Gamma(y)/\\Gamma(x + y)$ "
        "for $x, y \\geq 0$",
    ),
    _claim(
        "calculus.gl_prefactor",
        "§4.3, eq. 4.3.6",
        "changing α to −α in eq. 4.3.5 keeps the prefactor $(n/(x - a))^{\\alpha}$",
    ),
    _claim(
        "calculus.gl_riemann_sum",
        "§4.3, eq. 4.3.7",
        # Long formulas are cut into pieces at a top-level sign ($A$ $- B$), where a table
        # cell may wrap them (MathJax does not break inline math).
        "$D^{-\\alpha}f(x) =$ $\\lim_{h\\to0} h^{\\alpha}\\sum_{l=0}^{n}"
        "\\frac{\\Gamma(\\alpha + l)}{l!\\,\\Gamma(\\alpha)} f(x - lh)\\,h$",
    ),
    _claim(
        "calculus.rl_integral",
        "§4.3",
        "the Cauchy formula for repeated integrals extends to the Riemann–Liouville integral "
        "$I^{\\alpha}f(x) = \\frac{1}{\\Gamma(\\alpha)}\\int_a^x (x - u)^{\\alpha-1}f(u)\\,du$",
    ),
    _claim(
        "calculus.half_integral_function",
        "§4.3",
        "$I^{1/2}(x^3) = 32/(35\\sqrt{\\pi})$, for $x \\in [0, 1]$",
    ),
    _claim(
        "calculus.rl_linearity",
        "§4.3",
        "property 2: $I^{\\alpha}f(x)\\cdot g(x) = I^{\\alpha}f(x) \\mp I^{\\alpha}g(x)$",
    ),
    _claim(
        "calculus.rl_semigroup",
        "§4.3",
        "property 3: $I^{\\alpha}f(x)\\cdot I^{\\beta}f(x) = I^{\\alpha+\\beta}f(x)$",
    ),
    _claim(
        "calculus.unit_interval",
        "§4.3",
        "corollary: for $I^{\\alpha}$ and $D^{\\alpha}$ to be of fractional order, only "
        "$\\alpha \\in (0, 1)$ is needed",
    ),
    _claim(
        "calculus.rl_laplace",
        "§4.3, eq. 4.3.10",
        "$\\mathcal{L}\\{D^{\\alpha}f\\} = s^{-\\alpha}F(s)$ $- \\sum_{k=0}^{[\\alpha]-1} "
        "s^k [D^{\\alpha-[\\alpha]-1}f]_{t=0}$",
    ),
    _claim(
        "calculus.rl_no_use",
        "§4.3",
        "Riemann–Liouville derivatives have no physical interpretation, so their Laplace "
        "transform cannot be used to solve differential equations",
    ),
    _claim(
        "calculus.caputo_constant",
        "§4.3",
        "the Caputo derivative of a constant is zero; the Riemann–Liouville one is not",
    ),
    _claim(
        "calculus.noncommuting",
        "§4.3, eq. 4.3.13",
        "for every α ≠ 0 derivative and integral do not commute: "
        "$D^{\\alpha}(I^{\\alpha}f) \\neq I^{\\alpha}(D^{\\alpha}f)$",
    ),
    _claim(
        "calculus.caputo_differs",
        "§4.3, eq. 4.3.13",
        "$D_*^{\\alpha}f \\neq D^{\\alpha}f$: the Riemann–Liouville and Caputo derivatives "
        "do not coincide",
    ),
    _claim(
        "calculus.caputo_laplace_step",
        "§4.3, eq. 4.3.14",
        "$\\mathcal{L}\\{J^{[\\alpha]-\\alpha}g\\} = s^{-(\\alpha-[\\alpha])}G(s)$",
    ),
    _claim(
        "calculus.caputo_laplace",
        "§4.3, eq. 4.3.14",
        "$\\mathcal{L}\\{D_*^{\\alpha}f\\} = s^{\\alpha}F(s)$ $- \\sum_{k=0}^{[\\alpha]-1} "
        "s^{[\\alpha]-k-1}f^{(k)}(0)$",
    ),
    _claim(
        "calculus.rules_fail",
        "§4.3",
        "neither derivative satisfies the product, quotient or chain rules, nor "
        "$D^{\\alpha}D^{\\beta}f = D^{\\alpha+\\beta}f$",
    ),
    _claim(
        "calculus.conformable_definition",
        "§4.3, eq. 4.3.15",
        "$T_{\\alpha}(f)(t) = \\lim_{\\epsilon\\to0}(f(x + \\epsilon t^{1-\\alpha}) - f(t))/"
        "\\epsilon$, for $\\alpha \\in \\mathbb{R}$",
    ),
    _claim(
        "calculus.conformable_nth",
        "§4.3",
        "the derivative of order $n \\in \\mathbb{N}$ is $d^n f/dt^n = n t^{n-1}$",
    ),
    _claim(
        "calculus.conformable_rules",
        "§4.3",
        "the conformable derivative is of fractional order and satisfies those rules, "
        "removing the non-locality",
    ),
    _claim(
        "calculus.conformable_integral",
        "§4.3, eq. 4.3.16",
        "$J_{\\alpha}(t^p) = t^{p+\\alpha}/(p + \\alpha)$ for $\\alpha \\neq p$, and "
        "$I_a^{\\alpha}f(t) = \\int_a^t f(x)/x^{1-\\alpha}\\,dx$ for a terminal $a \\geq 1$",
    ),
    _claim(
        "oustaloup.formulas",
        "§4.4, eqs. 4.4.1–4.4.4",
        "$G_f(s) = K\\prod_{k=-N}^{N}(s + \\omega'_k)/(s + \\omega_k)$ approximates "
        "$s^{\\gamma}$, $0 < \\gamma < 1$, on $(\\omega_b, \\omega_h)$",
    ),
    _claim("oustaloup.gain", "§4.4, eq. 4.4.4", "the gain is $K = \\omega_h^{\\gamma}$"),
    _claim(
        "action.positive_is_integral",
        "§6.1.1",
        "with $C(s) = KJ^{\\alpha}$ and $J$ as defined in §4.3, a positive α is an integral "
        "action",
    ),
    _claim(
        "action.slopes",
        "§6.1.1",
        "an integral action changes the magnitude slopes by −20 dB/dec and the phase by "
        "$-\\pi/2$ rad, as the Nyquist diagrams show",
    ),
    _claim(
        "action.square_wave",
        "§6.1.1, eq. 6.1.2",
        "the integral action on the square wave is "
        "$K\\sum_k (-1)^k (t - kT)^{-\\alpha}\\mu_0(t - kT)/\\Gamma(1 - \\alpha)$",
    ),
    _claim(
        "action.trapezoid_signal",
        "§6.1.3",
        "the trapezoid is $e(t) = tu_0(t) - t(t - T)u_0(t - T)$ $- t(t - 2T)u_0(t - 2T) + "
        "t(t - 3T)u_0(t - 3T)$, of transform $(1 - e^{-Ts} - e^{-2Ts} + e^{-3Ts})/s^2$",
    ),
    _claim(
        "action.trapezoid_action",
        "§6.1.3",
        "the derivative action on it is $K(t^{1-\\alpha}u_0(t) - t^{1-\\alpha}(t - T)^{1-\\alpha}"
        "u_0(t - T)$ $- (t - T)^{1-\\alpha}u_0(t - 2T)$ $+ (t - T)^{1-\\alpha}u_0(t - 3T))"
        "/\\Gamma(2 - \\alpha)$",
    ),
    _claim(
        "action.derivative_range",
        "§6.1.3",
        "the derivative action is the case $\\alpha \\in (-1, 0]$",
    ),
    _claim(
        "action.fig44_shapes",
        "§6.1.3, Fig. 44",
        "the action goes from proportional (α = 0, the trapezoid itself) to derivative "
        "(α = 1), with intermediate curves in between",
    ),
]

#: Every claim of the thesis' §4 and §6.1, by key.
CLAIMS: dict[str, PublishedClaim] = {claim.key: claim for claim in _CLAIMS}


def _check(key: str, recomputed, how: str, finding: str, tolerance: float = 0.002):
    return ConsistencyCheck(VALUES[key], recomputed, how, finding, tolerance)


def consistency_checks(section: str | None = None) -> list[ConsistencyCheck]:
    """The printed numbers of these sections recomputed from the thesis' other printed numbers.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§4.3"``.

    Returns
    -------
    list of ConsistencyCheck
        In the order of the thesis.
    """
    l = 0  # noqa: E741 - the thesis' summation index
    checks = [
        _check(
            "calculus.half_integral_x3",
            special.beta(4, 0.5) / special.gamma(0.5),
            "$B(4, 1/2)/\\Gamma(1/2)$, the thesis' Beta-function step",
            "The Beta step gives the printed number: $\\Gamma(4)/\\Gamma(9/2)$ = 32/(35√π).",
            tolerance=1e-12,
        ),
        _check(
            "calculus.gl_ratio_order3",
            special.gamma(3 + l) / (math.factorial(l) * special.gamma(3)),
            "the printed $\\Gamma(3 + l)/(l!\\,\\Gamma(3))$ at $l = 0$",
            "The ratio is $(l + 1)(l + 2)/2$, not a constant: 1 at $l = 0$, 3 at $l = 1$; "
            "1/2! is only the factor $1/\\Gamma(3)$ of the result $D^{-3}f$.",
            tolerance=0.01,
        ),
        _check(
            "calculus.gl_ratio_order4",
            special.gamma(4 + l) / (math.factorial(l) * special.gamma(4)),
            "the printed $\\Gamma(4 + l)/(l!\\,\\Gamma(4))$ at $l = 0$",
            "The ratio is $(l + 1)(l + 2)(l + 3)/6$: 1 at $l = 0$, 4 at $l = 1$.",
            tolerance=0.01,
        ),
        _check(
            "calculus.repeat_order",
            4.0,
            "the $\\Gamma(4 + l)$ and $D^{-4}$ of the same step",
            "The step is for α = 4: it uses $\\Gamma(4 + l)$ and derives $D^{-4}$.",
            tolerance=0.01,
        ),
        _check(
            "calculus.eq436_h_power",
            1.0,
            "the $h^{\\alpha}$ in front of the sum of eq. 4.3.7, the next line",
            "Eq. 4.3.7 has $h^{\\alpha}$ where eq. 4.3.6 has $(n/(x - a))^{\\alpha}$ = "
            "$h^{-\\alpha}$: changing α to −α turns $(1/h)^{\\alpha}$ into $h^{\\alpha}$.",
            tolerance=0.01,
        ),
        _check(
            "calculus.eq437_h_power",
            1.0,
            "the thesis' own α = 1 case, $D^{-1}f = \\lim \\sum f(x - lh)\\,h$",
            "At α = 1 the thesis keeps one $h$ (and at α = 2, $h^2$): eq. 4.3.7 has one "
            "$h$ too many, $h^{\\alpha+1}$, and would tend to 0.",
            tolerance=0.01,
        ),
        _check(
            "action.square_exponent",
            -1.0,
            "the thesis' own inverse transform of $e^{-kTs}/s^{1-\\mu}$",
            "Eq. 6.1.2 follows from its own $U(s)$, $s^{\\alpha-1}e^{-kTs}$: that is "
            "$C(s) = Ks^{\\alpha}$, a derivative of order α, not the integral §6.1.1 describes.",
            tolerance=0.01,
        ),
        _check(
            "action.trapezoid_delay_3",
            2.0,
            "the delay of $e^{-2Ts}$ in the thesis' $E(s)$",
            "The third term of $E(s)$ is delayed by 2T, so its action is "
            "$(t - 2T)^{1-\\alpha}u_0(t - 2T)$.",
            tolerance=0.01,
        ),
        _check(
            "action.trapezoid_delay_4",
            3.0,
            "the delay of $e^{-3Ts}$ in the thesis' $E(s)$",
            "The fourth term of $E(s)$ is delayed by 3T, so its action is "
            "$(t - 3T)^{1-\\alpha}u_0(t - 3T)$.",
            tolerance=0.01,
        ),
    ]
    if section is not None:
        checks = [c for c in checks if c.published.section.startswith(section)]
    return checks


def printed_gl_integral(
    f: Callable[[np.ndarray], np.ndarray],
    alpha: float,
    x: float,
    n: int,
    equation: str,
    a: float = 0.0,
) -> float:
    """The Grünwald–Letnikov integral of order α at x with n terms, as eq. 4.3.6 or 4.3.7 has it.

    Σ_{l=0}^{n} Γ(α + l)/(l! Γ(α)) f(x − l h), h = (x − a)/n, times the printed
    prefactor: (n/(x − a))^α = h^{−α} (eq. 4.3.6) or h^α·h (eq. 4.3.7). The
    correct prefactor, h^α, is what
    :func:`~pendulab.fractional.grunwald_letnikov` uses.

    Parameters
    ----------
    f : callable
        The integrand, vectorized.
    alpha : float
        Order α > 0 of the integral.
    x : float
        Where it is evaluated, x > a.
    n : int
        Number of steps, ≥ 1.
    equation : {"4.3.6", "4.3.7"}
        Which printed prefactor.
    a : float, optional
        Lower terminal.

    Returns
    -------
    float
        The printed formula's value (as n → ∞, ∞ for eq. 4.3.6 and 0 for 4.3.7).
    """
    if not (alpha > 0 and x > a and int(n) == n and n >= 1):
        raise ValueError(
            f"printed_gl_integral: need alpha > 0, x > a, n >= 1; got {alpha}, {x}, {n}"
        )
    h = (x - a) / n
    l = np.arange(int(n) + 1)  # noqa: E741 - the thesis' summation index
    weights = np.exp(special.gammaln(alpha + l) - special.gammaln(l + 1) - special.gammaln(alpha))
    total = float(np.sum(weights * f(x - l * h)))
    if equation == "4.3.6":
        return total * (n / (x - a)) ** alpha
    if equation == "4.3.7":
        return total * h**alpha * h
    raise ValueError(f"printed_gl_integral: equation must be '4.3.6' or '4.3.7', got {equation!r}")


def printed_rl_transform(
    transform: ArrayLike, s: ArrayLike, alpha: float, initial_value: float
) -> np.ndarray:
    """Eq. 4.3.10 as printed: s^{−α} F(s) − Σ_{k=0}^{[α]−1} s^k [D^{α−[α]−1} f](0).

    Parameters
    ----------
    transform : array_like
        F(s) at the frequencies s.
    s : array_like
        Complex frequencies (rad/s).
    alpha : float
        Order α > 0; [α] is its ceiling.
    initial_value : float
        The one value [D^{α−[α]−1} f](0) the printed sum repeats.

    Returns
    -------
    numpy.ndarray
        The printed right-hand side, complex.
    """
    s = np.asarray(s, dtype=complex)
    n = math.ceil(alpha)
    out = np.exp(-alpha * np.log(s)) * np.asarray(transform, dtype=complex)
    return out - sum(s**k * initial_value for k in range(n))


def printed_caputo_transform(
    transform: ArrayLike, s: ArrayLike, alpha: float, derivatives: ArrayLike
) -> np.ndarray:
    """Eq. 4.3.14 as printed (last line): s^α F(s) − Σ_{k=0}^{[α]−1} s^{[α]−k−1} f^{(k)}(0).

    Parameters
    ----------
    transform : array_like
        F(s) at the frequencies s.
    s : array_like
        Complex frequencies (rad/s).
    alpha : float
        Order α > 0; [α] is its ceiling.
    derivatives : array_like
        f^{(k)}(0), k = 0 … [α] − 1.

    Returns
    -------
    numpy.ndarray
        The printed right-hand side, complex.
    """
    s = np.asarray(s, dtype=complex)
    n = math.ceil(alpha)
    derivatives = np.asarray(derivatives, dtype=float)
    if derivatives.shape != (n,):
        raise ValueError(
            f"printed_caputo_transform: need {n} derivatives, got {derivatives.shape}"
        )
    out = np.exp(alpha * np.log(s)) * np.asarray(transform, dtype=complex)
    return out - sum(s ** (n - k - 1) * derivatives[k] for k in range(n))


def printed_oustaloup(
    gamma: float, omega_b: float, omega_h: float, order: int
) -> ct.TransferFunction:
    """The Oustaloup filter of eqs. 4.4.1–4.4.4, built from the printed formulas.

    G_f(s) = K ∏_{k=−N}^{N} (s + ω'_k)/(s + ω_k), ω'_k = ω_b (ω_h/ω_b)^{(k + N + (1−γ)/2)/(2N+1)},
    ω_k = ω_b (ω_h/ω_b)^{(k + N + (1+γ)/2)/(2N+1)}, K = ω_h^γ.

    Parameters
    ----------
    gamma : float
        Order γ of s^γ.
    omega_b, omega_h : float
        Band (rad/s).
    order : int
        N.

    Returns
    -------
    control.TransferFunction
    """
    k = np.arange(-order, order + 1)
    ratio = omega_h / omega_b
    zeros = -omega_b * ratio ** ((k + order + 0.5 * (1 - gamma)) / (2 * order + 1))
    poles = -omega_b * ratio ** ((k + order + 0.5 * (1 + gamma)) / (2 * order + 1))
    import control as ct  # here, not at the top: pages that only read values skip it

    return ct.zpk(zeros, poles, omega_h**gamma)


def _delayed_power(t: np.ndarray, delay: float, exponent: float) -> np.ndarray:
    lag = t - delay
    with np.errstate(divide="ignore"):
        return np.where(lag > 0, np.abs(lag) ** exponent, 0.0)


def printed_square_wave_action(
    t: ArrayLike, half_period: float, switches: int, alpha: float, gain: float = 1.0
) -> np.ndarray:
    """Eq. 6.1.2 as printed: K Σ_{k=0}^{N} (−1)^k (t − kT)^{−α} μ₀(t − kT)/Γ(1 − α).

    Parameters
    ----------
    t : array_like
        Times (s); at a switch the value is 0 (the thesis' μ₀ leaves it open).
    half_period : float
        T (s).
    switches : int
        N.
    alpha : float
        α in (0, 1).
    gain : float, optional
        K.

    Returns
    -------
    numpy.ndarray
        u(t).
    """
    t = np.asarray(t, dtype=float)
    terms = [(-1) ** k * _delayed_power(t, k * half_period, -alpha) for k in range(switches + 1)]
    return gain * np.sum(terms, axis=0) / special.gamma(1 - alpha)


def printed_trapezoid_action(
    t: ArrayLike, ramp_time: float, alpha: float, gain: float = 1.0
) -> np.ndarray:
    """The action on the trapezoid as printed in §6.1.3, with its product and delays.

    K (t^{1−α}u₀(t) − t^{1−α}(t − T)^{1−α}u₀(t − T) − (t − T)^{1−α}u₀(t − 2T)
    + (t − T)^{1−α}u₀(t − 3T)) / Γ(2 − α).

    Parameters
    ----------
    t : array_like
        Times (s).
    ramp_time : float
        T (s).
    alpha : float
        α in [0, 1].
    gain : float, optional
        K.

    Returns
    -------
    numpy.ndarray
        u(t).
    """
    t = np.asarray(t, dtype=float)
    e, T = 1 - alpha, ramp_time
    step = [np.where(t >= j * T, 1.0, 0.0) for j in range(4)]
    power = [_delayed_power(t, j * T, e) for j in range(2)]
    total = power[0] * step[0] - power[0] * power[1] * step[1]
    total = total - power[1] * step[2] + power[1] * step[3]
    return gain * total / special.gamma(2 - alpha)
