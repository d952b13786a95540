"""FractionalStateSpace: exact Caputo responses, conversions, Matignon on eig(A), validation.

Every response is checked against a route that does not use the modal sum:
the matrix exponential (q = 1), erfcx (q = 1/2), python-control (q = 1),
numerical quadrature, the pendulab Caputo operator, and the partial-fraction
responses of :class:`FractionalTF` (for a Caputo initial condition, the
free output is the step response of λ C (λI − A)^{-1} x0, λ = s^q).
"""

from __future__ import annotations

import control as ct
import helpers
import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
from scipy.special import erfcx

from pendulab.fractional.mittag_leffler import mittag_leffler
from pendulab.fractional.operators import caputo
from pendulab.fractional.state_space import FractionalStateSpace
from pendulab.fractional.transfer_function import FractionalTF

A_OSC = np.array([[0.0, 1.0], [-2.0, -0.5]])  # eigenvalues −0.25 ± 1.39j (1/s^q)
X0 = np.array([1.0, -0.5])
T = np.linspace(0.0, 10.0, 201)  # s


def free_output_by_transfer_function(A, x0, C, q, t):
    """y(t) of ᶜD^q x = A x, x(0) = x0, as the step response of λ C (λI - A)^{-1} x0."""
    g0 = FractionalStateSpace(A, x0, C, 0.0, q).to_transfer_function()
    return (g0 * FractionalTF([(1.0, q)], [(1.0, 0.0)])).step_response(t).outputs


def test_order_one_is_the_matrix_exponential():
    system = FractionalStateSpace(A_OSC, [0, 1], [1, 0], 0, 1.0)
    states = system.initial_response(T, X0).states
    expected = np.array([scipy.linalg.expm(A_OSC * t) @ X0 for t in T]).T
    # measured 2.7e-14
    np.testing.assert_allclose(states, expected, rtol=0, atol=1e-13)


def test_half_order_relaxation_is_erfcx():
    # ᶜD^{1/2} x = -2 x, x(0) = 1: x = E_{1/2}(-2 √t) = erfcx(2 √t).
    system = FractionalStateSpace(-2.0, 1.0, 1.0, 0.0, 0.5)
    # measured 3.3e-16
    np.testing.assert_allclose(
        system.initial_response(T, 1.0).outputs, erfcx(2 * np.sqrt(T)), rtol=0, atol=1e-15
    )


@pytest.mark.parametrize("q", [0.3, 0.7, 1.3, 1.8])
def test_free_response_equals_the_transfer_function_route(q):
    system = FractionalStateSpace(A_OSC, [0, 1], [1, 0], 0, q)
    ours = system.initial_response(T, X0).outputs
    # The eigenvalues are at ±100° from the real axis: unstable for q = 1.3 and 1.8, whose
    # outputs grow to ~100. Measured 3.4e-14 absolute (q = 1.3), 8.3e-15 relative (q = 1.8).
    np.testing.assert_allclose(
        ours, free_output_by_transfer_function(A_OSC, X0, [1, 0], q, T), rtol=3e-14, atol=1e-13
    )


def test_initial_rate_term_is_the_integral_of_the_relaxation():
    # q = 1.5, x(0) = 0, x'(0) = 1: x = t E_{q,2}(-t^q) = ∫_0^t E_q(-τ^q) dτ.
    system = FractionalStateSpace(-1.0, 1.0, 1.0, 0.0, 1.5)
    t = np.array([0.5, 2.0, 5.0, 9.0])
    ours = system.initial_response(t, 0.0, dx0=1.0).outputs

    def relaxation(s):
        return mittag_leffler(-(s**1.5), 1.5)

    expected = [
        scipy.integrate.quad(
            lambda s: mittag_leffler(-(s**1.5), 1.5), 0, ti, epsabs=1e-15, epsrel=1e-13
        )[0]
        for ti in t
    ]
    # measured 6.7e-16
    np.testing.assert_allclose(ours, expected, rtol=0, atol=3e-15)


def test_free_response_satisfies_the_caputo_equation():
    q, h = 0.6, 1e-3
    t = np.arange(0.0, 5.0 + h / 2, h)
    states = FractionalStateSpace(A_OSC, [0, 1], [1, 0], 0, q).initial_response(t, X0).states
    residual = np.array([caputo(x, q, h) for x in states]) - A_OSC @ states
    # The L1 scheme is O(h^(2-q)) where x is smooth; measured 2.7e-5 for t >= 0.5 s
    # (|A x| up to 1.75).
    assert np.max(np.abs(residual[:, t >= 0.5])) < 8e-5


@pytest.mark.parametrize(
    "text", ["1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", "1/(s^1.4 - 0.5 s^0.7 + 1)", "(s^0.5 + 2)/(s + 3)"]
)
def test_modal_step_equals_partial_fractions(text):
    tf = FractionalTF.parse(text)
    system = FractionalStateSpace.from_transfer_function(tf)
    # measured 2.8e-14 (22 states, q = 0.1), 4e-16 otherwise
    np.testing.assert_allclose(
        system.step_response(T).outputs, tf.step_response(T).outputs, rtol=0, atol=1e-13
    )


def test_order_one_step_of_a_mimo_system_is_python_controls():
    A = np.array([[-1.0, 2.0], [-3.0, -0.4]])
    B = np.array([[1.0, 0.5], [0.0, 1.0]])
    C = np.array([[1.0, 0.0], [0.3, 1.0]])
    D = np.array([[0.0, 0.1], [0.2, 0.0]])
    ours = FractionalStateSpace(A, B, C, D, 1.0).step_response(T, input=1)
    expected = ct.step_response(ct.ss(A, B, C, D), T).outputs[:, 1, :]
    # measured 5.6e-16
    np.testing.assert_allclose(ours.outputs, expected, rtol=0, atol=3e-15)
    assert ours.states.shape == (2, T.size) and ours.inputs.shape == (2, T.size)


def test_round_trip_and_the_direct_resolvent():
    tf = FractionalTF.parse("(0.3 s^0.2 + 1)/(0.8 s^2.2 + 0.5 s^0.9 + 1)")
    system = FractionalStateSpace.from_transfer_function(tf)
    assert system.order == pytest.approx(0.1) and system.nstates == 22
    s = np.array([0.3 + 2j, -1 + 0.5j, 4.0, 1j, 50j])
    resolvent = [
        (system.C @ np.linalg.solve(z**0.1 * np.eye(22) - system.A, system.B) + system.D)[0, 0]
        for z in s
    ]
    # measured 7e-15 and 1.2e-11 (the ss2tf coefficients carry ~1e-12 rounding)
    np.testing.assert_allclose(resolvent, tf(s), rtol=2e-14)
    np.testing.assert_allclose(system.to_transfer_function()(s), tf(s), rtol=4e-11)


def test_order_is_brought_below_two_and_eigenvalues_are_the_roots():
    system = FractionalStateSpace.from_transfer_function(FractionalTF.parse("1/(s^2.2 + 1)"))
    assert system.order == pytest.approx(1.1)
    np.testing.assert_allclose(np.sort_complex(system.poles_lambda), [-1j, 1j], atol=1e-15)
    biproper = FractionalStateSpace.from_transfer_function(
        FractionalTF.parse("(s^0.5 + 2)/(s^0.5 + 1)")
    )
    assert biproper.D[0, 0] == 1.0 and biproper.poles_lambda[0] == -1.0
    forced = FractionalStateSpace.from_transfer_function(
        FractionalTF.parse("1/(s + 1)"), order=0.5
    )
    assert forced.nstates == 2 and forced.order == 0.5


@pytest.mark.parametrize(
    ("coefficients", "q", "stable"),
    [
        ([1.0, -2 * np.cos(np.deg2rad(100)), 1.0], 1.2, False),  # roots at ±100° < 108°
        ([1.0, -2 * np.cos(np.deg2rad(120)), 1.0], 1.2, True),  # ±120° > 108°
        ([1.0, -0.5, 1.0], 0.7, True),  # a negative coefficient, roots at ±75.5° > 63°
        ([1.0, -0.5, 1.0], 1.0, False),  # the same polynomial in s: Routh says unstable
        ([1.0, 0.0, 1.0], 1.1, False),  # ±90° < 99°: 1/(s^2.2 + 1)
        ([1.0, 1.0], 1.8, True),  # λ = -1: 1/(s^1.8 + 1)
    ],
)
def test_matignon_on_eig_a_agrees_with_the_time_response(coefficients, q, stable):
    A = scipy.linalg.companion(coefficients)
    B = np.eye(len(A), 1)
    system = FractionalStateSpace(A, B, B.T, 0.0, q)
    assert system.is_stable() is stable
    t = np.linspace(0.0, 60.0, 241)
    y = np.abs(system.initial_response(t, np.ones(len(A))).states).max(axis=0)
    late = y[t >= 45].max()
    # Stable: the slowest mode has decayed (measured at most 0.024, the t^-q tail of q = 0.7);
    # unstable: it has grown (measured at least 1.3e3, q = 1.2 at ±100°).
    assert (late < 0.1) if stable else (late > 20)


def test_a_root_at_zero_and_the_boundary_are_not_stable():
    assert not FractionalStateSpace(0.0, 1, 1, 0, 0.5).is_stable()
    on_boundary = -2 * np.cos(np.pi / 4 * 1.5 * 2)  # roots at ±qπ/2 for q = 1.5 (135°)
    A = scipy.linalg.companion([1.0, on_boundary, 1.0])
    assert not FractionalStateSpace(A, [1, 0], [1, 0], 0, 1.5).is_stable()


def test_defective_matrix_is_refused():
    jordan = FractionalStateSpace([[-1.0, 1.0], [0.0, -1.0]], [0, 1], [1, 0], 0, 0.5)
    with pytest.raises(ValueError, match="defective") as error:
        jordan.initial_response(T, [1.0, 0.0])
    assert helpers.one_line(str(error.value))
    # A repeated but non-defective eigenvalue is fine: -I decouples.
    identity = FractionalStateSpace(-np.eye(2), np.eye(2), np.eye(2), 0, 0.5)
    x = identity.initial_response(T, [1.0, 2.0]).states
    np.testing.assert_allclose(x, np.outer([1.0, 2.0], erfcx(np.sqrt(T))), atol=1e-15)


@pytest.mark.parametrize(
    ("build", "match"),
    [
        (lambda: FractionalStateSpace([[1, 2, 3]], [1], [1], 0, 0.5), "square"),
        (
            lambda: FractionalStateSpace(-np.eye(2), [1, 2, 3], [1, 0], 0, 0.5),
            "B must have 2 rows",
        ),
        (lambda: FractionalStateSpace(-np.eye(2), [1, 0], [1, 0, 0], 0, 0.5), "C must have 2"),
        (lambda: FractionalStateSpace(-np.eye(2), [1, 0], [1, 0], [1, 2], 0.5), "D must have"),
        (lambda: FractionalStateSpace([[np.nan]], 1, 1, 0, 0.5), "non-finite"),
        (lambda: FractionalStateSpace(-1, 1, 1, 0, 2.0), r"in \(0, 2\)"),
        (lambda: FractionalStateSpace(-1, 1, 1, 0, 0.0), r"in \(0, 2\)"),
        (lambda: FractionalStateSpace(-1, 1, 1, 0, "half"), "order must be a number"),
        (lambda: FractionalStateSpace(-1, 1, 1, 0, 0.5).initial_response([-1.0], 1.0), "T must"),
        (lambda: FractionalStateSpace(-1, 1, 1, 0, 0.5).initial_response(T, [1, 2]), "x0 must"),
        (lambda: FractionalStateSpace(-1, 1, 1, 0, 0.5).initial_response(T, 1, 1), "dx0 needs"),
        (lambda: FractionalStateSpace(-1, 1, 1, 0, 0.5).step_response(T, input=1), "input must"),
        (
            lambda: FractionalStateSpace(
                -np.eye(2), np.eye(2), np.eye(2), 0, 0.5
            ).to_transfer_function(),
            "SISO",
        ),
        (
            lambda: FractionalStateSpace.from_transfer_function(FractionalTF.parse("s/1")),
            "improper",
        ),
        (lambda: FractionalStateSpace.from_transfer_function(ct.tf(1, [1, 1])), "FractionalTF"),
        (
            lambda: FractionalStateSpace.from_transfer_function(
                FractionalTF([(1, 0)], [(1, np.sqrt(2)), (1, 0)])
            ),
            "not commensurate",
        ),
    ],
)
def test_bad_input_raises_one_line(build, match):
    with pytest.raises(ValueError, match=match) as error:
        build()
    assert helpers.one_line(str(error.value))
