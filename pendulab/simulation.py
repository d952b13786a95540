"""Closed loops: a continuous plant under a sampled controller, and their linear analysis.

:func:`simulate_sampled_loop` runs what the rig runs. Every ``Ts`` the angle is
measured (with noise, or through an IMU's complementary filter), the
controller's difference equations compute a command, the command waits an
exact whole number of samples of dead time, and a zero-order hold applies it
to the plant, whose state advances by the plant's exact ZOH discretization.
Nothing is approximated by Padé. Without dead time, saturation and noise, the
result equals :func:`control.forced_response` of the discrete closed loop
(see :func:`discrete_loop`); the tests check that.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from .controllers import PID, DiscretePID
from .delay import pade
from .metrics import best_scale

__all__ = [
    "ImuModel",
    "simulate_sampled_loop",
    "discrete_loop",
    "discrete_loop_poles",
    "loop_is_stable",
    "loop_stability",
    "continuous_loop_initial_response",
    "crossings",
    "LoopCrossings",
    "loop_crossings",
    "actuator_limit_sweep",
    "crossings_table",
    "stability_table",
    "simulate_tap",
]


@dataclass(frozen=True)
class ImuModel:
    """The pendulum-angle estimate of the rig: a complementary filter.

    ``estimate[k] = a (estimate[k-1] + (gyro[k] - bias_estimate) Ts) + (1 - a) accel_angle[k]``

    Attributes
    ----------
    filter_coefficient : float
        ``a``.
    gyro_bias : float
        True gyro bias (rad/s).
    gyro_noise, accelerometer_noise : float
        White-noise standard deviations (rad/s, rad).
    calibration_samples : int
        If positive, the bias is estimated as the mean gyro reading over the
        first this many samples and subtracted from then on, as the report's
        start-up routine does with 100 samples. The controller does not run
        during calibration (the command is 0) and the filter restarts from
        the accelerometer angle when it ends.
    """

    filter_coefficient: float = 0.98
    gyro_bias: float = 0.0
    gyro_noise: float = 0.0
    accelerometer_noise: float = 0.0
    calibration_samples: int = 0


def _as_sequence(value, n: int, name: str) -> np.ndarray:
    if value is None:
        return np.zeros(n)
    if callable(value):
        raise TypeError(f"{name}: pass an array or a number, not a function")
    array = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} contains NaN or infinite values")
    return array


def simulate_sampled_loop(
    plant: ct.LTI,
    controller: DiscretePID,
    duration: float,
    *,
    reference=None,
    dead_time_samples: int = 0,
    initial_state=None,
    kick_time: float | None = None,
    kick_state=None,
    measurement_noise: float = 0.0,
    imu: ImuModel | None = None,
    seed: int = 0,
    feedback: bool = True,
) -> ct.TimeResponseData:
    """Simulate a continuous plant controlled by a sampled controller.

    Parameters
    ----------
    plant : control.StateSpace or control.TransferFunction
        Continuous, one input (the servo command ``u``, rad) and one output
        (``theta``, rad). For an IMU the angular rate is taken as the time
        derivative of the output, ``C (A x + B u)``.
    controller : DiscretePID
        Its sample time is the loop's.
    duration : float
        Simulated time (s).
    reference : float or array_like, optional
        ``theta_r`` at each sample (rad); default 0.
    dead_time_samples : int
        Whole samples between a command's computation and its application.
    initial_state : array_like, optional
        Plant state at ``t = 0``.
    kick_time, kick_state : float and array_like, optional
        At ``kick_time`` (s), ``kick_state`` is added to the plant state: an
        impulsive disturbance such as a tap on the pendulum (a jump of its
        angular velocity).
    measurement_noise : float
        White noise added to the measured angle (rad); ignored with ``imu``.
    imu : ImuModel, optional
        Measure the angle through a complementary filter instead.
    seed : int
        Seed of all noise.
    feedback : bool
        If False, the controller acts on the reference alone (open loop).

    Returns
    -------
    control.TimeResponseData
        Outputs ``theta`` (true), ``theta_measured``; input ``u`` (as
        applied to the plant, after the dead time) and ``reference``. The
        states are the plant's. Use ``.to_pandas()`` for a table.
    """
    sys = ct.ss(plant)
    if not sys.isctime():
        raise ValueError("simulate_sampled_loop needs a continuous-time plant")
    if sys.ninputs != 1 or sys.noutputs != 1:
        raise ValueError("simulate_sampled_loop needs a single-input single-output plant")
    if dead_time_samples < 0:
        raise ValueError(f"dead_time_samples must be >= 0, got {dead_time_samples}")
    Ts = controller.sample_time
    n = int(round(duration / Ts)) + 1
    t = np.arange(n) * Ts
    discrete = ct.sample_system(sys, Ts, method="zoh")
    Ad, Bd = np.asarray(discrete.A), np.asarray(discrete.B)[:, 0]
    A, B = np.asarray(sys.A), np.asarray(sys.B)[:, 0]
    C = np.asarray(sys.C)[0]
    r = _as_sequence(reference, n, "reference")
    x = np.zeros(sys.nstates) if initial_state is None else np.asarray(initial_state, dtype=float).copy()
    if x.shape != (sys.nstates,):
        raise ValueError(f"initial_state must have {sys.nstates} entries")
    kick_index = None
    if kick_time is not None:
        kick_index = int(round(kick_time / Ts))
        kick = np.asarray(kick_state, dtype=float)
        if kick.shape != (sys.nstates,):
            raise ValueError(f"kick_state must have {sys.nstates} entries")
    rng = np.random.default_rng(seed)
    controller.reset()
    pending = [0.0] * dead_time_samples  # commands computed but not yet applied
    applied = 0.0
    estimate, bias_estimate, gyro_sum = None, 0.0, 0.0
    states = np.empty((sys.nstates, n))
    theta = np.empty(n)
    measured = np.empty(n)
    command = np.empty(n)
    for k in range(n):
        if kick_index is not None and k == kick_index:
            x = x + kick
        states[:, k] = x
        theta[k] = C @ x
        if imu is None:
            measured[k] = theta[k] + (rng.normal(0.0, measurement_noise) if measurement_noise else 0.0)
        else:
            rate = C @ (A @ x + B * applied)
            gyro = rate + imu.gyro_bias + (rng.normal(0.0, imu.gyro_noise) if imu.gyro_noise else 0.0)
            accel = theta[k] + (rng.normal(0.0, imu.accelerometer_noise) if imu.accelerometer_noise else 0.0)
            calibrating = k < imu.calibration_samples
            if calibrating:
                gyro_sum += gyro
                if k == imu.calibration_samples - 1:
                    bias_estimate = gyro_sum / imu.calibration_samples
                    estimate = None  # restart the filter from the accelerometer once calibrated
            a = imu.filter_coefficient
            if calibrating:
                measured[k] = accel
            else:
                estimate = accel if estimate is None else a * (estimate + (gyro - bias_estimate) * Ts) + (1 - a) * accel
                measured[k] = estimate
        # While the IMU calibrates, the controller does not run (the rig's start-up routine).
        if imu is not None and k < imu.calibration_samples:
            computed = 0.0
        else:
            error = r[k] - measured[k] if feedback else r[k]
            computed = controller.update(error)
        pending.append(computed)
        applied = pending.pop(0)
        command[k] = applied
        x = Ad @ x + Bd * applied
    return ct.TimeResponseData(
        t, np.vstack([theta, measured]), states, np.vstack([command, r]),
        output_labels=["theta", "theta_measured"], input_labels=["u", "reference"],
        state_labels=list(sys.state_labels), title="sampled loop", sysname="sampled loop",
    )


def _discrete_parts(plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int):
    Ts = controller.dt
    if Ts is None or Ts is True or Ts == 0:
        raise ValueError("the controller must be a discrete-time transfer function with a sample time")
    plant_d = ct.sample_system(ct.ss(plant), Ts, method="zoh")
    delay = ct.ss(ct.tf([1.0], [1.0] + [0.0] * dead_time_samples, Ts)) if dead_time_samples else None
    return plant_d, delay


def discrete_loop(plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0) -> ct.StateSpace:
    """Discrete closed loop ``T(z) = L / (1 + L)`` with ``L = G_zoh(z) z^-n C(z)``, as a state space.

    ``G_zoh`` is the exact ZOH discretization of the plant at the
    controller's sample time; ``z^-n`` is the whole-sample dead time. This is
    the linear model of :func:`simulate_sampled_loop` (no saturation, no
    noise). It is built from state-space pieces, which stay accurate where
    the polynomials of a 4th-order plant sampled at 100 Hz would not.
    """
    plant_d, delay = _discrete_parts(plant, controller, dead_time_samples)
    loop = plant_d * (delay * ct.ss(controller) if delay is not None else ct.ss(controller))
    return ct.feedback(loop, 1)


def discrete_loop_poles(plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0) -> np.ndarray:
    """Every pole of the sampled closed loop, including cancelled ones, largest magnitude first.

    These are the eigenvalues of the closed loop's state matrix, so a
    controller pole cancelled by a plant zero (the PI integrator against the
    plant's zeros at ``z = 1``) still shows: it is a mode of the command ``u``.
    """
    poles = np.linalg.eigvals(np.asarray(discrete_loop(plant, controller, dead_time_samples).A))
    return poles[np.argsort(-np.abs(poles))]


#: Poles within this distance of the unit circle count as on it (marginal).
MARGINAL_TOLERANCE = 1e-6


def loop_stability(plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0) -> str:
    """``"stable"``, ``"marginally stable"`` or ``"unstable"``, from :func:`discrete_loop_poles`.

    Marginal means the largest pole magnitude is 1 within
    :data:`MARGINAL_TOLERANCE`: a mode that neither grows nor decays, such as
    the PI integrator that the plant's zeros at the origin hide from ``theta``.
    """
    largest = float(np.max(np.abs(discrete_loop_poles(plant, controller, dead_time_samples))))
    if largest < 1.0 - MARGINAL_TOLERANCE:
        return "stable"
    if largest <= 1.0 + MARGINAL_TOLERANCE:
        return "marginally stable"
    return "unstable"


def loop_is_stable(plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0) -> bool:
    """True if every closed-loop pole lies strictly inside the unit circle (see :func:`loop_stability`)."""
    return loop_stability(plant, controller, dead_time_samples) == "stable"


def continuous_loop_initial_response(
    plant: ct.LTI, controller: PID, T: np.ndarray, x0, delay: float = 0.0, pade_order: int = 6,
) -> ct.TimeResponseData:
    """Free response of the continuous loop ``u = -C(s) e^{-s delay} theta`` from plant state ``x0``.

    The delay is replaced by a Padé approximation of ``pade_order``; an
    unfiltered derivative is given a filter 1000 times faster than the
    plant's fastest pole so that the loop has a state-space realization.
    The loop is linear: ``controller.output_limit`` is not applied.
    Outputs: ``theta`` and the command ``u``.
    """
    sys = ct.ss(plant)
    pid = controller
    if not pid.is_proper:
        fastest = float(np.max(np.abs(sys.poles())))
        pid = PID(pid.kp, pid.ki, pid.kd, derivative_filter=1.0 / (1000.0 * fastest), output_limit=None)
    controller_ss = ct.ss(pid.transfer_function())
    feedback_path = controller_ss
    if delay > 0:
        # For a product b * a, python-control orders the states [a, b]: controller first, then delay.
        feedback_path = ct.ss(pade(delay, pade_order)) * controller_ss
    closed = ct.feedback(sys, feedback_path, sign=-1)
    # The controller is switched on at t = 0 without a derivative kick: its filter starts in
    # equilibrium with the initial angle (an integrator has none and starts at zero). The delay
    # starts empty: the first command reaches the plant after the dead time.
    x0 = np.asarray(x0, float)
    theta0 = float(np.asarray(sys.C)[0] @ x0)
    Ac, Bc = np.asarray(controller_ss.A), np.asarray(controller_ss.B)[:, 0]
    settled = np.zeros(controller_ss.nstates)
    if controller_ss.nstates and theta0 != 0.0 and abs(np.linalg.det(Ac)) > 1e-12 * max(1.0, np.abs(Ac).max()):
        settled = -np.linalg.solve(Ac, Bc) * theta0
    controller_state = np.concatenate([settled, np.zeros(feedback_path.nstates - controller_ss.nstates)])
    x = np.concatenate([x0, controller_state])
    response = ct.initial_response(closed, T=T, X0=x)
    theta = np.asarray(response.outputs, float)
    u = -np.asarray(ct.forced_response(feedback_path, T=T, U=theta, X0=controller_state).outputs, float)
    return ct.TimeResponseData(T, np.vstack([theta, u]), output_labels=["theta", "u"], title="continuous loop",
                               issiso=False)


def crossings(frequencies: np.ndarray, values: np.ndarray, level: float) -> np.ndarray:
    """Frequencies where ``values`` crosses ``level``, by linear interpolation in log frequency."""
    w = np.asarray(frequencies, float)
    v = np.asarray(values, float) - level
    i = np.flatnonzero(np.sign(v[1:]) != np.sign(v[:-1]))
    lw = np.log(w)
    fraction = v[i] / (v[i] - v[i + 1])
    return np.exp(lw[i] + fraction * (lw[i + 1] - lw[i]))


@dataclass(frozen=True)
class LoopCrossings:
    """Every crossing of a loop gain's Bode plot, with the margin at each.

    Attributes
    ----------
    gain_crossovers : numpy.ndarray
        Frequencies where ``|L| = 1`` (rad/s).
    phase_margins : numpy.ndarray
        ``180 + angle(L)`` at each gain crossover, wrapped to (-180, 180] (deg).
    phase_crossovers : numpy.ndarray
        Frequencies where ``angle(L) = -180 (mod 360)`` (rad/s).
    gain_margins : numpy.ndarray
        ``1 / |L|`` at each phase crossover (absolute, not dB).
    """

    gain_crossovers: np.ndarray
    phase_margins: np.ndarray
    phase_crossovers: np.ndarray
    gain_margins: np.ndarray


def loop_crossings(loop: ct.LTI, delay: float = 0.0, frequencies: np.ndarray | None = None) -> LoopCrossings:
    """All gain and phase crossings of ``L(jw) e^{-jw delay}``.

    :func:`control.stability_margins` reports only the smallest margins and
    cannot include a dead time; a band-pass plant like this one has two gain
    crossovers, and the delay moves the phase crossovers.
    """
    w = np.logspace(-2, 3, 200001) if frequencies is None else np.asarray(frequencies, float)
    response = np.asarray(loop(1j * w), dtype=complex).ravel()
    magnitude = np.abs(response)
    phase = np.unwrap(np.angle(response)) - w * delay
    gain_crossovers = crossings(w, np.log(magnitude), 0.0)
    # Phase crossings of -180 deg, modulo 360.
    turns = (phase + np.pi) / (2 * np.pi)
    phase_crossovers = np.sort(np.concatenate([
        crossings(w, turns, level) for level in range(int(np.floor(turns.min())), int(np.ceil(turns.max())) + 1)
    ])) if len(w) else np.zeros(0)
    at = lambda f: np.asarray(loop(1j * f), complex).ravel() * np.exp(-1j * f * delay)
    pm = np.rad2deg(np.angle(-at(gain_crossovers))) if len(gain_crossovers) else np.zeros(0)
    gm = 1.0 / np.abs(at(phase_crossovers)) if len(phase_crossovers) else np.zeros(0)
    return LoopCrossings(gain_crossovers, pm, phase_crossovers, gm)


def actuator_limit_sweep(plant: ct.LTI, gains, delay: float = 0.0, pade_order: int = 6,
                         frequencies: np.ndarray | None = None):
    """Proportional gains against closed-loop bandwidth and the peak of ``|S_u| = |C / (1 + C G)|``.

    For each ``kp``: whether the continuous loop ``kp G e^{-s delay}`` is
    stable (delay by Padé of ``pade_order``), the upper -3 dB frequency of
    ``|T| = |C G / (1 + C G)|`` (rad/s) and the peak of ``|S_u|`` over
    frequency. A reference of amplitude ``r`` asks for a command up to
    ``r * max|S_u|``, which must stay within the servo's +/- pi/3.

    Returns
    -------
    pandas.DataFrame
        Columns ``kp``, ``stable``, ``bandwidth`` (rad/s: NaN if ``|T|`` never
        reaches -3 dB, infinite if it is still above at the top of the
        frequency grid) and ``su_peak`` (over the grid).
    """
    import pandas as pd

    w = np.logspace(-1, 3, 4000) if frequencies is None else np.asarray(frequencies, float)
    G = np.asarray(plant(1j * w), complex).ravel() * np.exp(-1j * w * delay)
    delayed = ct.tf(plant) * (pade(delay, pade_order) if delay > 0 else 1)
    rows = []
    for kp in gains:
        loop = kp * G
        T = np.abs(loop / (1 + loop))
        su = np.abs(kp / (1 + loop))
        level = 1 / np.sqrt(2)
        if T[-1] >= level:
            bandwidth = float("inf")  # still above -3 dB at the top of the grid
        else:
            falling = crossings(w, T, level)
            bandwidth = float(falling[-1]) if len(falling) else float("nan")
        poles = ct.feedback(kp * delayed, 1).poles()
        rows.append({"kp": kp, "stable": bool(np.all(poles.real < 0)), "bandwidth": bandwidth,
                     "su_peak": float(su.max())})
    return pd.DataFrame(rows)


def crossings_table(loop: ct.LTI, label: str, delay: float, max_frequency: float = 150.0):
    """Every crossing of a loop's Bode plot up to ``max_frequency`` (rad/s), without and with ``delay`` (s).

    Returns
    -------
    pandas.DataFrame
        One row per crossing: loop, delay, kind of crossing, frequency
        (rad/s) and the margin there (phase margin in degrees or gain margin).
    """
    import pandas as pd

    w = np.logspace(-2, np.log10(max_frequency), 200001)
    rows = []
    for name, d in (("no delay", 0.0), (f"delay {delay:g} s", delay)):
        c = loop_crossings(loop, d, frequencies=w)
        for wc, pm in zip(c.gain_crossovers, c.phase_margins):
            rows.append({"loop": label, "delay": name, "crossing": "gain crossover",
                         "frequency (rad/s)": round(float(wc), 3), "margin": f"phase margin {pm:.1f}°"})
        for wp, gm in zip(c.phase_crossovers, c.gain_margins):
            rows.append({"loop": label, "delay": name, "crossing": "phase crossover",
                         "frequency (rad/s)": round(float(wp), 3),
                         "margin": f"gain margin {gm:.2f} ({20 * np.log10(gm):.1f} dB)"})
    return pd.DataFrame(rows)


def stability_table(pid: PID, plants: dict, sample_time: float, dead_time_samples: int,
                    methods=("backward_diff", "tustin")):
    """Stability of the sampled loop for each discretization and plant, without and with the dead time.

    Parameters
    ----------
    pid : PID
    plants : dict
        ``name -> continuous plant``.
    sample_time : float
        Ts (s).
    dead_time_samples : int
    methods : iterable of str
        Discretizations to check (ZOH is skipped for an unfiltered derivative).
    """
    import pandas as pd

    rows = []
    for method in methods:
        if method == "zoh" and not pid.is_proper:
            continue
        Cz = pid.discretize(sample_time, method)
        for name, plant in plants.items():
            poles = discrete_loop_poles(plant, Cz, dead_time_samples)
            rows.append({"controller": pid.name, "discretization": method, "plant": name,
                         "no dead time": loop_stability(plant, Cz, 0),
                         f"{dead_time_samples} samples of dead time": loop_stability(plant, Cz, dead_time_samples),
                         "largest |z|": round(float(np.abs(poles[0])), 6)})
    return pd.DataFrame(rows)


def simulate_tap(plant: ct.LTI, controller: DiscretePID, duration: float, kick_time: float,
                 rate_state: int = 1, measured: np.ndarray | None = None, **options):
    """A tap on the pendulum: a unit jump of its angular velocity at ``kick_time`` (s).

    The response is linear in the tap's strength, so when a ``measured``
    angle is given the strength (rad/s) is its least-squares scale.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous plant whose state ``rate_state`` is the pendulum's angular velocity.
    controller : DiscretePID
    duration, kick_time : float
        s.
    measured : array_like, optional
        Recorded angle at the same samples (rad).
    **options
        Passed to :func:`simulate_sampled_loop` (e.g. ``dead_time_samples``).

    Returns
    -------
    strength : float
        Fitted tap strength (rad/s), or 1 without ``measured``.
    response : control.TimeResponseData
        The response to a unit tap.
    """
    sys = ct.ss(plant)
    kick = np.zeros(sys.nstates)
    kick[rate_state] = 1.0
    response = simulate_sampled_loop(sys, controller, duration, kick_time=kick_time, kick_state=kick, **options)
    if measured is None:
        return 1.0, response
    return best_scale(measured, response.outputs[0][: len(measured)]), response
