"""State-space Oustaloup realizations against exact responses and 60-digit references.

The references are independent of the realizations: exact step responses of
the fractional systems (Mittag-Leffler expansions, FractionalTF), factored
filters evaluated point by point, and the approximations' polynomials
expanded from the zeros and poles in 60-digit arithmetic (mpmath), whose
roots are found by Newton's method and checked to be all the roots (as many
distinct roots as the degree).
"""

from __future__ import annotations

import math
import time
import warnings

import control as ct
import mpmath
import numpy as np
import pytest

from pendulab.fractional.oustaloup import oustaloup, oustaloup_zpk
from pendulab.fractional.oustaloup_realization import (
    closed_loop_poles,
    derivative_outputs,
    fractional_tf_ss,
    oustaloup_loop,
    oustaloup_terms_ss,
)
from pendulab.fractional.transfer_function import FractionalTF

DPS = 60
PLANT = ct.tf([1.0], [1.0, 0.0, -1.0])  # 1/(s^2 - 1): one unstable pole, like the pendulum
CHAPTER_BAND = (1e-4, 1e4)  # thesis §9: N = 5 on 1e-4…1e4 rad/s
# thesis eq. 8.1 gains with λ = 0.35, μ = 1.1 (text of §8), and a μ < 1 controller
FOPID_THESIS = [(150.0, 0.0), (260.0, -0.35), (21.0, 1.1)]
FOPID_PROPER = [(3.0, 0.0), (1.0, -0.5), (2.0, 0.8)]


# -- 60-digit references ---------------------------------------------------------------------
def _poly(roots, gain=1.0):
    """Coefficients (highest first) of gain ∏(s - r), in mpmath."""
    c = [mpmath.mpf(gain)]
    for r in roots:
        r = mpmath.mpf(float(r))
        c = [a - r * b for a, b in zip(c + [0], [0] + c, strict=True)]
    return c


def _add(a, b):
    n = max(len(a), len(b))
    a, b = [0] * (n - len(a)) + list(a), [0] * (n - len(b)) + list(b)
    return [x + y for x, y in zip(a, b, strict=True)]


def _mul(a, b):
    out = [mpmath.mpf(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def _split(order, rounding):
    n = math.floor(order) if rounding == "floor" else math.trunc(order)
    return n, round(order - n, 12)


def _mp_sum(terms, band, order, refined, rounding, fractions):
    """Σ c s^n F_f over the common denominator ∏_{g in fractions} Q_g (numerator only)."""
    factors = {}
    for g in fractions:
        z, p, k = oustaloup_zpk(g, *band, order, refined)
        factors[g] = (_poly(z, k), _poly(p))
    total = [mpmath.mpf(0)]
    for c, o in terms:
        n, f = _split(o, rounding)
        term = [mpmath.mpf(c)] + [mpmath.mpf(0)] * n
        for g, (num, den) in factors.items():
            term = _mul(term, num if g == f else den)
        total = _add(total, term)
    return total


def _mp_fractional(system: FractionalTF, band, order, refined=False):
    """Numerator and denominator polynomials of the Oustaloup approximation, 60 digits."""
    fractions = {_split(o, "floor")[1] for _, o in system.num + system.den} - {0.0}
    with mpmath.workdps(DPS):
        return (
            _mp_sum(system.num, band, order, refined, "floor", fractions),
            _mp_sum(system.den, band, order, refined, "floor", fractions),
        )


def _mp_loop(terms, band, order, refined=False):
    """(controller numerator, controller denominator) of Σ c s^n F_f split towards zero."""
    fractions = {_split(o, "trunc")[1] for _, o in terms} - {0.0}
    with mpmath.workdps(DPS):
        num = _mp_sum(terms, band, order, refined, "trunc", fractions)
        den = _mp_sum([(1.0, 0.0)], band, order, refined, "trunc", fractions)
    return num, den


def _characteristic(terms, gain, band=CHAPTER_BAND, order=5):
    """den_C (s^2 - 1) + k num_C: the closed-loop polynomial of k C(s) / (s^2 - 1)."""
    num, den = _mp_loop(terms, band, order)
    with mpmath.workdps(DPS):
        return _add(_mul(den, [1, 0, -1]), [mpmath.mpf(gain) * c for c in num])


def _strip(poly):
    while len(poly) > 1 and poly[0] == 0:
        poly = poly[1:]
    return poly


def _mp_roots(poly, guesses):
    """All roots of ``poly``: Newton from ``guesses``, checked distinct and as many as the
    degree (so none is missed and none is counted twice)."""
    poly = _strip(poly)
    with mpmath.workdps(DPS):
        deriv = [c * (len(poly) - 1 - i) for i, c in enumerate(poly[:-1])]
        roots = []
        for g in guesses:
            x = mpmath.mpc(complex(g))
            for _ in range(100):
                step = mpmath.polyval(poly, x) / mpmath.polyval(deriv, x)
                x -= step
                if abs(step) <= abs(x) * mpmath.mpf(10) ** (-DPS + 10):
                    break
            else:
                raise AssertionError(f"Newton did not converge from {g}")
            roots.append(x)
        assert len(roots) == len(poly) - 1
        for i in range(len(roots)):
            for j in range(i):
                assert abs(roots[i] - roots[j]) > 1e-20 * abs(roots[i]), "a root was found twice"
        return roots


def _mp_step(num, den, roots, t):
    """Step response of num/den (simple roots) by partial fractions, 60 digits."""
    num, den = _strip(num), _strip(den)
    with mpmath.workdps(DPS):
        deriv = [c * (len(den) - 1 - i) for i, c in enumerate(den[:-1])]
        residues = [mpmath.polyval(num, r) / mpmath.polyval(deriv, r) for r in roots]
        direct = num[0] / den[0] if len(num) == len(den) else 0
        out = []
        for ti in t:
            ti = mpmath.mpf(float(ti))
            y = direct + sum(
                r * (mpmath.exp(p * ti) - 1) / p for r, p in zip(residues, roots, strict=True)
            )
            out.append(float(mpmath.re(y)))
    return np.array(out)


def _nearest_relative(values, reference) -> float:
    values = np.asarray(values, dtype=complex)
    return max(float(np.min(np.abs(values - complex(r))) / abs(complex(r))) for r in reference)


def _tf_loop(terms, band=CHAPTER_BAND, order=5):
    """The transfer-function route: C from ct.zpk filters times the plant, polynomials."""
    s = ct.tf("s")
    controller = 0
    for c, o in terms:
        n, f = _split(o, "trunc")
        filt = oustaloup(f, *band, order) if f else 1
        controller = controller + c * (s**n if n >= 0 else 1 / s**-n) * filt
    return controller * PLANT


def _time_grids(band):
    """Uniform grids ending at 100/ω_h, 1e4/ω_h, …, up to 1/ω_b: the band's time range."""
    low, high = math.log10(100 / band[1]), math.log10(1 / band[0])
    ends = 10.0 ** np.arange(low, high + 1e-9, 2.0)
    return [np.linspace(0.0, end, 201) for end in ends]


def _max_error(system, exact: FractionalTF, grids) -> float:
    worst = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # overflow warnings of the tf route
        for t in grids:
            try:
                y = ct.step_response(system, t).outputs
            except (ValueError, np.linalg.LinAlgError):
                return math.nan
            error = np.max(np.abs(y - exact.step_response(t).outputs))
            if not np.isfinite(error):
                return math.nan
            worst = max(worst, float(error))
    return worst


def _factored_filter(f, band, order, refined, s):
    if f == 0:
        return np.ones_like(s)
    zeros, poles, gain = oustaloup_zpk(f, *band, order, refined)
    return np.array([gain * np.prod((x - zeros) / (x - poles)) for x in s])


def _factored_fractional(system: FractionalTF, band, order, refined, s):
    """The approximation Σ b s^n F_f / Σ a s^n F_f evaluated from the factors, point by point."""

    def side(terms):
        out = np.zeros_like(s)
        for c, o in terms:
            n, f = _split(o, "floor")
            out = out + c * s**n * _factored_filter(f, band, order, refined, s)
        return out

    return side(system.num) / side(system.den)


# -- FractionalTF.to_oustaloup(form="ss") -------------------------------------------------------
# (text, band, N, refined, measured max step error against the exact response, tf route fails)
STEP_CASES = [
    ("1/(s^0.5 + 1)", (1e-4, 1e4), 5, False, 9.9e-3, False),
    ("1/(s^0.5 + 1)", (1e-3, 1e5), 8, False, 1.42e-2, True),
    ("1/(s^0.5 + 1)", (1e-4, 1e6), 10, False, 4.68e-3, True),
    ("1/(s^0.5 + 1)", (1e-4, 1e6), 10, True, 1.46e-2, True),
    ("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", (1e-4, 1e4), 5, False, 4.76e-3, True),
    ("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", (1e-3, 1e5), 8, False, 1.11e-3, True),
    ("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", (1e-4, 1e6), 10, False, 2.53e-4, True),
    ("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", (1e-4, 1e6), 10, True, 7.59e-2, True),
]


@pytest.mark.parametrize(("text", "band", "order", "refined", "measured", "tf_fails"), STEP_CASES)
def test_step_matches_exact_where_tf_route_fails(text, band, order, refined, measured, tf_fails):
    """Step responses over the band's time range (grids ending at 100/ω_h … 1/ω_b)."""
    exact = FractionalTF.parse(text)
    grids = _time_grids(band)
    error_ss = _max_error(exact.to_oustaloup(*band, order, refined, form="ss"), exact, grids)
    error_tf = _max_error(exact.to_oustaloup(*band, order, refined), exact, grids)
    # the approximation's own error (measured value in STEP_CASES), never NaN
    assert error_ss < 3 * measured
    if tf_fails:
        # measured: NaN, or 3.1e3 for the second system on 1e-4…1e4 with N = 5
        assert not error_tf < 1.0
    else:
        assert error_tf == pytest.approx(error_ss, rel=1e-6)  # same approximation


# (text, band, N, refined, measured max distance to the 60-digit step of the rational function)
ROUNDING_CASES = [
    ("1/(s^0.5 + 1)", (1e-4, 1e6), 10, False, 2.7e-11),
    ("1/(s^0.5 + 1)", (1e-4, 1e6), 10, True, 1.5e-10),
    ("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", (1e-4, 1e4), 5, False, 1.7e-12),
    ("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", (1e-4, 1e6), 10, True, 1.1e-8),
]


@pytest.mark.parametrize(("text", "band", "order", "refined", "measured"), ROUNDING_CASES)
def test_step_is_the_rational_approximation_to_rounding(text, band, order, refined, measured):
    """The ss route's error against the exact response is the filters', not rounding."""
    system = FractionalTF.parse(text)
    realized = system.to_oustaloup(*band, order, refined, form="ss")
    num, den = _mp_fractional(system, band, order, refined)
    roots = _mp_roots(den, realized.poles())  # all poles of the approximation, 60 digits
    assert realized.nstates == len(roots)  # minimal: the transfer function's degree
    rounding = approximation = 0.0
    for t in _time_grids(band):
        reference = _mp_step(num, den, roots, t[::20])
        y = ct.step_response(realized, t).outputs[::20]
        rounding = max(rounding, float(np.max(np.abs(y - reference))))
        exact = system.step_response(t).outputs[::20]
        approximation = max(approximation, float(np.max(np.abs(exact - reference))))
    assert rounding < 3 * measured
    assert approximation > 1e4 * rounding  # approximation measured 2.1e-3 … 6.2e-2


# (text, measured max relative error against the factored approximation on 1e-4…1e6, N = 10)
FREQUENCY_CASES = [
    ("1/(s^0.5 + 1)", 2.3e-13),
    ("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", 1.1e-10),
    ("(0.3 s^0.4 + 1)/(0.8 s^2.2 + 0.5 s^0.9 + 1)", 6.0e-11),
    ("(s^2.5 + 3 s)/(s^2.5 + s^2 + 1)", 8.3e-13),
    ("s/(s^1.5 + 1)", 1.5e-12),
    ("s^0.5", 1.3e-11),
]


@pytest.mark.parametrize(("text", "measured"), FREQUENCY_CASES)
def test_frequency_response_is_the_factored_approximation(text, measured):
    system = FractionalTF.parse(text)
    band = (1e-4, 1e6)
    w = np.logspace(-4, 6, 81)
    realized = system.to_oustaloup(*band, 10, form="ss")
    expected = _factored_fractional(system, band, 10, False, 1j * w)
    # rounding of the positive-order filters' D u + C x (see oustaloup_ss), largest for s^0.9
    assert np.max(np.abs(realized(1j * w) / expected - 1)) < 3 * measured
    # minimal: as many states as the transfer function's degree
    assert realized.nstates == len(system.to_oustaloup(*band, 10).den[0][0]) - 1


def test_integer_parts_stay_exact_in_state_space():
    band = (1e-2, 1e2)
    # s^1.5 -> s · F_0.5(s): DC gain exactly 1 (measured 0); the standard s^0.5: 1/(1 + ω_b^0.5)
    assert FractionalTF.parse("1/(s^1.5 + 1)").to_oustaloup(*band, 5, form="ss").dcgain() == (
        pytest.approx(1.0, abs=1e-12)
    )
    approx = FractionalTF.parse("1/(s^0.5 + 1)").to_oustaloup(*band, 5, form="ss")
    assert approx.dcgain() == pytest.approx(1 / 1.1, abs=1e-12)  # measured 3.6e-15
    # 1/(s^2.5 + s^2 + 1): a chain of 2 integrators and one 11-state filter
    approx = FractionalTF.parse("1/(s^2.5 + s^2 + 1)").to_oustaloup(1e-3, 1e3, 5, form="ss")
    assert approx.nstates == 2 + 11
    assert approx.dcgain() == pytest.approx(1.0, abs=1e-12)


def test_shared_fraction_gets_a_second_filter():
    """(s^0.5 + 2)/(s^1.5 + 1): 0.5 in numerator and denominator, non-proportional."""
    system = FractionalTF.parse("(s^0.5 + 2)/(s^1.5 + 1)")
    realized = system.to_oustaloup(1e-4, 1e4, 5, form="ss")
    degree = len(system.to_oustaloup(1e-4, 1e4, 5).den[0][0]) - 1
    assert (degree, realized.nstates) == (12, 23)  # 11 hidden modes, as documented
    # the hidden modes are the filter's own (stable) poles; measured 0 (exactly its diagonal)
    extra = oustaloup_zpk(0.5, 1e-4, 1e4, 5)[1]
    assert _nearest_relative(realized.poles(), extra) < 1e-12
    w = np.logspace(-4, 4, 41)
    expected = _factored_fractional(system, (1e-4, 1e4), 5, False, 1j * w)
    # measured 1.9e-14
    np.testing.assert_allclose(realized(1j * w), expected, rtol=6e-14)


@pytest.mark.parametrize(
    ("num", "den", "match"),
    [
        ([(1.0, 1.5)], [(1.0, 0.5), (1.0, 0.0)], "improper"),
        # s^1.5 - 100 s: leading term s (F_0.5(∞) - 100) = 0 with ω_h^0.5 = 100
        ([(1.0, 0.0)], [(1.0, 1.5), (-100.0, 1.0), (1.0, 0.0)], "improper"),
        ([(1.0, 0.0)], [(1.0, -0.5)], ">= 0"),
        ([(1.0, 0.0)], [(0.0, 1.0)], "zero"),
    ],
)
def test_fractional_tf_ss_bad_input(num, den, match):
    with pytest.raises(ValueError, match=match) as info:
        fractional_tf_ss(num, den, 1e-4, 1e4, 5)
    assert "\n" not in str(info.value)


# -- FOPID and closed loops -------------------------------------------------------------------
def _per_input_expected(terms, s, band=CHAPTER_BAND, order=5):
    """Factored responses from each input: terms of order n + f (n >= 1) act on input n."""
    columns = {}
    for c, o in terms:
        n, f = _split(o, "trunc")
        value = c * (s**n if n < 0 else 1) * _factored_filter(f, band, order, False, s)
        columns[max(n, 0)] = columns.get(max(n, 0), 0) + value
    return columns


@pytest.mark.parametrize(
    ("terms", "inputs", "states", "measured"),
    [
        (FOPID_THESIS, ["u", "du"], 22, 1.8e-15),
        (FOPID_PROPER, ["u"], 22, 6.0e-13),
        # s^0.6 on u and s^2.6 on d2u share one filter, driven by 0.5 u + 0.3 u''
        ([(2.0, -1.35), (1.0, 0.0), (0.5, 0.6), (0.3, 2.6)], ["u", "du", "d2u"], 23, 3.6e-11),
    ],
)
def test_terms_realize_each_operator(terms, inputs, states, measured):
    controller = oustaloup_terms_ss(terms, *CHAPTER_BAND, 5)
    assert controller.input_labels == inputs
    assert controller.nstates == states  # one filter per fractional part, one integrator for s^-1
    assert np.allclose(np.tril(controller.A, -1), 0)  # upper triangular
    s = 1j * np.logspace(-4, 4, 81)
    response = np.reshape(controller(s), (len(inputs), len(s)))
    for k, expected in _per_input_expected(terms, s).items():
        # measured <= the value in the table (largest for the s^0.8 and s^0.6 filters)
        assert np.max(np.abs(response[k] / expected - 1)) < 3 * measured


@pytest.mark.parametrize(("terms", "measured"), [(FOPID_THESIS, 1.2e-15), (FOPID_PROPER, 5.9e-13)])
def test_loop_gain_is_controller_times_plant(terms, measured):
    loop = oustaloup_loop(terms, PLANT, *CHAPTER_BAND, 5)
    assert loop.ninputs == loop.noutputs == 1 and loop.nstates == 24
    s = 1j * np.logspace(-4, 4, 81)
    expected = sum(v * s**k for k, v in _per_input_expected(terms, s).items()) * PLANT(s)
    assert np.max(np.abs(loop(s) / expected - 1)) < 3 * measured


def test_derivative_outputs_and_relative_degree():
    measured = derivative_outputs(PLANT, 2)
    assert measured.output_labels == ["y", "dy", "d2y"]
    s = 1j * np.array([0.1, 1.0, 30.0])
    response = np.reshape(measured(s), (3, len(s)))
    for k in range(3):
        # measured 0 (exact integer arithmetic on this plant)
        np.testing.assert_allclose(response[k], s**k * PLANT(s), rtol=1e-14)
    with pytest.raises(ValueError, match="relative degree"):
        derivative_outputs(PLANT, 3)  # y''' would need u'
    with pytest.raises(ValueError, match="relative degree"):
        oustaloup_loop([(1.0, 2.1)], ct.tf([1.0], [1.0, 1.0]), *CHAPTER_BAND, 5)  # needs s^2 P
    loop = oustaloup_loop([(1.0, 1.1)], ct.tf([1.0], [1.0, 1.0]), *CHAPTER_BAND, 5)  # s P: fine
    assert loop.nstates == 1 + 11


@pytest.mark.parametrize(
    ("terms", "measured_poles", "measured_step", "tf_step"),
    [(FOPID_THESIS, 6.7e-14, 5.3e-15, 6.0e-3), (FOPID_PROPER, 1.0e-11, 1.9e-12, 7.5e-2)],
)
def test_closed_loop_poles_and_step_against_60_digits(
    terms, measured_poles, measured_step, tf_step
):
    """C(s) on 1e-4…1e4 with N = 5 (thesis §9) around 1/(s^2 - 1), unity feedback."""
    closed = ct.feedback(oustaloup_loop(terms, PLANT, *CHAPTER_BAND, 5), 1)
    characteristic = _characteristic(terms, 1.0)
    roots = _mp_roots(characteristic, closed.poles())  # all 24 roots, distinct, 60 digits
    assert _nearest_relative(closed.poles(), roots) < 3 * measured_poles
    assert np.max(closed.poles().real) < 0 and all(mpmath.re(r) < 0 for r in roots)
    # the transfer-function route's poles are right too at N = 5 (measured 3.2e-13 and 4.5e-13,
    # no spurious right-half-plane pole, nor at N = 20 or on 1e-6…1e6): its failure is the
    # simulation, a companion form built from the expanded polynomials
    t = np.linspace(0.0, 5.0, 5001)
    num, _ = _mp_loop(terms, CHAPTER_BAND, 5)
    reference = _mp_step(num, characteristic, roots, t[::100])
    y = ct.step_response(closed, t).outputs[::100]
    assert np.max(np.abs(y - reference)) < 3 * measured_step
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        y_tf = ct.step_response(ct.feedback(_tf_loop(terms), 1), t).outputs[::100]
    assert np.max(np.abs(y_tf - reference)) > tf_step / 3  # measured tf_step


@pytest.mark.parametrize(("terms", "measured"), [(FOPID_THESIS, 7.2e-13), (FOPID_PROPER, 7.1e-11)])
def test_gain_sweep_has_no_spurious_right_half_plane_branch(terms, measured):
    loop = oustaloup_loop(terms, PLANT, *CHAPTER_BAND, 5)
    gains = np.logspace(-2, 3, 21)
    locus = closed_loop_poles(loop, gains)
    assert isinstance(locus, ct.PoleZeroData) and locus.loci.shape == (21, 24)
    unstable = []
    for k, poles in zip(gains, locus.loci, strict=True):
        roots = _mp_roots(_characteristic(terms, k), poles)
        assert _nearest_relative(poles, roots) < 3 * measured
        count = sum(1 for r in roots if mpmath.re(r) > 0)
        assert np.sum(poles.real > 0) == count
        unstable.append(count)
    # the sweep crosses from two unstable poles to none (stable from k = 0.056 and 0.32)
    assert unstable[0] == 2 and unstable[-1] == 0


def test_closed_loop_poles_equal_root_locus_map_on_a_small_loop():
    rational = ct.tf([1.0, 2.0], np.polymul([1.0, 1.0], np.polymul([1.0, -3.0], [1.0, 5.0])))
    companion = ct.ss(rational)
    change = np.random.default_rng(7).normal(size=(3, 3)) + 3 * np.eye(3)  # other coordinates
    inverse = np.linalg.inv(change)
    loop = ct.ss(
        change @ companion.A @ inverse, change @ companion.B, companion.C @ inverse, companion.D
    )
    gains = np.logspace(-1, 2, 13)
    ours = closed_loop_poles(loop, gains).loci
    theirs = ct.root_locus_map(rational, gains).loci  # polynomial roots: fine at degree 3
    for a, b in zip(ours, theirs, strict=True):
        # measured 2.4e-15 relative
        assert _nearest_relative(a, b) < 1e-14
    with pytest.raises(ValueError, match="gains"):
        closed_loop_poles(loop, [-1.0])


def test_ten_state_step_over_5_s_at_1_ms_is_fast():
    system = oustaloup_terms_ss([(1.0, 0.0), (1.0, -0.5), (1.0, 0.5)], 1e-2, 1e2, 2)
    assert system.nstates == 10
    t = np.linspace(0.0, 5.0, 5001)
    start = time.perf_counter()
    y = ct.step_response(system, t).outputs
    elapsed = time.perf_counter() - start
    assert np.all(np.isfinite(y))
    assert elapsed < 0.5  # measured 0.02 s (forced_response, one matrix exponential)


def test_terms_bad_input():
    for terms in ([], [(1.0, float("nan"))], [1.0], "s"):
        with pytest.raises(ValueError, match="oustaloup_terms_ss") as info:
            oustaloup_terms_ss(terms, *CHAPTER_BAND, 5)
        assert "\n" not in str(info.value)
    with pytest.raises(ValueError, match="oustaloup"):
        oustaloup_terms_ss([(1.0, 0.5)], 1e4, 1e-4, 5)
