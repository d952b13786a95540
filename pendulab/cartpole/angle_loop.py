"""The thesis' disturbance-rejection experiment: the angle loop hit by a force pulse.

The regulator of §3.1 keeps the pole upright (reference 0): a controller acts
on the error ``e = 0 - theta`` and pushes the cart with ``F = C(s) e``. At
``t = 0`` a pulse of 1000 N lasting 1 ms (an impulse of 1 N·s, the Simulink
pulse of §8) is added to the control force. The response is simulated on the
linear model (exactly, at the samples: the pulse is the difference of two
step responses from :func:`control.forced_response`) or on the nonlinear
``nlsys`` (:func:`scipy.integrate.solve_ivp`, LSODA, the pulse integrated as its
own phase), and summarized by the numbers the chapter and the command line print.

Angle-only control leaves the cart free: after the pulse the angle settles
but the cart keeps a constant velocity (the thesis' Fig. 31).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import control as ct
import numpy as np
from scipy.integrate import solve_ivp

from ..controllers import PID
from .feedback_law import (
    FeedbackLaw,
    TransferFunctionController,
    as_feedback_law,
    closed_loop_poles,
    closed_loop_system,
)
from .model import THESIS_PARAMETERS, CartPoleParameters, cartpole_system

__all__ = [
    "PULSE_FORCE",
    "PULSE_WIDTH",
    "T_FINAL",
    "TIME_STEP",
    "SETTLING_BAND",
    "angle_pid",
    "simulate_pulse",
    "DisturbanceRejection",
    "disturbance_rejection",
    "summarize_pulse",
    "run_parameters",
    "angle_loop_summary",
]

#: The disturbance: 1000 N ...
PULSE_FORCE = 1000.0
#: ... for 1 ms (s): an impulse of 1 N·s.
PULSE_WIDTH = 1e-3
#: Default simulated time (s).
T_FINAL = 5.0
#: Default sample spacing of the response (s).
TIME_STEP = 1e-3
#: The settling band, a fraction of the largest ``|theta|``.
SETTLING_BAND = 0.02

_OUTPUTS = ["x", "x_dot", "theta", "theta_dot", "F", "d"]


def _finite(value, name: str) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def angle_pid(kp: float, ki: float, kd: float, filter_frequency: float | None = None) -> PID:
    """The PID of the angle loop, from its gains and the derivative filter's ``N``.

    ``C(s) = kp + ki/s + kd N s/(s + N)``: ``N`` (rad/s) is the filter's cut-off
    frequency (the thesis' Fig. 41), the inverse of
    :attr:`pendulab.controllers.PID.derivative_filter`.

    Parameters
    ----------
    kp : float
        Proportional gain (N/rad).
    ki : float
        Integral gain (N/(rad·s)).
    kd : float
        Derivative gain (N·s/rad).
    filter_frequency : float, optional
        ``N`` (rad/s), positive; ``None`` for an ideal derivative.

    Returns
    -------
    PID
        The controller, acting on the error ``e = -theta`` (rad) and giving the force (N).

    Raises
    ------
    ValueError
        If a gain is not finite, or ``N`` is not a positive finite number.
    """
    kp, ki, kd = _finite(kp, "kp"), _finite(ki, "ki"), _finite(kd, "kd")
    Tf = 0.0
    if filter_frequency is not None:
        N = _finite(filter_frequency, "the filter N")
        if N <= 0:
            raise ValueError(
                f"the filter N must be positive (rad/s), got {N:g}; "
                "leave it out for an ideal derivative"
            )
        Tf = 1.0 / N
    return PID(kp, ki, kd, derivative_filter=Tf)


def _grid(t_final: float, time_step: float, pulse_width: float) -> tuple[np.ndarray, int]:
    """Sample times, with the end of the pulse on a sample; and the pulse's length in samples."""
    t_final = _finite(t_final, "t_final")
    time_step = _finite(time_step, "time_step")
    if t_final <= 0:
        raise ValueError(f"t_final must be positive (s), got {t_final:g}")
    if time_step <= 0:
        raise ValueError(f"time_step must be positive (s), got {time_step:g}")
    if pulse_width > 0:
        if time_step > pulse_width * (1 + 1e-9):
            raise ValueError(
                f"time_step must not exceed the pulse width ({pulse_width:g} s), got {time_step:g}"
            )
        width_samples = math.ceil(pulse_width / time_step - 1e-9)
        step = pulse_width / width_samples
    else:
        width_samples, step = 0, time_step
    n = int(math.floor(t_final / step + 1e-9))
    if n < 2:
        raise ValueError(f"t_final ({t_final:g} s) must span at least two time steps")
    return np.arange(n + 1) * step, width_samples


def _response(t, states, law: FeedbackLaw, disturbance, title: str) -> ct.TimeResponseData:
    plant, controller = states[:4], states[4:]
    force = law.force(plant, controller)
    outputs = np.vstack([plant, force, disturbance])
    return ct.TimeResponseData(
        t,
        outputs,
        states,
        disturbance[np.newaxis, :],
        output_labels=_OUTPUTS,
        state_labels=["x", "x_dot", "theta", "theta_dot"] + [f"xc{i}" for i in range(law.nstates)],
        input_labels=["d"],
        title=title,
        sysname=f"cartpole + {law.name}",
        issiso=False,
    )


def _linear(law, params, t, width_samples, pulse_force, x0) -> np.ndarray:
    sys = closed_loop_system(law, params)
    n = len(t)
    X0 = np.concatenate([x0, np.zeros(law.nstates)])
    states = np.zeros((sys.nstates, n))
    if np.any(X0):
        states = np.asarray(ct.initial_response(sys, T=t, X0=X0).states, float)
    if pulse_force and width_samples:
        # A pulse is a step minus the same step delayed by its width (both exact at the samples).
        step = np.asarray(ct.forced_response(sys, T=t, U=np.ones(n)).states, float)
        delayed = np.zeros_like(step)
        delayed[:, width_samples:] = step[:, : n - width_samples]
        states = states + pulse_force * (step - delayed)
    return states


def _nonlinear(law, params, t, width_samples, pulse_force, x0, fall_angle, force_limit, rtol):
    plant = cartpole_system(params, force_limit=force_limit)
    dynamics = plant.dynamics
    Ac, Bc, Cc, Dc = law.A, law.B, law.C, law.D
    nc = law.nstates

    def rhs(time, z, d):
        x, xc = z[:4], z[4:]
        force = float(Dc[0] @ x + (Cc[0] @ xc if nc else 0.0)) + d
        dx = dynamics(time, x, np.array([force]))
        return np.concatenate([dx, Ac @ xc + Bc @ x]) if nc else dx

    def fell(time, z, d):
        return abs(z[2]) - fall_angle

    fell.terminal = True
    z = np.concatenate([x0, np.zeros(nc)])
    phases = [(0, width_samples, pulse_force), (width_samples, len(t) - 1, 0.0)]
    if not (pulse_force and width_samples):
        phases = [(0, len(t) - 1, 0.0)]
    pieces, status = [z[:, np.newaxis]], "completed"
    for start, stop, d in phases:
        if stop <= start:
            continue
        solution = solve_ivp(
            rhs,
            (t[start], t[stop]),
            z,
            method="LSODA",  # stiff for large gains or a fast derivative filter
            t_eval=t[start + 1 : stop + 1],
            args=(d,),
            rtol=rtol,
            atol=rtol * 1e-2,
            events=fell if fall_angle is not None else None,
        )
        pieces.append(solution.y)
        if solution.status == -1:  # the integration failed: the run diverged
            status = "diverged"
            break
        if solution.status == 1:  # the pole fell
            status = "fallen"
            break
        z = solution.y[:, -1]
    return np.hstack(pieces), status


def simulate_pulse(
    controller: FeedbackLaw | TransferFunctionController | ct.TransferFunction,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    nonlinear: bool = False,
    t_final: float = T_FINAL,
    time_step: float = TIME_STEP,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
    initial_angle: float = 0.0,
    fall_angle: float | None = None,
    force_limit: float | None = None,
) -> ct.TimeResponseData:
    """The cart-pole's response to a force pulse added to the control force.

    Parameters
    ----------
    controller : FeedbackLaw, TransferFunctionController or control.TransferFunction
        A law (see :mod:`~pendulab.cartpole.feedback_law`), or an angle
        controller ``C(s)`` on ``e = -theta`` (e.g. a
        :class:`~pendulab.controllers.PID` from :func:`angle_pid`).
    params : CartPoleParameters
        The cart-pole's parameters.
    nonlinear : bool, default False
        Simulate the nonlinear ``nlsys`` instead of the linear model.
    t_final : float, default 5
        Simulated time (s).
    time_step : float, default 0.001
        Spacing of the samples (s), at most ``pulse_width``; it is shortened
        so that the pulse lasts a whole number of samples.
    pulse_force : float, default 1000
        Height of the pulse (N); 0 for none.
    pulse_width : float, default 0.001
        Its duration (s).
    initial_angle : float, default 0
        ``theta(0)`` (rad); the controller starts with zero state.
    fall_angle : float, optional
        Nonlinear only: stop when ``|theta|`` reaches it (rad); the response
        then ends there.
    force_limit : float, optional
        Nonlinear only: the actuator saturates the force (control plus
        disturbance) at ``±force_limit`` (N); ``F`` is the commanded force.

    Returns
    -------
    control.TimeResponseData
        Outputs ``x``, ``x_dot``, ``theta``, ``theta_dot``, the control force
        ``F`` (without the disturbance) and the disturbance ``d`` (m, m/s,
        rad, rad/s, N, N); input ``d``; the plant's and controller's states.

    Raises
    ------
    ValueError
        If ``t_final`` or ``time_step`` is not positive and finite, or the
        time step exceeds the pulse.
    """
    return _simulate(
        as_feedback_law(controller),
        params,
        nonlinear,
        t_final,
        time_step,
        pulse_force,
        pulse_width,
        initial_angle,
        fall_angle,
        force_limit,
    )[0]


def _simulate(
    law: FeedbackLaw,
    params: CartPoleParameters,
    nonlinear: bool,
    t_final: float,
    time_step: float,
    pulse_force: float,
    pulse_width: float,
    initial_angle: float = 0.0,
    fall_angle: float | None = None,
    force_limit: float | None = None,
    rtol: float = 1e-8,
) -> tuple[ct.TimeResponseData, str]:
    """The response and how the run ended: ``"completed"``, ``"fallen"`` or ``"diverged"``."""
    pulse_force = _finite(pulse_force, "pulse_force")
    pulse_width = _finite(pulse_width, "pulse_width")
    if pulse_width < 0:
        raise ValueError(f"pulse_width must be >= 0 (s), got {pulse_width:g}")
    t, width_samples = _grid(t_final, time_step, pulse_width if pulse_force else 0.0)
    x0 = np.array([0.0, 0.0, _finite(initial_angle, "initial_angle"), 0.0])
    status = "completed"
    if nonlinear:
        if fall_angle is not None and not _finite(fall_angle, "fall_angle") > 0:
            raise ValueError(f"fall_angle must be positive (rad), got {fall_angle:g}")
        states, status = _nonlinear(
            law, params, t, width_samples, pulse_force, x0, fall_angle, force_limit, rtol
        )
        title = "nonlinear cart-pole"
    else:
        if force_limit is not None:
            raise ValueError("a force limit needs the nonlinear plant (nonlinear=True)")
        with np.errstate(over="ignore", invalid="ignore"):
            states = _linear(law, params, t, width_samples, pulse_force, x0)
        title = "linear cart-pole"
    # An exploding loop overflows: keep the samples up to the last finite one.
    finite = np.all(np.isfinite(states), axis=0)
    if not finite.all():
        states, status = states[:, : int(np.argmin(finite))], "diverged"
    t = t[: states.shape[1]]
    if status != "completed":
        title += f", {status} at t = {t[-1]:.3f} s"
    disturbance = np.where(np.arange(len(t)) < width_samples, pulse_force, 0.0)
    return _response(t, states, law, disturbance, title), status


def _refined_peak(t: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """The largest sample, refined by the parabola through it and its neighbours."""
    i = int(np.argmax(y))
    if 0 < i < len(y) - 1:
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        curvature = y0 - 2 * y1 + y2
        if curvature < 0:
            shift = 0.5 * (y0 - y2) / curvature
            if abs(shift) <= 1:
                dt = t[i + 1] - t[i]
                return float(y1 - 0.25 * (y0 - y2) * shift), float(t[i] + shift * dt)
    return float(y[i]), float(t[i])


def _settling_time(t: np.ndarray, theta: np.ndarray, largest: float) -> float | None:
    """Last time ``|theta|`` exceeds the band, interpolated; ``None`` if outside at the end."""
    magnitude = np.abs(theta)
    threshold = SETTLING_BAND * largest
    outside = np.flatnonzero(magnitude > threshold)
    if len(outside) == 0:
        return 0.0
    i = int(outside[-1])
    if i == len(t) - 1:
        return None
    fraction = (magnitude[i] - threshold) / (magnitude[i] - magnitude[i + 1])
    return float(t[i] + fraction * (t[i + 1] - t[i]))


def _drift(t: np.ndarray, x: np.ndarray, window: float = 1.0) -> float:
    """Mean velocity over the last ``window`` seconds (at most half the run), m/s."""
    if len(t) < 2:
        return float("nan")  # a run cut at its first sample has no drift
    span = min(window, 0.5 * (t[-1] - t[0]))
    start = min(int(np.searchsorted(t, t[-1] - span)), len(t) - 2)
    return float((x[-1] - x[start]) / (t[-1] - t[start]))


@dataclass(frozen=True)
class DisturbanceRejection:
    """How a controller rejects the force pulse: the numbers the chapter and the CLI print.

    Attributes
    ----------
    controller : str
        The controller's label.
    closed_loop_poles : numpy.ndarray
        Poles of the loop (rad/s): for an angle controller those of the
        disturbance-to-angle transfer function after the pole-zero pair at
        the origin cancels; for a full-state feedback those of ``A - B K``.
        For the nonlinear plant, those of its linearization.
    stable : bool
        Whether every pole has a negative real part.
    peak : float
        The largest ``theta`` (rad).
    t_peak : float
        When it occurs (s).
    undershoot : float
        The largest excursion of the opposite sign, as a positive number (rad).
    settling_time : float or None
        The last time ``|theta|`` exceeds 2 % of its largest value (s);
        ``None`` if it is still outside the band at the end, or the loop is
        unstable (it would leave the band later), or the run stopped early.
    peak_force : float
        The largest ``|F|`` of the controller, without the disturbance (N).
    cart_velocity : float
        The cart's velocity at the end (m/s).
    cart_drift : float
        The cart's mean velocity over the last second (m/s): its drift, which
        an oscillation of the cart does not hide as it does the final velocity.
    cart_excursion : float
        The largest ``|x|`` (m).
    gravity : float
        ``g`` of the model (m/s²).
    nonlinear : bool
        Whether the nonlinear plant was simulated.
    fallen : bool
        Whether the simulation stopped because the pole fell (nonlinear only).
    diverged : bool
        Whether the response grew beyond floating point (or the integrator
        failed) and was cut at the last finite sample.
    impulse : float
        The disturbance's impulse (N·s).
    time_step : float
        Spacing of the samples (s).
    response : control.TimeResponseData
        The simulated signals (see :func:`simulate_pulse`), for plotting.
    """

    controller: str
    closed_loop_poles: np.ndarray
    stable: bool
    peak: float
    t_peak: float
    undershoot: float
    settling_time: float | None
    peak_force: float
    cart_velocity: float
    cart_drift: float
    cart_excursion: float
    gravity: float
    nonlinear: bool
    fallen: bool
    diverged: bool
    impulse: float
    time_step: float
    response: ct.TimeResponseData = field(repr=False, compare=False)

    @property
    def t_final(self) -> float:
        """The last simulated time (s)."""
        return float(self.response.time[-1])

    def to_dict(self) -> dict:
        """Plain numbers for JSON output; a number that is not finite becomes ``None``.

        Returns
        -------
        dict
            ``controller``; ``closed_loop_poles`` as ``[re, im]`` pairs (rad/s);
            ``stable``; ``peak`` (rad), ``t_peak`` (s), ``undershoot`` (rad),
            ``settling_time`` (s or None), ``peak_force`` (N), ``cart_velocity``
            (m/s), ``cart_drift`` (m/s), ``cart_excursion`` (m), ``gravity``
            (m/s²), ``nonlinear``,
            ``fallen``, ``diverged``, ``impulse`` (N·s), ``t_final`` and
            ``time_step`` (s).
        """

        def number(value):
            if value is None:
                return None
            value = float(value)
            return value if math.isfinite(value) else None

        return {
            "controller": self.controller,
            "closed_loop_poles": [
                [float(p.real), float(p.imag)] for p in np.asarray(self.closed_loop_poles)
            ],
            "stable": bool(self.stable),
            "peak": number(self.peak),
            "t_peak": number(self.t_peak),
            "undershoot": number(self.undershoot),
            "settling_time": number(self.settling_time),
            "peak_force": number(self.peak_force),
            "cart_velocity": number(self.cart_velocity),
            "cart_drift": number(self.cart_drift),
            "cart_excursion": number(self.cart_excursion),
            "gravity": float(self.gravity),
            "nonlinear": bool(self.nonlinear),
            "fallen": bool(self.fallen),
            "diverged": bool(self.diverged),
            "impulse": float(self.impulse),
            "t_final": self.t_final,
            "time_step": float(self.time_step),
        }


def disturbance_rejection(
    controller: FeedbackLaw | TransferFunctionController | ct.TransferFunction,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    nonlinear: bool = False,
    t_final: float = T_FINAL,
    time_step: float = TIME_STEP,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
) -> DisturbanceRejection:
    """Simulate the pulse (:func:`simulate_pulse`) and summarize the response.

    Parameters
    ----------
    controller : FeedbackLaw, TransferFunctionController or control.TransferFunction
        The controller, as :func:`simulate_pulse` takes it.
    params : CartPoleParameters
        The cart-pole's parameters.
    nonlinear : bool, default False
        Simulate the nonlinear plant.
    t_final : float, default 5
        Simulated time (s).
    time_step : float, default 0.001
        Sample spacing (s).
    pulse_force : float, default 1000
        Height of the pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).

    Returns
    -------
    DisturbanceRejection
        The poles, the peak, the settling time, the peak force, the cart's
        final velocity and the response.
    """
    law = as_feedback_law(controller)
    response, status = _simulate(
        law, params, nonlinear, t_final, time_step, pulse_force, pulse_width
    )
    poles = closed_loop_poles(law, params)
    return summarize_pulse(
        response,
        status,
        controller=law.name,
        poles=poles,
        stable=bool(np.all(poles.real < 0)),
        gravity=params.gravity,
        nonlinear=nonlinear,
        impulse=pulse_force * pulse_width,
    )


def summarize_pulse(
    response: ct.TimeResponseData,
    status: str,
    *,
    controller: str,
    poles,
    stable: bool,
    gravity: float,
    nonlinear: bool,
    impulse: float,
) -> DisturbanceRejection:
    """The numbers of a pulse response (outputs ``x, x_dot, theta, theta_dot, F, d``).

    Parameters
    ----------
    response : control.TimeResponseData
        The simulated signals, in the layout of :func:`simulate_pulse`.
    status : str
        ``"completed"``, ``"fallen"`` or ``"diverged"``.
    controller : str
        The controller's label.
    poles : array_like
        Closed-loop poles (rad/s); empty when the loop has none (fractional).
    stable : bool
        The loop's stability verdict.
    gravity : float
        ``g`` (m/s²).
    nonlinear : bool
        Whether the nonlinear plant was simulated.
    impulse : float
        The disturbance's impulse (N·s).

    Returns
    -------
    DisturbanceRejection
        Peak, undershoot, settling time (None unless stable and completed),
        peak force and the cart's velocity, drift and excursion.
    """
    t = response.time
    signals = dict(zip(_OUTPUTS, np.asarray(response.outputs, float), strict=True))
    theta = signals["theta"]
    peak, t_peak = _refined_peak(t, theta)
    low, _ = _refined_peak(t, -theta)
    undershoot = max(0.0, low)
    settling = None
    if stable and status == "completed":
        settling = _settling_time(t, theta, max(abs(peak), undershoot, float(np.abs(theta).max())))
    return DisturbanceRejection(
        controller=controller,
        closed_loop_poles=np.asarray(poles, complex),
        stable=bool(stable),
        peak=peak,
        t_peak=t_peak,
        undershoot=undershoot,
        settling_time=settling,
        peak_force=float(np.max(np.abs(signals["F"]))),
        cart_velocity=float(signals["x_dot"][-1]),
        cart_drift=_drift(t, signals["x"]),
        cart_excursion=float(np.max(np.abs(signals["x"]))),
        gravity=gravity,
        nonlinear=nonlinear,
        fallen=status == "fallen",
        diverged=status == "diverged",
        impulse=impulse,
        time_step=float(t[1] - t[0]),
        response=response,
    )


def run_parameters(
    gravity: float = THESIS_PARAMETERS.gravity,
    t_final: float = T_FINAL,
    time_step: float = TIME_STEP,
) -> CartPoleParameters:
    """Check a run's settings before simulating; the thesis' parameters with this ``g``.

    Parameters
    ----------
    gravity : float, default 9.81
        ``g`` (m/s²), positive and finite.
    t_final : float, default 5
        Simulated time (s), positive and finite.
    time_step : float, default 0.001
        Sample spacing (s), positive, at most the 1 ms pulse.

    Returns
    -------
    CartPoleParameters
        :data:`~pendulab.cartpole.model.THESIS_PARAMETERS` with ``gravity``.

    Raises
    ------
    ValueError
        If a setting is not finite or out of range; the message names it.
    """
    gravity = _finite(gravity, "gravity")
    if gravity <= 0:
        raise ValueError(f"gravity must be positive (m/s²), got {gravity:g}")
    _grid(t_final, time_step, PULSE_WIDTH)
    return dataclasses.replace(THESIS_PARAMETERS, gravity=gravity)


def angle_loop_summary(
    controller: TransferFunctionController | ct.TransferFunction,
    *,
    gravity: float = THESIS_PARAMETERS.gravity,
    nonlinear: bool = False,
    t_final: float = T_FINAL,
    time_step: float = TIME_STEP,
) -> dict:
    """The ``cartpole`` command: the angle loop with the thesis' parameters, as a plain dict.

    Parameters
    ----------
    controller : TransferFunctionController or control.TransferFunction
        The angle controller, e.g. from :func:`angle_pid`.
    gravity : float, default 9.81
        ``g`` (m/s²), positive.
    nonlinear : bool, default False
        Simulate the nonlinear plant (the poles are then its linearization's).
    t_final : float, default 5
        Simulated time (s), positive.
    time_step : float, default 0.001
        Sample spacing (s), positive, at most the 1 ms pulse.

    Returns
    -------
    dict
        :meth:`DisturbanceRejection.to_dict` of the run.

    Raises
    ------
    ValueError
        If ``gravity``, ``t_final`` or ``time_step`` is not a positive finite number.
    """
    params = run_parameters(gravity, t_final, time_step)
    result = disturbance_rejection(
        controller, params, nonlinear=nonlinear, t_final=t_final, time_step=time_step
    )
    return result.to_dict()
