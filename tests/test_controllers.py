"""PID controllers (:mod:`pendulab.controllers`): discretization, difference equations, anti-
windup, C code.

The discrete controllers are checked against the substitutions written out
by hand (backward difference ``s = (z - 1)/(Ts z)``, Tustin
``s = (2/Ts)(z - 1)/(z + 1)``, the ZOH equivalents of ``1/s`` and of a
first-order filter) and against :func:`control.sample_system`; the stateful
implementation against :func:`control.forced_response` of those transfer
functions.
"""

from __future__ import annotations

import re
import shutil
import subprocess

import control as ct
import numpy as np
import pytest

from pendulab.controllers import (
    METHODS,
    PID,
    Controller,
    DiscreteController,
    DiscretePID,
    difference_equation,
    format_difference_equation,
)
from pendulab.servo_pendulum.models import COMMAND_LIMIT

TS = 0.01
KP, KI, KD = -0.4, -5.0, -0.01  # the report's gains (§3.3-3.5)
LIMIT = COMMAND_LIMIT  # the rig's servo range, pi/3; PID has no limit by default
GCC = shutil.which("gcc")

# Points where the discrete transfer functions are compared: on the unit circle and off it.
Z_POINTS = np.concatenate(
    [np.exp(1j * np.array([0.01, 0.3, 1.0, 2.5, 3.1])), [2.0, 0.5 + 0.5j, -0.3]]
)


def hand_discrete(pid: PID, ts: float, method: str, z):
    """``C(z)`` by hand: the continuous ``kp + ki/s + kd s/(Tf s + 1)`` with ``s`` substituted, or
    term-wise ZOH."""
    z = np.asarray(z, complex)
    kp, ki, kd, tf = pid.kp, pid.ki, pid.kd, pid.derivative_filter
    if method == "zoh":
        # ZOH of ki/s is ki Ts/(z - 1); of kd s/(Tf s + 1) = (kd/Tf)(1 - 1/(Tf s + 1)) it is
        # (kd/Tf)(1 - (1 - a)/(z - a)) = (kd/Tf)(z - 1)/(z - a) with a = exp(-Ts/Tf).
        a = np.exp(-ts / tf) if tf else 0.0
        return kp + ki * ts / (z - 1) + (kd / tf * (z - 1) / (z - a) if kd else 0.0)
    s = (z - 1) / (ts * z) if method == "backward_diff" else (2 / ts) * (z - 1) / (z + 1)
    return kp + ki / s + kd * s / (tf * s + 1)


def coefficients(C: ct.TransferFunction) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator of a SISO transfer function, normalized to a monic denominator."""
    num = np.trim_zeros(np.asarray(C.num[0][0], float), "f")
    den = np.asarray(C.den[0][0], float)
    return num / den[0], den / den[0]


def evaluate(C: ct.TransferFunction, z) -> np.ndarray:
    return np.asarray(C(np.asarray(z, complex)), complex).ravel()


def run(controller: DiscretePID, errors) -> np.ndarray:
    return np.array([controller.update(float(e)) for e in errors])


# --------------------------------------------------------------------------- PI by hand
def test_pi_backward_difference_by_hand():
    # kp + ki Ts z/(z - 1) = ((kp + ki Ts) z - kp)/(z - 1) = (-0.45 z + 0.4)/(z - 1).
    C = PID(kp=KP, ki=KI).discretize(TS, "backward_diff")
    num, den = coefficients(C)
    np.testing.assert_allclose(num, [-0.45, 0.4], rtol=1e-12)
    np.testing.assert_allclose(den, [1.0, -1.0], rtol=1e-12)
    assert C.dt == TS


def test_pi_tustin_by_hand():
    # kp + (ki Ts/2)(z + 1)/(z - 1) = ((kp + ki Ts/2) z + (ki Ts/2 - kp))/(z - 1) = (-0.425 z +
    # 0.375)/(z - 1).
    num, den = coefficients(PID(kp=KP, ki=KI).discretize(TS, "tustin"))
    np.testing.assert_allclose(num, [-0.425, 0.375], rtol=1e-12)
    np.testing.assert_allclose(den, [1.0, -1.0], rtol=1e-12)


def test_pi_zoh_by_hand():
    # kp + ki Ts/(z - 1) = (kp z - kp + ki Ts)/(z - 1) = (-0.4 z + 0.35)/(z - 1).
    num, den = coefficients(PID(kp=KP, ki=KI).discretize(TS, "zoh"))
    np.testing.assert_allclose(num, [-0.4, 0.35], rtol=1e-12)
    np.testing.assert_allclose(den, [1.0, -1.0], rtol=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_p_alone_is_a_static_gain(method):
    C = PID(kp=KP).discretize(TS, method)
    num, den = coefficients(C)
    np.testing.assert_array_equal(num, [KP])
    np.testing.assert_array_equal(den, [1.0])
    assert C.dt == TS
    np.testing.assert_allclose(evaluate(C, Z_POINTS), KP, rtol=1e-15)


# --------------------------------------------------------------------------- filtered derivative
FILTERED = [
    PID(kp=KP, kd=KD, derivative_filter=0.01),
    PID(kp=KP, kd=KD, derivative_filter=0.025),
    PID(kp=KP, ki=KI, kd=KD, derivative_filter=0.02),
    PID(kp=KP, ki=KI),
]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("pid", FILTERED, ids=lambda p: f"{p.name}-Tf{p.derivative_filter:g}")
def test_proper_controllers_equal_sample_system(pid, method):
    ours = pid.discretize(TS, method)
    reference = ct.sample_system(pid.transfer_function(), TS, method=method)
    num, den = coefficients(ours)
    ref_num, ref_den = coefficients(reference)
    np.testing.assert_allclose(den, ref_den, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(num, ref_num, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(evaluate(ours, Z_POINTS), evaluate(reference, Z_POINTS), rtol=1e-9)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("pid", FILTERED, ids=lambda p: f"{p.name}-Tf{p.derivative_filter:g}")
def test_proper_controllers_by_hand(pid, method):
    C = pid.discretize(TS, method)
    np.testing.assert_allclose(
        evaluate(C, Z_POINTS), hand_discrete(pid, TS, method, Z_POINTS), rtol=1e-9
    )
    # No pole-zero pairs left over from the state-space route: the order is the number of dynamic
    # terms.
    assert len(coefficients(C)[1]) - 1 == bool(pid.ki) + bool(pid.kd)


def test_filtered_pd_backward_by_hand():
    # Tf = Ts = 0.01: -0.4 + kd (z - 1)/((Tf + Ts) z - Tf) = -0.4 - 0.5 (z - 1)/(z - 0.5) = (-0.9 z
    # + 0.7)/(z - 0.5).
    num, den = coefficients(
        PID(kp=KP, kd=KD, derivative_filter=0.01).discretize(TS, "backward_diff")
    )
    np.testing.assert_allclose(num, [-0.9, 0.7], rtol=1e-12)
    np.testing.assert_allclose(den, [1.0, -0.5], rtol=1e-12)


# --------------------------------------------------------------------------- unfiltered derivative
def test_unfiltered_pd_backward_difference():
    # kp + kd (z - 1)/(Ts z) = ((kp + kd/Ts) z - kd/Ts)/z = (-1.4 z + 1)/z.
    pid = PID(kp=KP, kd=KD)
    assert not pid.is_proper
    C = pid.discretize(TS, "backward_diff")
    num, den = coefficients(C)
    np.testing.assert_allclose(num, [-1.4, 1.0], rtol=1e-12)
    np.testing.assert_allclose(den, [1.0, 0.0], atol=1e-15)
    z = Z_POINTS
    np.testing.assert_allclose(evaluate(C, z), KP + KD * (z - 1) / (TS * z), rtol=1e-12)


def test_unfiltered_pd_tustin_has_a_pole_at_minus_one():
    # kp + kd (2/Ts)(z - 1)/(z + 1) = ((kp + 2 kd/Ts) z + (kp - 2 kd/Ts))/(z + 1) = (-2.4 z +
    # 1.6)/(z + 1).
    C = PID(kp=KP, kd=KD).discretize(TS, "tustin")
    num, den = coefficients(C)
    np.testing.assert_allclose(num, [-2.4, 1.6], rtol=1e-12)
    np.testing.assert_allclose(den, [1.0, 1.0], rtol=1e-12)
    z = Z_POINTS
    np.testing.assert_allclose(evaluate(C, z), KP + KD * (2 / TS) * (z - 1) / (z + 1), rtol=1e-12)
    np.testing.assert_allclose(C.poles(), [-1.0], atol=1e-12)


@pytest.mark.parametrize("method", ["backward_diff", "tustin"])
def test_unfiltered_pid_by_hand(method):
    pid = PID(kp=KP, ki=KI, kd=KD)
    C = pid.discretize(TS, method)
    np.testing.assert_allclose(
        evaluate(C, Z_POINTS), hand_discrete(pid, TS, method, Z_POINTS), rtol=1e-10
    )


def test_unfiltered_derivative_has_no_zoh_equivalent():
    with pytest.raises(ValueError, match="zero-order-hold"):
        PID(kp=KP, kd=KD).discretize(TS, "zoh")
    with pytest.raises(ValueError, match="zero-order-hold"):
        PID(kp=KP, kd=KD).implementation(TS, "zoh")


def test_bad_arguments():
    with pytest.raises(ValueError, match="unknown discretization"):
        PID(kp=KP).discretize(TS, "forward_diff")
    with pytest.raises(ValueError, match="unknown discretization"):
        PID(kp=KP).implementation(TS, "matched")
    with pytest.raises(ValueError, match="derivative_filter"):
        PID(kp=KP, kd=KD, derivative_filter=-0.01)
    with pytest.raises(ValueError, match="output_limit"):
        PID(kp=KP, output_limit=0.0)


# --------------------------------------------------------------------------- implementation =
# transfer function
IMPLEMENTED = [
    (PID(kp=KP, output_limit=None), METHODS),
    (PID(kp=KP, ki=KI, output_limit=None), METHODS),
    (PID(kp=KP, kd=KD, derivative_filter=0.01, output_limit=None), METHODS),
    (PID(kp=KP, ki=KI, kd=KD, derivative_filter=0.02, output_limit=None), METHODS),
    (PID(kp=KP, kd=KD, output_limit=None), ("backward_diff", "tustin")),
    (PID(kp=KP, ki=KI, kd=KD, output_limit=None), ("backward_diff", "tustin")),
]
CASES = [
    pytest.param(pid, method, id=f"{pid.name}-{method}")
    for pid, methods in IMPLEMENTED
    for method in methods
]


@pytest.mark.parametrize("pid, method", CASES)
def test_difference_equations_reproduce_forced_response(pid, method):
    rng = np.random.default_rng(7)
    errors = rng.normal(0.0, 0.5, 400)
    t = np.arange(len(errors)) * TS
    expected = np.asarray(
        ct.forced_response(pid.discretize(TS, method), T=t, U=errors).outputs, float
    ).ravel()
    controller = pid.implementation(TS, method)
    outputs = run(controller, errors)
    np.testing.assert_allclose(outputs, expected, rtol=0, atol=1e-12 * np.max(np.abs(expected)))
    # reset() returns it to rest: the same input gives the same output again.
    controller.reset()
    np.testing.assert_array_equal(run(controller, errors), outputs)


@pytest.mark.parametrize("method", ["backward_diff", "tustin"])
def test_difference_equation_by_hand_on_a_short_sequence(method):
    # u[k] = sum b_i e[k-i] + u[k-1] for the PI, with the hand coefficients above.
    b = {"backward_diff": (-0.45, 0.4), "tustin": (-0.425, 0.375)}[method]
    errors = [1.0, -0.5, 0.25, 2.0, 0.0]
    expected, previous_u, previous_e = [], 0.0, 0.0
    for e in errors:
        previous_u = b[0] * e + b[1] * previous_e + previous_u
        previous_e = e
        expected.append(previous_u)
    np.testing.assert_allclose(
        run(PID(kp=KP, ki=KI).implementation(TS, method), errors), expected, atol=1e-14
    )


# --------------------------------------------------------------------------- difference equation
# text
def test_difference_equation_coefficients_of_the_backward_pi():
    b, a = difference_equation(PID(kp=KP, ki=KI).discretize(TS, "backward_diff"))
    np.testing.assert_allclose(b, [-0.45, 0.4], rtol=1e-12)
    np.testing.assert_allclose(a, [1.0, -1.0], rtol=1e-12)


def test_difference_equation_pads_the_numerator():
    # Filtered PD by backward difference: (-0.9 z + 0.7)/(z - 0.5); P alone: a static gain.
    b, a = difference_equation(
        PID(kp=KP, kd=KD, derivative_filter=0.01).discretize(TS, "backward_diff")
    )
    np.testing.assert_allclose(b, [-0.9, 0.7], rtol=1e-12)
    np.testing.assert_allclose(a, [1.0, -0.5], rtol=1e-12)
    b, a = difference_equation(
        ct.tf([2.0], [4.0, -1.0], TS)
    )  # 2/(4z - 1) = 0.5 z^-1/(1 - 0.25 z^-1)
    np.testing.assert_allclose(b, [0.0, 0.5])
    np.testing.assert_allclose(a, [1.0, -0.25])
    with pytest.raises(ValueError, match="discrete"):
        difference_equation(ct.tf([1.0], [1.0, 1.0]))


def parse_terms(text: str) -> dict[tuple[str, int], float]:
    """``{(signal, lag): coefficient}`` from ``u[k] = c e[k] + c e[k-1] + c u[k-1]`` (a bare signal
    is 1)."""
    left, right = text.replace("−", "-").split("=")
    assert left.strip() == "u[k]"
    terms = {}
    pattern = r"([+-]?)\s*(\d+(?:\.\d*)?(?:e[+-]?\d+)?)?\s*([eu])\[k(?:-(\d+))?\]"
    for sign, number, signal, lag in re.findall(pattern, right.replace(" ", "")):
        value = float(number) if number else 1.0
        terms[(signal, int(lag or 0))] = -value if sign == "-" else value
    # Nothing else in the text.
    assert re.sub(pattern, "", right.replace(" ", "")) == ""
    return terms


def test_format_difference_equation_of_the_backward_pi():
    text = format_difference_equation(PID(kp=KP, ki=KI).discretize(TS, "backward_diff"))
    assert "\n" not in text
    assert text.startswith("u[k] = −0.45 e[k] + 0.4 e[k−1]")
    assert parse_terms(text) == {("e", 0): -0.45, ("e", 1): 0.4, ("u", 1): 1.0}


def test_format_difference_equation_exact_text():
    text = format_difference_equation(PID(kp=KP, ki=KI).discretize(TS, "backward_diff"))
    assert text == "u[k] = −0.45 e[k] + 0.4 e[k−1] + u[k−1]"


def test_format_difference_equation_plain_ascii():
    """For C code and other ASCII contexts: the same text with ``-``, no Unicode at all."""
    Cz = PID(kp=KP, ki=KI).discretize(TS, "backward_diff")
    text = format_difference_equation(Cz, unicode=False)
    assert text == "u[k] = -0.45 e[k] + 0.4 e[k-1] + u[k-1]"
    assert text.isascii()
    assert format_difference_equation(Cz).replace("−", "-") == text


def test_format_difference_equation_without_a_direct_term():
    # 2/(4z - 1) = 0.5 z^-1/(1 - 0.25 z^-1): the first term written has no leading "+".
    text = format_difference_equation(ct.tf([2.0], [4.0, -1.0], TS))
    assert text == "u[k] = 0.5 e[k−1] + 0.25 u[k−1]"


def test_format_difference_equation_other_signs():
    # Filtered PD, backward: u[k] = -0.9 e[k] + 0.7 e[k-1] + 0.5 u[k-1]; Tustin PD: ... - 1 u[k-1].
    text = format_difference_equation(
        PID(kp=KP, kd=KD, derivative_filter=0.01).discretize(TS, "backward_diff")
    )
    assert parse_terms(text) == {("e", 0): -0.9, ("e", 1): 0.7, ("u", 1): 0.5}
    text = format_difference_equation(PID(kp=KP, kd=KD).discretize(TS, "tustin"))
    assert parse_terms(text) == {("e", 0): -2.4, ("e", 1): 1.6, ("u", 1): -1.0}
    assert format_difference_equation(PID(kp=KP).discretize(TS, "tustin")) == "u[k] = −0.4 e[k]"


# --------------------------------------------------------------------------- anti-windup and
# saturation
def windup_run(
    method: str, clamped: bool, n_push: int = 200, n_back: int = 300, error: float = 2.0
):
    """A PI pushed into saturation by ``e = -error`` for ``n_push`` samples, then ``e = +error``.

    Without clamping, the controller has no limit and its output is clipped afterwards:
    what a controller whose integrator ignores the saturation puts out.
    """
    pid = PID(kp=KP, ki=KI, output_limit=LIMIT if clamped else None)
    controller = pid.implementation(TS, method)
    outputs, integrals = [], []
    for e in np.concatenate([np.full(n_push, -error), np.full(n_back, error)]):
        u = controller.update(e)
        outputs.append(u if clamped else float(np.clip(u, -LIMIT, LIMIT)))
        integrals.append(controller.integral)
    return np.array(outputs), np.array(integrals)


def samples_at_upper_limit_after_reversal(outputs, n_push=200):
    after = outputs[n_push:]
    return int(np.argmax(after < LIMIT)) if np.any(after < LIMIT) else len(after)


def test_clamping_backward_pi_by_hand():
    # e = -2: P term 0.8, each sample adds ki Ts e = 0.1 to the integral. I = 0.1 (u = 0.9), 0.2 (u
    # = 1.0);
    # the next would give 1.1 > pi/3, so the integral stays at 0.2 from then on.
    outputs, integrals = windup_run("backward_diff", clamped=True)
    np.testing.assert_allclose(outputs[:2], [0.9, 1.0], rtol=1e-12)
    np.testing.assert_array_equal(outputs[2:200], LIMIT)
    np.testing.assert_allclose(integrals[1:200], 0.2, rtol=1e-12)
    # Reversed (e = +2): I = 0.2 - 0.1 = 0.1, u = -0.8 + 0.1 = -0.7, out of saturation at once.
    assert samples_at_upper_limit_after_reversal(outputs) == 0
    assert outputs[200] == pytest.approx(-0.7, rel=1e-12)
    # Without clamping the integral reaches 200 * 0.1 = 20 and the output stays at the limit while
    # -0.8 + 20 - 0.1 j >= pi/3, i.e. for j <= 181.5: 181 samples.
    outputs, integrals = windup_run("backward_diff", clamped=False)
    assert integrals[199] == pytest.approx(20.0, rel=1e-12)
    assert samples_at_upper_limit_after_reversal(outputs) == int(
        np.floor((20.0 - 0.8 - LIMIT) / 0.1)
    )


@pytest.mark.parametrize("method", METHODS)
def test_clamped_integral_stays_bounded_and_recovers_sooner(method):
    outputs, integrals = windup_run(method, clamped=True)
    saturated = np.flatnonzero(outputs[:200] == LIMIT)
    assert len(saturated) > 150 and saturated[0] < 10
    # Once saturated, the integral does not move; it is at most the room left by the P term.
    assert np.ptp(integrals[saturated[0] : 200]) == 0.0
    assert integrals[199] <= LIMIT - KP * 2.0 + 1e-12
    unclamped_outputs, unclamped_integrals = windup_run(method, clamped=False)
    # The unclamped one winds up: about n ki Ts e = 20 after 200 samples.
    assert unclamped_integrals[199] == pytest.approx(20.0, rel=0.01)
    clamped_exit = samples_at_upper_limit_after_reversal(outputs)
    unclamped_exit = samples_at_upper_limit_after_reversal(unclamped_outputs)
    assert clamped_exit <= 1
    assert unclamped_exit > 150
    # Both settle on the same side once the windup has been unwound.
    assert outputs[-1] == unclamped_outputs[-1] == -LIMIT


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize(
    "pid",
    [
        PID(kp=KP, ki=KI, output_limit=LIMIT),
        PID(kp=-3.0, ki=-20.0, kd=KD, derivative_filter=0.02, output_limit=LIMIT),
        PID(kp=KP, kd=-0.05, derivative_filter=0.01, output_limit=LIMIT),
    ],
    ids=lambda p: p.name,
)
def test_output_never_exceeds_the_limit(pid, method):
    rng = np.random.default_rng(3)
    errors = np.concatenate([rng.normal(0.0, 3.0, 300), np.full(100, 5.0), np.full(100, -5.0)])
    outputs = run(pid.implementation(TS, method), errors)
    assert np.max(np.abs(outputs)) <= LIMIT
    assert np.any(
        np.abs(outputs) == LIMIT
    )  # the limit is actually reached, so the check means something
    assert np.any(np.abs(outputs) < LIMIT)


def test_no_limit_means_no_saturation():
    outputs = run(
        PID(kp=KP, ki=KI, output_limit=None).implementation(TS, "backward_diff"),
        np.full(100, -2.0),
    )
    # u[k] = 0.8 + 0.1 (k + 1), unbounded.
    np.testing.assert_allclose(outputs, 0.8 + 0.1 * np.arange(1, 101), rtol=1e-12)


# --------------------------------------------------------------------------- C code
C_PID = PID(
    kp=KP, ki=KI, kd=KD, derivative_filter=0.02, output_limit=LIMIT
)  # every coefficient non-integer in all three methods


def float_literals(code: str) -> np.ndarray:
    return np.array(
        [float(x) for x in re.findall(r"(?<![\w.])-?\d*\.?\d+(?:[eE][-+]?\d+)?(?=f\b)", code)]
    )


def hand_coefficients(method: str) -> dict[str, float]:
    """The constants of the difference equations (see :class:`DiscretePID`), by hand."""
    kp, ki, kd, tf, ts = C_PID.kp, C_PID.ki, C_PID.kd, C_PID.derivative_filter, TS
    if method == "backward_diff":
        alpha, beta, integral = tf / (tf + ts), kd / (tf + ts), ki * ts
    elif method == "tustin":
        alpha, beta, integral = (2 * tf - ts) / (2 * tf + ts), 2 * kd / (2 * tf + ts), ki * ts / 2
    else:
        alpha, beta, integral = np.exp(-ts / tf), kd / tf, ki * ts
    return {"kp": kp, "alpha": alpha, "beta": beta, "integral": integral, "limit": LIMIT}


@pytest.mark.parametrize("method", METHODS)
def test_c_code_contains_coefficients_and_clamping(method):
    controller = C_PID.implementation(TS, method)
    code = controller.c_code("pendulum_pid")
    assert "float pendulum_pid(float e)" in code
    literals = float_literals(code)
    for name, value in hand_coefficients(method).items():
        assert np.any(np.isclose(literals, value, rtol=1e-8, atol=0)), (name, value, literals)
    assert "i_next = integral;" in code  # clamping: the integrator keeps its previous value
    assert "u = u > limit ? limit : -limit;" in code
    assert code.count("{") == code.count("}")
    assert controller.alpha == pytest.approx(hand_coefficients(method)["alpha"], rel=1e-14)
    assert controller.beta == pytest.approx(hand_coefficients(method)["beta"], rel=1e-14)


def compile_and_run(code: str, function_name: str, inputs, tmp_path) -> np.ndarray:
    """Compile ``code`` with a ``main`` that feeds it ``inputs`` (strict C99, warnings as errors)
    and run it."""
    body = ",".join(f"{float(x):.9e}f" for x in inputs)
    main = (
        "#include <math.h>\n#include <stdio.h>\n" + code + "\n"
        f"static const float inputs[{len(inputs)}] = {{{body}}};\n"
        "int main(void) {\n"
        f"    for (int k = 0; k < {len(inputs)}; ++k)\n"
        f'        printf("%.9g\\n", (double){function_name}(inputs[k]));\n'
        "    return 0;\n}\n"
    )
    source, program = tmp_path / "controller.c", tmp_path / "controller"
    source.write_text(main)
    build = subprocess.run(
        [
            GCC,
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-O0",
            str(source),
            "-o",
            str(program),
            "-lm",
        ],
        capture_output=True,
        text=True,
    )
    assert build.returncode == 0, build.stderr
    result = subprocess.run([str(program)], capture_output=True, text=True, check=True)
    return np.array([float(line) for line in result.stdout.split()])


# : Controllers whose C code is compiled: the report's three loop controllers (whose constants
# include
#: the integers 0 and -1), a PID with filter in every method, and one without an output limit.
C_CASES = [
    pytest.param(PID(kp=KP, output_limit=LIMIT), "backward_diff", id="report-P-backward"),
    pytest.param(PID(kp=KP, kd=KD, output_limit=LIMIT), "backward_diff", id="report-PD-backward"),
    pytest.param(PID(kp=KP, kd=KD, output_limit=LIMIT), "tustin", id="report-PD-tustin"),
    pytest.param(PID(kp=-1.0, ki=KI, output_limit=LIMIT), "zoh", id="integer-kp-PI-zoh"),
    *[pytest.param(C_PID, method, id=f"PID+filter-{method}") for method in METHODS],
    pytest.param(
        PID(kp=KP, ki=KI, kd=KD, derivative_filter=0.02, output_limit=None),
        "tustin",
        id="no-limit",
    ),
]


@pytest.mark.parametrize("pid, method", C_CASES)
def test_c_code_has_only_valid_float_literals(pid, method):
    # Without a compiler: '0f', '-1f' (an integer constant with a float suffix) and 'inff' are not
    # C.
    code = pid.implementation(TS, method).c_code()
    assert re.search(r"(?<![\w.])\d+f\b", code) is None, code
    assert re.search(r"\b(inff|nanf|inf|nan)\b", code) is None, code


@pytest.mark.skipif(GCC is None, reason="gcc is not installed")
@pytest.mark.parametrize("pid, method", C_CASES)
def test_c_code_compiles_and_matches_update(pid, method, tmp_path):
    rng = np.random.default_rng(11)
    # float32 inputs, so that C and Python see the same numbers; large enough to saturate at times.
    inputs = np.concatenate(
        [rng.normal(0.0, 2.0, 60), np.full(20, -4.0), np.full(20, 4.0)]
    ).astype(np.float32)
    controller = pid.implementation(TS, method)
    expected = run(controller, inputs.astype(float))
    if pid.output_limit is not None:
        assert np.any(np.abs(expected) == LIMIT) and np.any(np.abs(expected) < LIMIT)
    outputs = compile_and_run(controller.c_code("step"), "step", inputs, tmp_path)
    # Single-precision arithmetic: a few units of 1e-7 relative per operation, on outputs of a few
    # rad.
    np.testing.assert_allclose(
        outputs, expected, rtol=0, atol=2e-5 * max(1.0, np.max(np.abs(expected)))
    )


# --------------------------------------------------------------------------- defaults and
# protocols
def test_no_output_limit_by_default():
    # The rig's pi/3 is the rig's, not the controller's: pass output_limit=COMMAND_LIMIT for it.
    assert PID(kp=KP).output_limit is None
    outputs = run(PID(kp=-10.0).implementation(TS, "backward_diff"), [1.0, -2.0])
    np.testing.assert_allclose(outputs, [-10.0, 20.0], rtol=1e-15)


def test_pid_and_its_implementation_satisfy_the_protocols():
    pid = PID(kp=KP, ki=KI, kd=KD, derivative_filter=0.02)
    assert isinstance(pid, Controller)
    for method in METHODS:
        implementation = pid.implementation(TS, method)
        assert isinstance(implementation, DiscreteController)
        assert isinstance(implementation, DiscretePID)
        assert implementation.sample_time == TS
    # And the protocols are not vacuous: an object without the methods does not satisfy them.
    assert not isinstance(object(), Controller)
    assert not isinstance(object(), DiscreteController)
    assert not isinstance(pid, DiscreteController)  # no update(): a design, not an implementation


def test_any_object_with_the_methods_is_a_discrete_controller():
    class Doubler:
        sample_time = TS

        def reset(self):
            pass

        def update(self, error):
            return 2.0 * error

    assert isinstance(Doubler(), DiscreteController)


def test_frequency_response_is_the_continuous_design():
    pid = PID(kp=KP, ki=KI, kd=KD, derivative_filter=0.02)
    w = np.array([0.1, 1.0, 7.9, 50.0, 400.0])
    s = 1j * w
    by_hand = KP + KI / s + KD * s / (0.02 * s + 1)
    response = pid.frequency_response(w)
    np.testing.assert_allclose(np.asarray(response.omega), w, rtol=1e-15)
    np.testing.assert_allclose(np.asarray(response.complex, complex).ravel(), by_hand, rtol=1e-12)


@pytest.mark.parametrize(
    "pid",
    [PID(kp=KP, kd=KD), PID(kp=KP, ki=KI, kd=KD), PID(kp=0.0, ki=2.0, kd=-0.3)],
    ids=lambda p: p.name,
)
def test_tustin_of_an_unfiltered_pid_is_the_bilinear_substitution(pid):
    # C(s) = (kd s^2 + kp s + ki) / s with s = c (z - 1)/(z + 1), c = 2/Ts; times (z + 1)^2 / (z +
    # 1)^2: num = kd c^2 (z - 1)^2 + kp c (z - 1)(z + 1) + ki (z + 1)^2, den = c (z - 1)(z + 1).
    # Without an integral term the common factor (z + 1) cancels: num / (z + 1), den = c (z - 1)...
    # over (z + 1) instead, i.e. C(s) = kd s + kp gives num = kd c (z - 1) + kp (z + 1), den = z +
    # 1.
    c = 2.0 / TS
    zm1, zp1 = np.array([1.0, -1.0]), np.array([1.0, 1.0])
    if pid.ki:
        num = (
            pid.kd * c**2 * np.polymul(zm1, zm1)
            + pid.kp * c * np.polymul(zm1, zp1)
            + pid.ki * np.polymul(zp1, zp1)
        )
        den = c * np.polymul(zm1, zp1)
    else:
        num = pid.kd * c * zm1 + pid.kp * zp1
        den = zp1
    num, den = num / den[0], den / den[0]
    got_num, got_den = coefficients(pid.discretize(TS, "tustin"))
    np.testing.assert_allclose(got_den, den, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(got_num, num, rtol=1e-12, atol=1e-12 * np.max(np.abs(num)))


def test_c_code_has_only_the_terms_the_controller_has():
    """A P or PD controller carries no integrator; backward-difference PI needs no e_prev."""
    pd = PID(kp=-0.4, kd=-0.01, output_limit=np.pi / 3)
    tustin = pd.implementation(0.01, "tustin").c_code()
    assert "integral" not in tustin and "increment" not in tustin
    # Tustin of an unfiltered derivative keeps its state (the pole at z = -1); backward
    # difference without a filter has none.
    assert "derivative = d_next;" in tustin
    assert "derivative" not in pd.implementation(0.01, "backward_diff").c_code()
    p_code = PID(kp=-0.4).implementation(0.01, "backward_diff").c_code()
    assert "static" not in p_code and "e_prev" not in p_code
    pi_code = PID(kp=-0.4, ki=-5.0).implementation(0.01, "backward_diff").c_code()
    assert "e_prev" not in pi_code and "integral = i_next;" in pi_code


def test_c_code_comment_names_only_the_controllers_own_gains():
    pd_code = PID(kp=-0.4, kd=-0.01, derivative_filter=0.02).implementation(0.01).c_code()
    header = pd_code.split("*/")[0]
    assert "kd = -0.01 s" in header and "Tf = 0.02 s" in header
    assert "ki" not in header
    p_header = PID(kp=-0.4).implementation(0.01).c_code().split("*/")[0]
    assert "kd" not in p_header and "Tf" not in p_header
