"""A continuous plant under a sampled controller: what the rig runs.

Every ``Ts`` the angle is measured (with noise, or through an IMU's
complementary filter, :class:`pendulab.sensors.Imu`), the controller's
difference equations compute a command, the command waits an exact whole
number of samples of dead time, and a zero-order hold applies it to the plant,
whose state advances by the plant's exact ZOH discretization. Nothing is
approximated by Padé. Without dead time, saturation and noise, the result
equals :func:`control.forced_response` of the discrete closed loop (see
:func:`pendulab.simulation.loop_analysis.discrete_loop`); the tests check that.
"""

from __future__ import annotations

import control as ct
import numpy as np

from ..controllers import DiscreteController
from ..metrics import best_scale
from ..sensors import Imu

__all__ = ["simulate_sampled_loop", "simulate_tap"]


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
    controller: DiscreteController,
    duration: float,
    *,
    reference=None,
    dead_time_samples: int = 0,
    initial_state=None,
    kick_time: float | None = None,
    kick_state=None,
    measurement_noise: float = 0.0,
    imu: Imu | None = None,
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
    controller : DiscreteController
        Any object with ``sample_time``, ``reset()`` and ``update(error)``,
        e.g. :meth:`pendulab.controllers.PID.implementation`; its sample time
        is the loop's.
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
    imu : Imu, optional
        Measure the angle through this IMU instead; the controller does not
        run while it calibrates (the command is 0).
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
    x = (
        np.zeros(sys.nstates)
        if initial_state is None
        else np.asarray(initial_state, dtype=float).copy()
    )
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
    stream = imu.stream(Ts, rng) if imu is not None else None
    states = np.empty((sys.nstates, n))
    theta = np.empty(n)
    measured = np.empty(n)
    command = np.empty(n)
    for k in range(n):
        if kick_index is not None and k == kick_index:
            x = x + kick
        states[:, k] = x
        theta[k] = C @ x
        if stream is None:
            noise = rng.normal(0.0, measurement_noise) if measurement_noise else 0.0
            measured[k] = theta[k] + noise
            calibrating = False
        else:
            calibrating = stream.calibrating
            measured[k] = stream.update(theta[k], C @ (A @ x + B * applied))
        if calibrating:
            computed = 0.0  # the rig's start-up routine: no control while the IMU calibrates
        else:
            error = r[k] - measured[k] if feedback else r[k]
            computed = controller.update(error)
        pending.append(computed)
        applied = pending.pop(0)
        command[k] = applied
        x = Ad @ x + Bd * applied
    return ct.TimeResponseData(
        t,
        np.vstack([theta, measured]),
        states,
        np.vstack([command, r]),
        output_labels=["theta", "theta_measured"],
        input_labels=["u", "reference"],
        state_labels=list(sys.state_labels),
        title="sampled loop",
        sysname="sampled loop",
    )


def simulate_tap(
    plant: ct.LTI,
    controller: DiscreteController,
    duration: float,
    kick_time: float,
    rate_state: int = 1,
    measured: np.ndarray | None = None,
    **options,
):
    """A tap on the pendulum: a unit jump of its angular velocity at ``kick_time`` (s).

    The response is linear in the tap's strength, so when a ``measured``
    angle is given the strength (rad/s) is its least-squares scale.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous plant whose state ``rate_state`` is the pendulum's angular velocity.
    controller : DiscreteController
        The sampled controller, e.g. a :class:`~pendulab.controllers.DiscretePID`;
        it is reset first.
    duration, kick_time : float
        Length of the simulation and time of the tap (s).
    rate_state : int, default 1
        Index of the pendulum's angular velocity (rad/s) in the plant's state.
    measured : array_like, optional
        Recorded angle at the same samples (rad).
    **options
        Passed to :func:`simulate_sampled_loop` (e.g. ``dead_time_samples``).

    Returns
    -------
    strength : float
        Fitted tap strength (rad/s), or 1 without ``measured``.
    response : control.TimeResponseData
        The response to a unit tap (1 rad/s), as :func:`simulate_sampled_loop`
        returns it (angles in rad).
    """
    sys = ct.ss(plant)
    kick = np.zeros(sys.nstates)
    kick[rate_state] = 1.0
    response = simulate_sampled_loop(
        sys, controller, duration, kick_time=kick_time, kick_state=kick, **options
    )
    if measured is None:
        return 1.0, response
    return best_scale(measured, response.outputs[0][: len(measured)]), response
