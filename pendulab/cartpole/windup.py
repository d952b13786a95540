"""Integrator windup and clamping (thesis §3.4, Fig. 38), and the derivative filter against noise.

**Windup.** The thesis' scenario: the pole is held at an angle while the
controller runs, so the integrator sees a constant error and keeps growing;
with a saturated actuator, the force it asks for on release is more than the
cart can give and the integral has to unwind through a large error of the
opposite sign. Clamping stops integrating while the command is saturated and
the error would push it further (the two checks of Fig. 38). Here the whole
rig is held still for ``hold_time`` (the integrator's growth is then exact:
``ki e t``), then released onto the nonlinear plant with the actuator
saturated at :attr:`~pendulab.controllers.PID.output_limit`.

**Noise.** An ideal derivative amplifies measurement noise without bound; the
filter ``kd N s/(s + N)`` caps its gain at ``kd N``. The loop is simulated as
the rig would run it (:func:`pendulab.simulation.simulate_sampled_loop`: the
discrete PID, backward difference, on the linear plant) with seeded white
noise on the measured angle, with and without the filter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import control as ct
import numpy as np
from scipy.integrate import solve_ivp

from ..controllers import PID
from ..metrics import rms
from ..simulation import simulate_sampled_loop
from .model import THESIS_PARAMETERS, CartPoleParameters, cartpole_system, linear_state_space

__all__ = ["WindupResponse", "held_pendulum_release", "NoiseResponse", "measurement_noise_force"]

_SIGNALS = ["x", "x_dot", "theta", "theta_dot", "command", "force", "integral"]


@dataclass(frozen=True)
class WindupResponse:
    """The pole held, then released under a saturated PID.

    Attributes
    ----------
    anti_windup : bool
        Whether the integrator was clamped.
    integral_at_release : float
        The integral term ``ki * integral(e)`` when the pole is released (N).
    largest_integral : float
        The largest ``|ki * integral(e)|`` over the run (N).
    largest_angle : float
        The largest ``|theta|`` after the release (rad).
    opposite_angle : float
        The largest excursion past upright, opposite to the hold angle (rad, positive).
    fallen : bool
        Whether ``|theta|`` reached pi/2 (the simulation then stops).
    recovered : bool
        Whether the pole ended within 2 % of the hold angle of upright.
    saturated_time : float
        Time spent with the command beyond the limit after the release (s).
    response : control.TimeResponseData
        Outputs ``x``, ``x_dot``, ``theta``, ``theta_dot`` (m, m/s, rad, rad/s),
        the unsaturated ``command``, the applied ``force`` and the ``integral``
        term (N).
    """

    anti_windup: bool
    integral_at_release: float
    largest_integral: float
    largest_angle: float
    opposite_angle: float
    fallen: bool
    recovered: bool
    saturated_time: float
    response: ct.TimeResponseData = field(repr=False, compare=False)

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            Every attribute but the response (N, rad, s and booleans).
        """
        return {
            "anti_windup": self.anti_windup,
            "integral_at_release": self.integral_at_release,
            "largest_integral": self.largest_integral,
            "largest_angle": self.largest_angle,
            "opposite_angle": self.opposite_angle,
            "fallen": self.fallen,
            "recovered": self.recovered,
            "saturated_time": self.saturated_time,
        }


def _check_pid(pid: PID) -> float:
    if not isinstance(pid, PID):
        raise ValueError(f"the controller must be a pendulab.controllers.PID, got {pid!r}")
    if pid.output_limit is None:
        raise ValueError("the windup experiment needs a saturated actuator: set output_limit (N)")
    return float(pid.output_limit)


def _clamped(command: float, increment: float, limit: float) -> bool:
    """Fig. 38's two checks: saturated, and the error pushes the same way as the command."""
    return abs(command) > limit and np.sign(command) == np.sign(increment)


def held_pendulum_release(
    pid: PID,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    hold_angle: float = 0.2,
    hold_time: float = 1.0,
    t_final: float = 4.0,
    anti_windup: bool = True,
    time_step: float = 1e-3,
) -> WindupResponse:
    """Hold the pole at ``hold_angle`` for ``hold_time``, then release it.

    The controller acts on ``e = -theta`` from ``t = 0``, starting with an
    empty integrator and (with a filter) a derivative at rest; the cart and
    pole stay still until ``hold_time``. The actuator saturates at
    ``±pid.output_limit``.

    Parameters
    ----------
    pid : PID
        Gains (N/rad, N/(rad·s), N·s/rad), optional derivative filter
        ``Tf`` (s), and the actuator limit ``output_limit`` (N), required.
    params : CartPoleParameters
        The cart-pole's parameters.
    hold_angle : float, default 0.2
        The angle the pole is held at (rad), below pi/2 in magnitude.
    hold_time : float, default 1
        How long it is held (s), >= 0.
    t_final : float, default 4
        End of the simulation (s), after ``hold_time``.
    anti_windup : bool, default True
        Clamp the integrator.
    time_step : float, default 0.001
        Spacing of the samples (s).

    Returns
    -------
    WindupResponse
        The integral term, the angles reached and the response.

    Raises
    ------
    ValueError
        If the PID has no output limit, or a time or angle is out of range.
    """
    limit = _check_pid(pid)
    hold_angle, hold_time = float(hold_angle), float(hold_time)
    t_final, time_step = float(t_final), float(time_step)
    if not (math.isfinite(hold_angle) and 0 < abs(hold_angle) < math.pi / 2):
        raise ValueError(f"hold_angle must be non-zero and below pi/2 rad, got {hold_angle}")
    if not (math.isfinite(hold_time) and hold_time >= 0):
        raise ValueError(f"hold_time must be >= 0 s, got {hold_time}")
    if not (math.isfinite(time_step) and time_step > 0):
        raise ValueError(f"time_step must be positive (s), got {time_step}")
    if not (math.isfinite(t_final) and t_final > hold_time + time_step):
        raise ValueError(f"t_final must come after the hold ({hold_time:g} s), got {t_final}")
    kp, ki, kd, Tf = pid.kp, pid.ki, pid.kd, pid.derivative_filter
    t = np.arange(int(math.floor(t_final / time_step + 1e-9)) + 1) * time_step
    held = t <= hold_time
    error = -hold_angle

    # Hold: theta, theta_dot constant, so the derivative is at rest and z' = e exactly,
    # until clamping freezes it when kp e + ki z reaches the limit.
    z = error * t[held]
    if anti_windup and ki and abs(kp * error) < limit:
        z_stop = (math.copysign(limit, error * ki) - kp * error) / ki
        z = np.where(np.abs(z) > abs(z_stop), z_stop, z)
    elif anti_windup and ki:
        z = np.zeros_like(z)  # saturated from the start: the integrator never moves
    plant = cartpole_system(params, force_limit=limit)
    dynamics = plant.dynamics

    def controller(x, z, filtered):
        e = -x[2]
        derivative = -kd * x[3] if Tf == 0 else (kd / Tf) * (e - filtered)
        return e, kp * e + ki * z + derivative

    def rhs(time, state):
        x, z, filtered = state[:4], state[4], state[5]
        e, command = controller(x, z, filtered)
        dz = 0.0 if anti_windup and _clamped(command, ki * e, limit) else e
        dfiltered = (e - filtered) / Tf if Tf else 0.0
        return np.concatenate([dynamics(time, x, np.array([command])), [dz, dfiltered]])

    def fell(time, state):
        return abs(state[2]) - math.pi / 2

    fell.terminal = True
    start = np.array([0.0, 0.0, hold_angle, 0.0, z[-1], error])
    after = t[~held]
    solution = solve_ivp(
        rhs,
        (t[held][-1], t[-1]),
        start,
        method="RK45",
        t_eval=after,
        rtol=1e-8,
        atol=1e-10,
        events=fell,
    )
    if solution.status == -1:
        raise RuntimeError(f"the nonlinear simulation failed: {solution.message}")
    n_after = solution.y.shape[1]
    hold_states = np.tile(start[:4, np.newaxis], (1, int(held.sum())))
    plant_states = np.hstack([hold_states, solution.y[:4]])
    integrals = np.concatenate([z, solution.y[4]])
    filtered = np.concatenate([np.full(int(held.sum()), error), solution.y[5]])
    t = t[: plant_states.shape[1]]
    commands = np.array(
        [
            controller(plant_states[:, k], integrals[k], filtered[k])[1]
            for k in range(plant_states.shape[1])
        ]
    )
    forces = np.clip(commands, -limit, limit)
    theta_after = solution.y[2]
    outputs = np.vstack([plant_states, commands, forces, ki * integrals])
    response = ct.TimeResponseData(
        t,
        outputs,
        output_labels=_SIGNALS,
        title=f"held pendulum, {'clamping' if anti_windup else 'no anti-windup'}",
        issiso=False,
    )
    sign = math.copysign(1.0, hold_angle)
    released = ~held[: len(t)]
    dt = time_step
    return WindupResponse(
        anti_windup=anti_windup,
        integral_at_release=float(ki * z[-1]),
        largest_integral=float(np.max(np.abs(ki * integrals))),
        largest_angle=float(np.max(np.abs(theta_after))) if n_after else abs(hold_angle),
        opposite_angle=float(max(0.0, -np.min(sign * theta_after))) if n_after else 0.0,
        fallen=solution.status == 1,
        recovered=bool(solution.status == 0 and abs(theta_after[-1]) <= 0.02 * abs(hold_angle)),
        saturated_time=float(np.sum(np.abs(commands[released]) > limit) * dt),
        response=response,
    )


@dataclass(frozen=True)
class NoiseResponse:
    """The regulated pole under measurement noise, and the force the noise costs.

    Attributes
    ----------
    filter_frequency : float or None
        The derivative filter's ``N`` (rad/s); ``None`` for an ideal derivative.
    noise : float
        Standard deviation of the white noise on the measured angle (rad).
    rms_force : float
        RMS of the controller's force (N).
    rms_angle : float
        RMS of the true angle (rad).
    response : control.TimeResponseData
        As :func:`pendulab.simulation.simulate_sampled_loop` returns it
        (``u`` is the force, N).
    """

    filter_frequency: float | None
    noise: float
    rms_force: float
    rms_angle: float
    response: ct.TimeResponseData = field(repr=False, compare=False)

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``filter_frequency`` (rad/s or None), ``noise`` (rad),
            ``rms_force`` (N) and ``rms_angle`` (rad).
        """
        return {
            "filter_frequency": self.filter_frequency,
            "noise": self.noise,
            "rms_force": self.rms_force,
            "rms_angle": self.rms_angle,
        }


def measurement_noise_force(
    pid: PID,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    noise: float = 1e-3,
    sample_time: float = 1e-3,
    duration: float = 5.0,
    seed: int = 0,
) -> NoiseResponse:
    """The upright pole regulated by the sampled PID while the angle sensor is noisy.

    Parameters
    ----------
    pid : PID
        The controller (gains in N/rad, N/(rad·s), N·s/rad; ``derivative_filter``
        ``Tf = 1/N`` in s, 0 for none). Its ``output_limit`` is applied.
    params : CartPoleParameters
        The cart-pole's parameters.
    noise : float, default 0.001
        Standard deviation of the white noise on the measured angle (rad), >= 0.
    sample_time : float, default 0.001
        The controller's sample time (s).
    duration : float, default 5
        Simulated time (s).
    seed : int, default 0
        Seed of the noise: the same seed gives the same noise samples, with or
        without the filter.

    Returns
    -------
    NoiseResponse
        The RMS force and angle, and the response.

    Raises
    ------
    ValueError
        If ``noise`` is negative or a time is not positive.
    """
    noise, sample_time, duration = float(noise), float(sample_time), float(duration)
    if not (math.isfinite(noise) and noise >= 0):
        raise ValueError(f"noise must be >= 0 rad, got {noise}")
    if not (math.isfinite(sample_time) and sample_time > 0):
        raise ValueError(f"sample_time must be positive (s), got {sample_time}")
    if not (math.isfinite(duration) and duration > sample_time):
        raise ValueError(f"duration must exceed the sample time, got {duration}")
    plant = linear_state_space(params)
    angle_plant = ct.ss(plant.A, plant.B, plant.C[1:2, :], plant.D[1:2, :])
    response = simulate_sampled_loop(
        angle_plant,
        pid.implementation(sample_time, "backward_diff"),
        duration,
        measurement_noise=noise,
        seed=seed,
    )
    Tf = pid.derivative_filter
    return NoiseResponse(
        filter_frequency=1.0 / Tf if Tf else None,
        noise=noise,
        rms_force=rms(response.inputs[0]),
        rms_angle=rms(response.outputs[0]),
        response=response,
    )
