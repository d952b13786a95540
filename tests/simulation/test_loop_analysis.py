"""Linear analysis of a loop (:mod:`pendulab.simulation.loop_analysis`): the exact discrete loop,
its poles and stability against a loop assembled here from scratch, every crossing of the
report's loop gain against its printed transfer function, and the actuator-limit sweep on
``1/(s+1)``, simple enough for closed forms.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from scipy.linalg import expm
from scipy.optimize import brentq, linear_sum_assignment

from pendulab.controllers import METHODS, PID
from pendulab.published import get, lab_report_transfer_function
from pendulab.simulation import (
    actuator_limit_sweep,
    discrete_loop,
    discrete_loop_poles,
    loop_crossings,
    loop_is_stable,
    loop_stability,
)

TS = 0.01
KP, KI, KD = -0.4, -5.0, -0.01
G = lab_report_transfer_function()
PLANT = ct.ss(G)

# The report's G(s) = N s^2 / ((s - p)^2 (s^2 + a1 s + a0)), from its printed numbers.
N, P_SERVO = get("plant.numerator").value, get("servo.pole").value
A1, A0 = get("pendulum.a1").value, get("pendulum.a0").value


def hand_plant(s):
    return N * s**2 / ((s - P_SERVO) ** 2 * (s**2 + A1 * s + A0))


def zoh(A, B, ts):
    n = A.shape[0]
    augmented = np.zeros((n + B.shape[1], n + B.shape[1]))
    augmented[:n, :n], augmented[:n, n:] = A * ts, B * ts
    exponential = expm(augmented)
    return exponential[:n, :n], exponential[:n, n:]


def test_discrete_loop_matches_the_hand_closed_loop():
    # T = L/(1 + L), L = G_zoh(z) z^-n C(z); G_zoh from the exponential of the augmented matrix.
    A, B, C = np.asarray(PLANT.A), np.asarray(PLANT.B), np.asarray(PLANT.C)
    Ad, Bd = zoh(A, B, TS)
    z = np.exp(1j * np.array([0.02, 0.08, 0.3, 1.0, 3.0]))
    for pid, method, n in [
        (PID(kp=KP), "tustin", 0),
        (PID(kp=KP, ki=KI), "backward_diff", 6),
        (PID(kp=KP, kd=KD, derivative_filter=0.01), "zoh", 3),
    ]:
        g = np.array([(C @ np.linalg.solve(zi * np.eye(4) - Ad, Bd))[0, 0] for zi in z])
        c = np.asarray(pid.discretize(TS, method)(z), complex).ravel()
        L = g * c * z ** (-n)
        ours = np.asarray(discrete_loop(PLANT, pid.discretize(TS, method), n)(z), complex).ravel()
        np.testing.assert_allclose(ours, L / (1 + L), rtol=1e-8)


def hand_loop_matrix(b, a, n_delay):
    """State matrix of the sampled loop ``e = -theta``, ``u[k] = sum b_i e[k-i] - sum a_i u[k-i]``,
    applied ``n_delay`` samples later through a ZOH; built column by column from one step of the
    loop."""
    A, B, C = np.asarray(PLANT.A), np.asarray(PLANT.B), np.asarray(PLANT.C)[0]
    Ad, Bd = zoh(A, B, TS)
    Bd = Bd[:, 0]
    m = len(a) - 1
    b = np.concatenate([b, np.zeros(m + 1 - len(b))])
    nx = len(A)

    def one_step(v):
        x, w, d = v[:nx], v[nx : nx + m], v[nx + m :]
        e = -(C @ x)
        u = b[0] * e + (w[0] if m else 0.0)  # transposed direct form II
        w_next = [b[i + 1] * e - a[i + 1] * u + (w[i + 1] if i + 1 < m else 0.0) for i in range(m)]
        applied, d_next = (d[0], np.append(d[1:], u)) if n_delay else (u, np.zeros(0))
        return np.concatenate([Ad @ x + Bd * applied, w_next, d_next])

    size = nx + m + n_delay
    return np.column_stack([one_step(column) for column in np.eye(size)])


def assert_same_poles(ours, expected, atol):
    assert len(ours) == len(expected)
    distance = np.abs(np.subtract.outer(ours, expected))
    rows, cols = linear_sum_assignment(distance)
    assert np.max(distance[rows, cols]) < atol


# (controller, method, hand b, hand a): the hand coefficients of test_controllers.
POLE_CASES = {
    "P": (PID(kp=KP), "backward_diff", [KP], [1.0]),
    "PI backward": (PID(kp=KP, ki=KI), "backward_diff", [-0.45, 0.4], [1.0, -1.0]),
    "PD backward": (PID(kp=KP, kd=KD), "backward_diff", [-1.4, 1.0], [1.0, 0.0]),
    "PD Tustin": (PID(kp=KP, kd=KD), "tustin", [-2.4, 1.6], [1.0, 1.0]),
}


@pytest.mark.parametrize("n_delay", [0, 6])
@pytest.mark.parametrize("case", POLE_CASES)
def test_discrete_loop_poles_equal_the_hand_loop(case, n_delay):
    pid, method, b, a = POLE_CASES[case]
    poles = discrete_loop_poles(PLANT, pid.discretize(TS, method), n_delay)
    expected = np.linalg.eigvals(hand_loop_matrix(np.array(b), np.array(a), n_delay))
    # Every mode, including the integrator the plant's zeros hide; near-double poles are only
    # determined to ~sqrt(eps) relative.
    assert_same_poles(poles, expected, atol=1e-6)
    assert np.all(np.diff(np.abs(poles)) <= 1e-12)  # largest magnitude first


@pytest.mark.parametrize("n_delay", [0, 6])
def test_p_loop_is_stable(n_delay):
    C = PID(kp=KP).discretize(TS, "backward_diff")
    assert loop_stability(PLANT, C, n_delay) == "stable"
    assert loop_is_stable(PLANT, C, n_delay)
    assert np.max(np.abs(discrete_loop_poles(PLANT, C, n_delay))) < 1 - 1e-4


@pytest.mark.parametrize("method", METHODS)
def test_pi_loop_is_marginally_stable(method):
    # The integrator's pole at z = 1 meets the plant's zeros at z = 1 (its two zeros at s = 0, and
    # G_zoh(1) = G(0) = 0): a mode of u that theta does not see and that never decays.
    C = PID(kp=KP, ki=KI).discretize(TS, method)
    poles = discrete_loop_poles(PLANT, C)
    assert np.min(np.abs(poles - 1.0)) < 1e-6
    assert loop_stability(PLANT, C) == "marginally stable"
    assert not loop_is_stable(PLANT, C)
    others = poles[np.argsort(np.abs(poles - 1.0))][1:]
    assert np.max(np.abs(others)) < 1 - 1e-3  # every other mode decays
    assert loop_stability(PLANT, C, 6) == "marginally stable"


def test_unfiltered_pd_tustin_is_unstable_near_minus_one():
    C = PID(kp=KP, kd=KD).discretize(TS, "tustin")
    poles = discrete_loop_poles(PLANT, C)
    assert loop_stability(PLANT, C) == "unstable"
    assert not loop_is_stable(PLANT, C)
    largest = poles[0]
    assert abs(largest) > 1 + 1e-6
    assert abs(largest - (-1.0)) < 0.01  # the controller's own pole at -1, pushed just outside


def test_unfiltered_pd_backward_is_stable():
    C = PID(kp=KP, kd=KD).discretize(TS, "backward_diff")
    assert loop_stability(PLANT, C) == "stable"
    assert loop_is_stable(PLANT, C)


def hand_loop(w):
    return KP * hand_plant(1j * np.asarray(w, float))


def hand_phase(w, delay):
    """Continuous phase of ``-0.4 G(jw) e^{-jw delay}`` (rad).

    ``-0.4 N > 0`` and ``(jw)^2 = -w^2`` give ``pi``; each servo factor ``jw - p`` has argument
    ``atan(w/-p)``; the pendulum factor ``a0 - w^2 + j a1 w`` has ``atan2(a1 w, a0 - w^2)`` in (0,
    pi).
    """
    w = np.asarray(w, float)
    return np.pi - 2 * np.arctan(w / -P_SERVO) - np.arctan2(A1 * w, A0 - w**2) - w * delay


def wrap_degrees(angle):
    return (np.asarray(angle) + 180.0) % 360.0 - 180.0


@pytest.fixture(scope="module")
def crossings():
    L = KP * G
    return {0.0: loop_crossings(L, 0.0), 0.065: loop_crossings(L, 0.065)}


def test_hand_loop_is_the_report_loop():
    w = np.array([0.3, 3.0, 7.9, 20.0, 300.0])
    np.testing.assert_allclose(
        np.asarray((KP * G)(1j * w), complex).ravel(), hand_loop(w), rtol=1e-12
    )
    np.testing.assert_allclose(
        np.exp(1j * hand_phase(w, 0.0)), hand_loop(w) / np.abs(hand_loop(w)), atol=1e-12
    )


@pytest.mark.parametrize("delay", [0.0, 0.065])
def test_gain_crossovers_and_phase_margins(crossings, delay):
    found = crossings[delay]
    # |L| = 1 once below and once above the pendulum's resonance sqrt(a0) = 7.88 rad/s.
    resonance = np.sqrt(A0)

    def excess(w):
        return np.log(np.abs(hand_loop(w)))

    expected = [
        brentq(excess, 0.1, resonance, xtol=1e-13),
        brentq(excess, resonance, 1000.0, xtol=1e-13),
    ]
    np.testing.assert_allclose(found.gain_crossovers, expected, rtol=1e-6)
    # The delay does not move them (|e^{-jw tau}| = 1), it only takes phase.
    margins = wrap_degrees(180.0 + np.rad2deg(hand_phase(np.array(expected), delay)))
    np.testing.assert_allclose(found.phase_margins, margins, rtol=0, atol=1e-4)
    assert np.all((found.phase_margins > -180) & (found.phase_margins <= 180))


def test_phase_margins_agree_with_stability_margins_without_delay(crossings):
    found = crossings[0.0]
    _, pm, _, _, wgc, _ = ct.stability_margins(KP * G, returnall=True)
    order = np.argsort(wgc)
    np.testing.assert_allclose(found.gain_crossovers, np.asarray(wgc)[order], rtol=1e-6)
    np.testing.assert_allclose(found.phase_margins, np.asarray(pm)[order], rtol=0, atol=1e-4)
    # Without the delay the phase only approaches -180 degrees: no phase crossover, no gain margin.
    assert len(found.phase_crossovers) == 0 and len(found.gain_margins) == 0
    assert np.all(hand_phase(np.logspace(-2, 3, 1001), 0.0) > -np.pi)


def test_phase_crossovers_with_the_design_delay(crossings):
    found = crossings[0.065]
    w = found.phase_crossovers
    assert len(w) > 0
    # Every reported crossover has angle(L) - 0.065 w = -180 degrees, modulo 360 (here in rad, to
    # 1e-6).
    phase = np.angle(np.asarray((KP * G)(1j * w), complex).ravel()) - 0.065 * w
    residual = (phase + np.pi + np.pi) % (2 * np.pi) - np.pi
    np.testing.assert_allclose(residual, 0.0, atol=1e-6)
    # And none is missing: the hand phase falls monotonically from ~pi, crossing -pi - 2 pi m once
    # for each m with -pi - 2 pi m above its value at 1000 rad/s (the end of the search band).
    levels = -np.pi - 2 * np.pi * np.arange(
        0, int(np.floor((hand_phase(1000.0, 0.065) + np.pi) / (-2 * np.pi))) + 1
    )
    expected = [
        brentq(lambda f, level=level: hand_phase(f, 0.065) - level, 0.01, 1000.0, xtol=1e-12)
        for level in levels
    ]
    assert len(w) == len(expected) == 11
    np.testing.assert_allclose(w, expected, rtol=1e-6)
    # The first is the one that matters: about 19.9 rad/s, with gain margin 1/|L| there.
    assert w[0] == pytest.approx(19.89, abs=0.01)
    np.testing.assert_allclose(found.gain_margins, 1.0 / np.abs(hand_loop(w)), rtol=1e-6)


# =========================================================================== actuator_limit_sweep
FIRST_ORDER = ct.tf([1.0], [1.0, 1.0])


def test_sweep_columns_and_rows():
    sweep = actuator_limit_sweep(FIRST_ORDER, [0.5, 3.0, 10.0])
    assert list(sweep.columns) == ["kp", "stable", "bandwidth", "su_peak"]
    assert list(sweep["kp"]) == [0.5, 3.0, 10.0]
    assert sweep["stable"].dtype == bool


@pytest.mark.parametrize("kp", [3.0, 10.0, 50.0])
def test_sweep_bandwidth_of_a_first_order_loop(kp):
    # T = kp / (s + 1 + kp); |T(jw)| = 1/sqrt(2) at w^2 = 2 kp^2 - (1 + kp)^2. The bandwidth is the
    # last grid frequency with |T| >= 1/sqrt(2), so it lies within one grid step below the exact
    # value.
    w = np.logspace(-1, 3, 4000)
    exact = np.sqrt(2 * kp**2 - (1 + kp) ** 2)
    sweep = actuator_limit_sweep(FIRST_ORDER, [kp], frequencies=w)
    bandwidth = sweep["bandwidth"].iloc[0]
    step = exact * (w[1] / w[0] - 1)
    assert exact - step <= bandwidth <= exact + 1e-12
    assert bool(sweep["stable"].iloc[0])


def test_sweep_bandwidth_is_nan_when_T_never_reaches_minus_3_db():
    # kp = 1: |T| <= 1/2 at every frequency (absolute -3 dB is never reached).
    sweep = actuator_limit_sweep(FIRST_ORDER, [1.0])
    assert np.isnan(sweep["bandwidth"].iloc[0])


@pytest.mark.parametrize("kp", [0.5, 3.0, 10.0])
def test_sweep_su_peak_positive_gain(kp):
    # |S_u| = kp |jw + 1| / |jw + 1 + kp| grows with w towards kp: the peak is at the top of the
    # grid.
    w = np.logspace(-1, 3, 4000)
    top = w[-1]
    expected = kp * np.sqrt((top**2 + 1) / (top**2 + (1 + kp) ** 2))
    su_peak = actuator_limit_sweep(FIRST_ORDER, [kp], frequencies=w)["su_peak"].iloc[0]
    assert su_peak == pytest.approx(expected, rel=1e-12)
    assert su_peak == pytest.approx(kp, rel=1e-4)


def test_sweep_su_peak_negative_gain_and_stability():
    # kp = -0.5: |S_u| = 0.5 |jw + 1| / |jw + 0.5| decreases with w: the peak is at the bottom of
    # the grid.
    w = np.logspace(-1, 3, 400)
    sweep = actuator_limit_sweep(FIRST_ORDER, [-0.5, -2.0], frequencies=w)
    assert sweep["su_peak"].iloc[0] == pytest.approx(
        0.5 * np.sqrt((0.01 + 1) / (0.01 + 0.25)), rel=1e-12
    )
    # Closed-loop pole s = -1 - kp: stable for kp > -1.
    assert list(sweep["stable"]) == [True, False]


def _critical_gain(delay: float) -> tuple[float, float]:
    """Gain and frequency at which 1/(s+1) e^{-s delay} under proportional feedback loses
    stability."""
    w180 = brentq(lambda w: np.arctan(w) + w * delay - np.pi, 1e-6, np.pi / delay)
    return float(np.hypot(1.0, w180)), float(w180)


def test_sweep_delay_makes_a_large_gain_unstable():
    delay = 0.1
    critical, _ = _critical_gain(delay)
    sweep = actuator_limit_sweep(FIRST_ORDER, [0.9 * critical, 1.1 * critical, 50.0], delay=delay)
    assert list(sweep["stable"]) == [True, False, False]
    # Without the delay every positive gain is stable.
    assert actuator_limit_sweep(FIRST_ORDER, [1.1 * critical, 50.0])["stable"].all()


def test_sweep_frequency_response_includes_the_exact_delay():
    # |S_u| at chosen frequencies: kp / |1 + kp e^{-jw tau} / (1 + jw)|, by hand.
    delay, kp = 0.1, 5.0
    for w0 in (1.0, 8.0, 14.0):
        expected = kp / abs(1 + kp * np.exp(-1j * w0 * delay) / (1 + 1j * w0))
        got = actuator_limit_sweep(FIRST_ORDER, [kp], delay=delay, frequencies=[w0])[
            "su_peak"
        ].iloc[0]
        assert got == pytest.approx(expected, rel=1e-12)
    # The delay matters: e^{+jw tau} (the wrong sign) gives a different magnitude at 14 rad/s.
    wrong = kp / abs(1 + kp * np.exp(1j * 14.0 * delay) / (1 + 14j))
    got = actuator_limit_sweep(FIRST_ORDER, [kp], delay=delay, frequencies=[14.0])["su_peak"].iloc[
        0
    ]
    assert abs(got - wrong) > 0.1 * wrong


def test_sweep_su_peak_grows_near_the_stability_limit():
    delay = 0.1
    critical, w180 = _critical_gain(delay)
    w = np.logspace(-1, 3, 4000)
    peaks = actuator_limit_sweep(
        FIRST_ORDER, [0.5 * critical, 0.9 * critical, 0.99 * critical], delay=delay, frequencies=w
    )["su_peak"]
    assert np.all(np.diff(peaks) > 0)
    # Near the critical gain |1 + L| -> 0 at w180: |S_u| ~ kp / (1 - kp / critical).
    assert peaks.iloc[-1] > 20 * critical


def test_crossings_are_exact_on_a_coarse_grid():
    """Every crossing is solved for, not interpolated: 30 grid points give the exact frequencies.

    ``L = k / (s (s + 1))`` with a delay ``tau``: ``|L| = 1`` at
    ``w^2 = (sqrt(1 + 4 k^2) - 1) / 2`` and the phase is -180 deg where
    ``atan(w) + w tau = pi / 2``. Before the refinement, linear interpolation
    in log w on this 30-point grid put them off by 4.1e-4 and 6.3e-4
    (relative); measured now: 1e-15 for the gain crossover, 1e-13 for the
    phase crossover.
    """
    k, tau = 3.0, 0.1
    loop = ct.tf([k], [1.0, 1.0, 0.0])
    coarse = loop_crossings(loop, tau, frequencies=np.logspace(-2, 2, 30))
    fine = loop_crossings(loop, tau)
    gain_crossover = np.sqrt((np.sqrt(1 + 4 * k**2) - 1) / 2)
    # The first phase crossover: Newton's method on atan(w) + w tau - pi/2 (not brentq).
    w = 3.0
    for _ in range(50):
        w -= (np.arctan(w) + w * tau - np.pi / 2) / (1 / (1 + w**2) + tau)
    for result in (coarse, fine):
        assert result.gain_crossovers == pytest.approx([gain_crossover], rel=1e-12)
        assert result.phase_crossovers[0] == pytest.approx(w, rel=1e-11)
        assert result.gain_margins[0] == pytest.approx(w * np.sqrt(w**2 + 1) / k, rel=1e-11)


# =========================================================================== fractional dead time
from pandas import testing as pd_testing  # noqa: E402

from pendulab.simulation import (  # noqa: E402
    critical_gain,
    delayed_loop_poles,
    discrete_delayed_plant,
    dominant_pole_magnitudes,
    sampled_critical_gain,
    su_peak_gain,
    unstable_dead_times,
)


@pytest.mark.parametrize("method", ["backward_diff", "tustin"])
def test_delayed_loop_poles_at_whole_samples_are_the_discrete_loop_poles(method):
    controller = PID(kp=KP, kd=KD).discretize(TS, method)
    for n in range(0, 8):
        whole = discrete_loop_poles(PLANT, controller, n)
        fractional = delayed_loop_poles(PLANT, controller, n * TS)
        assert len(fractional) == len(whole)
        rows, cols = linear_sum_assignment(np.abs(whole[:, None] - fractional[None, :]))
        np.testing.assert_allclose(fractional[cols], whole[rows], atol=1e-9)
        # Continuous in the dead time across a whole sample: f -> Ts is the next whole sample.
        below = np.abs(delayed_loop_poles(PLANT, controller, (n + 1) * TS - 1e-9)[0])
        above = np.abs(discrete_loop_poles(PLANT, controller, n + 1)[0])
        assert below == pytest.approx(above, abs=1e-6)


def _fine_step_loop(plant, controller, dead_time, reference, steps, substeps=100):
    """The sampled loop integrated on a grid ``Ts / substeps`` from scratch.

    The command computed at ``k Ts`` is applied to the plant from ``k Ts + dead_time`` on (a
    multiple of the substep)."""
    A, B, C = np.asarray(plant.A), np.asarray(plant.B), np.asarray(plant.C)[0]
    h = TS / substeps
    Ah, Bh = zoh(A, B, h)
    c = ct.ss(controller)
    Ac, Bc, Cc, Dc = (np.atleast_2d(np.asarray(m, float)) for m in (c.A, c.B, c.C, c.D))
    lag = int(round(dead_time / h))
    assert abs(lag * h - dead_time) < 1e-12
    x, xc = np.zeros(A.shape[0]), np.zeros(Ac.shape[0])
    applied = np.zeros(steps * substeps + lag + 1)  # the command the plant sees in each substep
    theta = np.zeros(steps)
    for k in range(steps):
        theta[k] = C @ x
        e = reference - theta[k]
        u = float((Cc @ xc)[0] + Dc[0, 0] * e)
        xc = Ac @ xc + Bc[:, 0] * e
        applied[k * substeps + lag :] = u
        for j in range(substeps):
            x = Ah @ x + Bh[:, 0] * applied[k * substeps + j]
    return theta


@pytest.mark.parametrize(
    "pid, method, dead_time",
    [
        (PID(kp=KP), "backward_diff", 0.0537),
        (PID(kp=KP, kd=KD), "backward_diff", 0.0412),
        (PID(kp=KP, kd=KD), "tustin", 0.0055),
    ],
)
def test_discrete_delayed_plant_matches_a_fine_step_simulation(pid, method, dead_time):
    controller = pid.discretize(TS, method)
    steps, reference = 300, 0.1
    loop = ct.feedback(discrete_delayed_plant(PLANT, TS, dead_time) * ct.ss(controller), 1)
    model = ct.forced_response(loop, np.arange(steps) * TS, reference * np.ones(steps)).outputs
    hand = _fine_step_loop(PLANT, controller, dead_time, reference, steps)
    assert np.max(np.abs(hand)) > 1e-3  # the reference step moves the pendulum
    np.testing.assert_allclose(model, hand, atol=1e-9 * np.max(np.abs(hand)) + 1e-13)


def test_discrete_delayed_plant_of_a_first_order_plant_by_hand():
    # G = 1/(s+1), d = n Ts + f: x[k+1] = a x + b0 u[k-n] + b1 u[k-n-1], a = e^-Ts,
    # b0 = 1 - e^-(Ts-f) (the late part of the interval), b1 = e^-(Ts-f) (1 - e^-f).
    plant, n, f = ct.tf([1.0], [1.0, 1.0]), 2, 0.004
    a = np.exp(-TS)
    b0, b1 = 1 - np.exp(-(TS - f)), np.exp(-(TS - f)) * (1 - np.exp(-f))
    z = np.exp(1j * np.array([0.1, 0.7, 2.0]))
    hand = (b0 * z ** (-n) + b1 * z ** (-n - 1)) / (z - a)
    ours = np.asarray(discrete_delayed_plant(plant, TS, n * TS + f)(z), complex).ravel()
    np.testing.assert_allclose(ours, hand, rtol=1e-10)


def test_tustin_pd_is_unstable_only_in_windows_of_dead_time():
    # Whole samples: even delays put the pole near z = -1 outside the unit circle, odd ones inside.
    controller = PID(kp=KP, kd=KD).discretize(TS, "tustin")
    whole = dominant_pole_magnitudes(PLANT, controller, np.arange(4, 9) * TS)
    assert np.all(whole[::2] > 1.001) and np.all(whole[1::2] < 0.999)
    intervals = unstable_dead_times(PLANT, controller, np.linspace(0.0, 0.1, 101))
    # One window every two samples, each about one sample long (interior ones; the first and last
    # are cut by the grid).
    starts, ends = intervals[1:-1, 0], intervals[1:-1, 1]
    np.testing.assert_allclose(np.diff(starts), 2 * TS, atol=1e-6)
    np.testing.assert_allclose(ends - starts, TS, atol=1e-6)
    for edge in intervals.ravel()[1:-1]:
        assert np.abs(delayed_loop_poles(PLANT, controller, edge)[0]) == pytest.approx(1, abs=1e-9)
    for start, end in intervals:
        assert dominant_pole_magnitudes(PLANT, controller, [(start + end) / 2])[0] > 1
    assert dominant_pole_magnitudes(PLANT, controller, [0.05, 0.065]).max() < 1
    # The magnitudes already computed on the grid give the same windows, and must match it.
    grid = np.linspace(0.0, 0.1, 101)
    reused = unstable_dead_times(
        PLANT, controller, grid, dominant_pole_magnitudes(PLANT, controller, grid)
    )
    np.testing.assert_array_equal(reused, intervals)
    with pytest.raises(ValueError, match="shape"):
        unstable_dead_times(PLANT, controller, grid, np.ones(5))


def test_critical_gain_of_a_delayed_first_order_loop():
    delay = 0.1
    critical, _ = _critical_gain(delay)
    assert critical_gain(FIRST_ORDER, delay) == pytest.approx(critical, rel=1e-10)
    sweep = actuator_limit_sweep(FIRST_ORDER, [0.999 * critical, 1.001 * critical], delay=delay)
    assert list(sweep["stable"]) == [True, False]
    assert critical_gain(FIRST_ORDER) == np.inf  # the phase never reaches -180 deg


def test_sampled_critical_gain_of_a_first_order_loop():
    # G_zoh = (1 - a)/(z - a); with C = k the closed-loop pole is a - k (1 - a), at -1 for
    # k = (1 + a)/(1 - a).
    a = np.exp(-TS)
    unit = ct.tf([1.0], [1.0], TS)
    assert sampled_critical_gain(FIRST_ORDER, unit, 0.0, gains=np.geomspace(1, 1e3, 50)) == (
        pytest.approx((1 + a) / (1 - a), rel=1e-9)
    )
    # The report's loop with 6 samples: stable just below the critical factor, unstable above.
    p_unit = PID(kp=-1.0).discretize(TS, "backward_diff")
    k = sampled_critical_gain(PLANT, p_unit, 6 * TS)
    assert loop_is_stable(PLANT, PID(kp=-0.999 * k).discretize(TS, "backward_diff"), 6)
    assert not loop_is_stable(PLANT, PID(kp=-1.001 * k).discretize(TS, "backward_diff"), 6)


def test_sweep_accepts_controllers():
    w = np.array([0.3, 2.0, 9.0])
    kp, ki = 2.0, 3.0
    pi = PID(kp=kp, ki=ki)
    sweep = actuator_limit_sweep(
        FIRST_ORDER, [kp, PID(kp=kp), pi, pi.transfer_function()], frequencies=w
    )
    assert list(sweep.columns) == ["controller", "kp", "stable", "bandwidth", "su_peak"]
    # A number and a P controller are the same row.
    pd_testing.assert_series_equal(sweep.iloc[0, 1:], sweep.iloc[1, 1:], check_names=False)
    # S_u = C/(1 + C G) by hand, C = kp + ki/(jw), G = 1/(jw + 1).
    s = 1j * w
    C = kp + ki / s
    assert sweep["su_peak"].iloc[2] == pytest.approx(np.max(np.abs(C / (1 + C / (s + 1)))))
    assert sweep["su_peak"].iloc[3] == pytest.approx(sweep["su_peak"].iloc[2], rel=1e-12)
    assert np.isnan(sweep["kp"].iloc[3]) and sweep["kp"].iloc[2] == kp
    # 1/(s+1) under a PI: s^2 + (1 + kp) s + ki, stable.
    assert sweep["stable"].iloc[2]
    # The report's plant under its PI: the integrator cancels a zero at the origin, a closed-loop
    # pole at s = 0 remains (not stable), and |S_u| ~ |ki|/w grows at low frequency.
    report = actuator_limit_sweep(G, [PID(kp=KP, ki=KI)], delay=0.065)
    assert not report["stable"].iloc[0]
    assert report["su_peak"].iloc[0] == pytest.approx(abs(KI) / 0.1, rel=0.01)


def test_su_peak_gain_solves_the_peak_exactly():
    # One frequency w0: |S_u| = k |1 + j w0| / |1 + k + j w0| = p  <=>
    # k^2 (1 + w0^2 - p^2) - 2 p^2 k - p^2 (1 + w0^2) = 0.
    w0, p = 5.0, 3.0
    q = 1 + w0**2
    roots = np.roots([q - p**2, -2 * p**2, -(p**2) * q])
    expected = roots[roots > 0][0]
    got = su_peak_gain(FIRST_ORDER, p, (0.5, 50.0), frequencies=[w0])
    assert got == pytest.approx(expected, rel=1e-10)
    with pytest.raises(ValueError):
        su_peak_gain(FIRST_ORDER, p, (0.5, 1.0), frequencies=[w0])


def test_root_locus_asymptotes_by_hand():
    """Poles -1, -2, -3 and no zeros: centroid -2, angles 60, 180 and 300 degrees."""
    from pendulab.simulation import root_locus_asymptotes

    centroid, angles = root_locus_asymptotes(ct.tf([1.0], np.poly([-1.0, -2.0, -3.0])))
    assert centroid == pytest.approx(-2.0, rel=1e-12)
    np.testing.assert_allclose(np.rad2deg(angles), [60.0, 180.0, 300.0], rtol=1e-12)
    with pytest.raises(ValueError, match="no asymptotes"):
        root_locus_asymptotes(ct.tf([1.0, 1.0], [1.0, 2.0]))
