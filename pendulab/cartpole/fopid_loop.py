"""The thesis' pulse experiment under a fractional PID, solved in the time domain directly.

The controller F = Kp e + Ki I^λ e + Kd D^μ e acts on e = 0 − θ. Since the
pole starts at rest, D^μ θ = I^{n−μ} θ^{(n)} with n = ⌈μ⌉: every fractional
term is a fractional *integral* of θ, θ̇ or θ̈, which the product
trapezoidal rule (:class:`~pendulab.fractional.fopid.ProductTrapezoid`)
evaluates exactly for piecewise-linear signals. The plant is advanced with
the force linear over each step (first-order hold):

* ``method="direct"``, linear plant: the exact FOH discretization, and the
  force at the new sample solved from one linear equation (the scheme is
  implicit, with no iteration): second order in h for integer orders
  (measured against python-control's continuous PID loop), about 1 + min
  order for fractional ones;
* ``method="direct"``, nonlinear plant: classical Runge–Kutta over the step
  with the same force, two corrector passes;
* ``method="exact"``, linear plant only: no time stepping at all, each
  output's transfer function from the disturbance inverted exactly
  (:func:`~pendulab.fractional.laplace_inversion.inverse_laplace`), the
  pulse as the difference of two step responses;
* ``method="discrete"``: the microcontroller's loop, the
  Grünwald–Letnikov :class:`~pendulab.fractional.fopid.DiscreteFOPID`
  (optionally with short memory and measurement noise) sampled every step,
  its force held constant (zero-order hold).

Neither builds a rational approximation: the Oustaloup route, for the
cross-check, is :func:`oustaloup_law`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.linalg import expm

from ..fractional.fopid import FOPID, L1Derivative, ProductTrapezoid
from ..fractional.oustaloup_realization import oustaloup_terms_ss
from ..fractional.transfer_function import FractionalTF
from ..metrics import integral_criteria, rise_time
from .angle_loop import (
    PULSE_FORCE,
    PULSE_WIDTH,
    T_FINAL,
    TIME_STEP,
    DisturbanceRejection,
    simulate_pulse,
    summarize_pulse,
)
from .feedback_law import FeedbackLaw
from .model import (
    THESIS_PARAMETERS,
    CartPoleParameters,
    cartpole_system,
    linear_state_space,
    pendulum_tf,
)

__all__ = [
    "METHODS",
    "simulate_fopid_pulse",
    "angle_loop_transfer_function",
    "FopidRejection",
    "fopid_rejection",
    "pulse_angle",
    "pulse_response",
    "cancel_origin",
    "oustaloup_law",
    "OUSTALOUP_BAND",
    "OUSTALOUP_ORDER",
]

#: The Oustaloup route's default band (rad/s) and order N: issue 10's cross-check.
OUSTALOUP_BAND = (1e-3, 1e3)
OUSTALOUP_ORDER = 5

#: The time-domain methods of :func:`simulate_fopid_pulse`.
METHODS = ("direct", "discrete", "exact")

_OUTPUTS = ["x", "x_dot", "theta", "theta_dot", "F", "d"]
_ORDER_DECIMALS = 12  # as in FractionalTF: orders equal to 12 decimals are one order
_THETA, _RATE = 2, 3


def _hold_matrices(A: np.ndarray, B: np.ndarray, h: float):
    """Φ, and the input matrices of u_k and u_{k+1} for a force linear over the step (FOH)."""
    n = A.shape[0]
    M = np.zeros((n + 2, n + 2))
    M[:n, :n], M[:n, n : n + 1], M[n, n + 1] = A * h, B * h, 1.0
    E = expm(M)
    phi, zoh, late = E[:n, :n], E[:n, n], E[:n, n + 1]
    return phi, zoh - late, late, zoh


def _grid(t_final: float, time_step: float) -> np.ndarray:
    for name, value in (("t_final", t_final), ("time_step", time_step)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a positive number of seconds, got {value!r}")
    n = int(math.floor(t_final / time_step + 1e-9))
    if n < 2:
        raise ValueError(f"t_final ({t_final:g} s) must span at least two time steps")
    return np.arange(n + 1) * time_step


def _pulse(t: np.ndarray, force: float, width: float) -> np.ndarray:
    """The disturbance held over each step: the pulse's average over [t_k, t_k + h)."""
    h = t[1] - t[0]
    start, end = t, t + h
    overlap = np.clip(np.minimum(end, width) - start, 0.0, None)
    return force * overlap / h


class _Terms:
    """The controller's operators: I^λ on θ, and on θ̇ the operator that makes D^μ θ."""

    def __init__(self, c: FOPID, h: float, samples: int):
        self.c = c
        self.integral = ProductTrapezoid(c.lam, h, samples)
        # D^μ θ (θ at rest at 0): θ itself (μ = 0), I^{1−μ} θ̇ (0 < μ ≤ 1), D^{μ−1} θ̇ (1 < μ < 2)
        if c.mu == 0:
            self.derivative, self.g_index = ProductTrapezoid(0.0, h, samples), _THETA
        elif c.mu <= 1:
            self.derivative, self.g_index = ProductTrapezoid(1.0 - c.mu, h, samples), _RATE
        else:
            self.derivative, self.g_index = L1Derivative(c.mu - 1.0, h, samples), _RATE
        # u = -(kp θ + ki I^λ θ + kd D^μ θ): the factors of the new sample
        self.theta_gain = c.kp + c.ki * self.integral.current_weight
        self.g_gain = c.kd * self.derivative.current_weight
        self.row = self.theta_gain * np.eye(4)[_THETA] + self.g_gain * np.eye(4)[self.g_index]
        self.initial_row = (c.kp + (c.ki if c.lam == 0 else 0.0)) * np.eye(4)[_THETA]
        if isinstance(self.derivative, ProductTrapezoid) and self.derivative.order == 0:
            self.initial_row = self.initial_row + c.kd * np.eye(4)[self.g_index]

    def history(self, theta, g, k: int, memory: int | None) -> float:
        c = self.c
        return c.ki * self.integral.history(theta, k, memory) + c.kd * self.derivative.history(
            g, k, memory
        )


def _direct_linear(terms, params, t, d, x0, memory, force_limit):
    ss = linear_state_space(params)
    h = t[1] - t[0]
    phi, early, late, zoh = _hold_matrices(np.asarray(ss.A), np.asarray(ss.B), h)
    n = len(t)
    X, U = np.zeros((n, 4)), np.zeros(n)
    theta, g = np.zeros(n), np.zeros(n)
    X[0] = x0
    U[0] = _clip(-(terms.initial_row @ x0), force_limit)  # the integrals vanish at t = 0
    theta[0], g[0] = x0[_THETA], x0[terms.g_index]
    # x_{k+1} = p + late u_{k+1} and u_{k+1} = -(row x_{k+1} + past): one linear equation.
    denominator = 1.0 + terms.row @ late
    for k in range(n - 1):
        p = phi @ X[k] + early * U[k] + zoh * d[k]
        past = terms.history(theta, g, k + 1, memory)
        u = _clip(-(terms.row @ p + past) / denominator, force_limit)
        X[k + 1] = p + late * u
        U[k + 1] = u
        theta[k + 1], g[k + 1] = X[k + 1, _THETA], X[k + 1, terms.g_index]
    return X, U


def _rk4_hold(rate, x, u0, u1, dk, h, substeps: int = 2):
    """Classical Runge–Kutta over one step, the force linear in time from u0 to u1."""
    sub = h / substeps
    for j in range(substeps):
        f0 = u0 + (u1 - u0) * j / substeps
        fm = u0 + (u1 - u0) * (j + 0.5) / substeps
        f1 = u0 + (u1 - u0) * (j + 1) / substeps
        k1 = rate(x, f0 + dk)
        k2 = rate(x + sub / 2 * k1, fm + dk)
        k3 = rate(x + sub / 2 * k2, fm + dk)
        k4 = rate(x + sub * k3, f1 + dk)
        x = x + sub / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def _rate_function(params):
    dynamics = cartpole_system(params).dynamics

    def rate(x, force):
        return np.asarray(dynamics(0.0, x, [force]), float)

    return rate


def _direct_nonlinear(terms, params, t, d, x0, memory, force_limit):
    rate = _rate_function(params)
    h = t[1] - t[0]
    n = len(t)
    X, U = np.zeros((n, 4)), np.zeros(n)
    theta, g = np.zeros(n), np.zeros(n)

    def step(x, u0, u1, dk):
        return _rk4_hold(rate, x, u0, u1, dk, h)

    X[0] = x0
    U[0] = _clip(-(terms.initial_row @ x0), force_limit)
    theta[0], g[0] = x0[_THETA], x0[terms.g_index]
    for k in range(n - 1):
        past = terms.history(theta, g, k + 1, memory)
        u = U[k] if k == 0 else 2 * U[k] - U[k - 1]
        for _ in range(3):  # predictor, then two corrections
            x = step(X[k], U[k], u, d[k])
            u = _clip(-(terms.row @ x + past), force_limit)
        if not np.all(np.isfinite(x)):
            X, U = X[: k + 1], U[: k + 1]
            break
        X[k + 1], U[k + 1] = x, u
        theta[k + 1], g[k + 1] = x[_THETA], x[terms.g_index]
    return X, U


def _discrete(c, params, t, d, x0, memory, force_limit, noise, seed, nonlinear):
    h = t[1] - t[0]
    n = len(t)
    law = c.implementation(h, None if memory is None else memory * h)
    rng = np.random.default_rng(seed)
    measured_noise = noise * rng.standard_normal(n) if noise else np.zeros(n)
    X, U = np.zeros((n, 4)), np.zeros(n)
    X[0] = x0
    if nonlinear:
        rate = _rate_function(params)
    else:
        ss = linear_state_space(params)
        phi, _, _, zoh = _hold_matrices(np.asarray(ss.A), np.asarray(ss.B), h)
    for k in range(n):
        U[k] = _clip(law.update(-(X[k, _THETA] + measured_noise[k])), force_limit)
        if k == n - 1:
            break
        if nonlinear:
            X[k + 1] = _rk4_hold(rate, X[k], U[k], U[k], d[k], h)
        else:
            X[k + 1] = phi @ X[k] + zoh * (U[k] + d[k])
        if not np.all(np.isfinite(X[k + 1])):
            X, U = X[: k + 1], U[: k + 1]
            break
    return X, U


def cancel_origin(system: FractionalTF) -> FractionalTF:
    """Cancel the power of s that numerator and denominator share.

    Parameters
    ----------
    system : FractionalTF
        Terms that may all carry a factor s^γ, γ > 0.

    Returns
    -------
    FractionalTF
        s^γ divided out of both sides.
    """
    if not system.num:
        return system
    low = min(o for _, o in system.num + system.den)
    if low <= 0:
        return system
    num = [(c, o - low) for c, o in system.num]
    return FractionalTF(num, [(c, o - low) for c, o in system.den])


def _polynomial_terms(coefficients) -> list[tuple[float, float]]:
    """(coefficient, power) pairs of a polynomial (highest power first), rounding noise dropped."""
    c = np.asarray(coefficients, float)
    tiny = 1e-10 * np.max(np.abs(c))
    degree = c.size - 1
    return [(float(v), float(degree - i)) for i, v in enumerate(c) if abs(v) > tiny]


def _loop_terms(c: FOPID, params):
    """Numerators N_x, N_ẋ, N_θ, N_θ̇ and the force's, over Δ, in (coefficient, order) pairs."""
    ss = linear_state_space(params)
    A, B = np.asarray(ss.A), np.asarray(ss.B)
    numerators = []
    for i in range(4):
        tf = ct.ss2tf(A, B, np.eye(4)[i : i + 1], np.zeros((1, 1)))
        numerators.append(_polynomial_terms(tf.num[0][0]))
    D = _polynomial_terms(tf.den[0][0])
    controller = [(c.kp, c.lam), (c.ki, 0.0), (c.kd, c.lam + c.mu)]
    n_theta = numerators[_THETA]
    delta = [(a, o + c.lam) for a, o in D] + [
        (a * b, o + p) for a, o in n_theta for b, p in controller
    ]
    responses = [[(a, o + c.lam) for a, o in n] for n in numerators]
    responses.append([(-a * b, o + p) for a, o in n_theta for b, p in controller])
    return responses, delta


def pulse_response(
    system: FractionalTF, t, pulse_force: float = PULSE_FORCE, pulse_width: float = PULSE_WIDTH
) -> np.ndarray:
    """The exact response of ``system`` to the pulse: pulse_force (S(t) − S(t − w)).

    S, the exact step response, is evaluated at t and t − w: any grid, any
    width. The orders are rounded again after the step's 1/s is added, so
    that orders equal in exact arithmetic stay equal (two orders one rounding
    apart make the small-r tail of the Hankel integral enormous).

    Parameters
    ----------
    system : FractionalTF
        From the disturbance force (N) to the output.
    t : array_like
        Increasing times ≥ 0 (s).
    pulse_force : float, default 1000
        Height of the pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).

    Returns
    -------
    numpy.ndarray
        The output at ``t``.
    """
    from ..fractional.laplace_inversion import inverse_laplace

    system = cancel_origin(system)
    t = np.asarray(t, float)
    late = t - pulse_width
    times = np.concatenate([t, late[late > 0]])
    den = [(c, round(o + 1.0, _ORDER_DECIMALS)) for c, o in system.den]
    step = inverse_laplace(system.num, den, times)
    delayed = np.zeros_like(t)
    delayed[late > 0] = step[t.size :]
    return pulse_force * (step[: t.size] - delayed)


def pulse_angle(
    controller: FOPID,
    t,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
) -> np.ndarray:
    """θ(t) of the linear loop after the pulse, exactly (one inverse Laplace transform).

    The fast path for sweeps and tuning: no time step, so a coarse grid is as
    exact as a fine one at its samples (the metrics between samples are
    another matter).

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    t : array_like
        Increasing times from 0 (s), any spacing.
    params : CartPoleParameters
        The cart-pole's parameters.
    pulse_force : float, default 1000
        Height of the pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).

    Returns
    -------
    numpy.ndarray
        θ (rad) at ``t``.
    """
    t = np.asarray(t, float)
    if t.ndim != 1 or t.size < 2 or t[0] != 0 or np.any(np.diff(t) <= 0):
        raise ValueError("pulse_angle: t must be an increasing 1-D grid starting at 0 s")
    responses, delta = _loop_terms(controller, params)
    return pulse_response(FractionalTF(responses[_THETA], delta), t, pulse_force, pulse_width)


def _exact_linear(c: FOPID, params, t, pulse_force, pulse_width):
    """Every output of the linear loop from the pulse, over the common denominator Δ.

    Outputs N_i s^λ / Δ and the force −N_θ (kp s^λ + ki + kd s^{λ+μ}) / Δ, with
    Δ = D s^λ + N_θ (kp s^λ + ki + kd s^{λ+μ}) (the plant's outputs N_i/D).
    """
    responses, delta = _loop_terms(c, params)
    outputs = [
        pulse_response(FractionalTF(num, delta), t, pulse_force, pulse_width) for num in responses
    ]
    return np.column_stack(outputs[:4]), outputs[4]


def _clip(u: float, limit: float | None) -> float:
    return u if limit is None else min(max(u, -limit), limit)


def simulate_fopid_pulse(
    controller: FOPID,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    method: str = "direct",
    nonlinear: bool = False,
    t_final: float = T_FINAL,
    time_step: float = TIME_STEP,
    memory: int | None = None,
    force_limit: float | None = None,
    noise: float = 0.0,
    seed: int = 0,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
    x0=None,
) -> ct.TimeResponseData:
    """The cart-pole under a fractional PID, hit by the force pulse, in the time domain.

    Parameters
    ----------
    controller : FOPID
        C(s) = Kp + Ki s^{−λ} + Kd s^{μ} on e = −θ (rad) to the force (N).
    params : CartPoleParameters
        The cart-pole's parameters.
    method : {"direct", "discrete", "exact"}
        The continuous controller by product integration, the sampled
        Grünwald–Letnikov controller, or the exact inverse Laplace transforms
        of the linear loop (see the module docstring).
    nonlinear : bool, default False
        Simulate the nonlinear plant.
    t_final : float, default 5
        Simulated time (s).
    time_step : float, default 0.001
        Step h (s).
    memory : int, optional
        Short memory of the controller, in samples (None: the whole history).
    force_limit : float, optional
        Saturation of the controller's force (N).
    noise : float, default 0
        Standard deviation of white noise on the measured θ (rad),
        ``method="discrete"`` only.
    seed : int, default 0
        Seed of the noise.
    pulse_force : float, default 1000
        Height of the disturbance pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).
    x0 : array_like, optional
        Initial state ``[x, x_dot, theta, theta_dot]`` (m, m/s, rad, rad/s).

    Returns
    -------
    control.TimeResponseData
        Outputs ``x, x_dot, theta, theta_dot, F, d`` (m, m/s, rad, rad/s, N,
        N); cut at the last finite sample if the nonlinear run diverges.
    """
    if not isinstance(controller, FOPID):
        raise ValueError(f"controller must be a FOPID, got {type(controller).__name__}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if noise and method != "discrete":
        raise ValueError("measurement noise needs method='discrete' (a sampled controller)")
    if memory is not None and (int(memory) != memory or memory < 1):
        raise ValueError(f"memory must be a positive number of samples, got {memory!r}")
    t = _grid(t_final, time_step)
    d = _pulse(t, pulse_force, pulse_width)
    x0 = np.zeros(4) if x0 is None else np.asarray(x0, float).reshape(4)
    if method == "exact":
        if nonlinear or force_limit is not None or memory is not None or np.any(x0):
            raise ValueError(
                "method='exact' is the linear loop from rest, without saturation or memory"
            )
        X, U = _exact_linear(controller, params, t, pulse_force, pulse_width)
    elif method == "discrete":
        X, U = _discrete(controller, params, t, d, x0, memory, force_limit, noise, seed, nonlinear)
    else:
        if controller.mu >= 2:
            raise ValueError("method='direct' needs mu < 2 (D^2 θ would carry the pulse itself)")
        terms = _Terms(controller, t[1] - t[0], len(t))
        solve = _direct_nonlinear if nonlinear else _direct_linear
        X, U = solve(terms, params, t, d, x0, memory, force_limit)
    m = len(U)
    outputs = np.vstack([X.T, U, d[:m]])
    return ct.TimeResponseData(
        t[:m],
        outputs,
        X.T,
        d[np.newaxis, :m],
        output_labels=_OUTPUTS,
        state_labels=["x", "x_dot", "theta", "theta_dot"],
        input_labels=["d"],
        title=f"{controller.name}, {method}",
        sysname=f"cartpole + {controller.name}",
        issiso=False,
    )


def angle_loop_transfer_function(
    controller: FOPID, params: CartPoleParameters = THESIS_PARAMETERS
) -> FractionalTF:
    """θ/d of the angle loop, P/(1 + C P), with the common power of s at the origin cancelled.

    P_pend has a zero at s = 0 and C a pole s^{−λ} there; the factor they
    share cancels (as in chapter 7's integer loop), so that the denominator
    keeps a constant term and its stability can be decided.

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    params : CartPoleParameters
        The cart-pole's parameters.

    Returns
    -------
    FractionalTF
        From the disturbance force (N) to θ (rad).
    """
    loop = FractionalTF.from_lti(pendulum_tf(params)).feedback(controller.transfer_function())
    return cancel_origin(loop)


@dataclass(frozen=True)
class FopidRejection:
    """A fractional PID's pulse response and its figures of merit.

    Attributes
    ----------
    rejection : DisturbanceRejection
        Peak, undershoot, settling time, force and cart motion (as for the
        integer PID); its ``closed_loop_poles`` are empty for fractional
        orders.
    rise_time : float or None
        10–90 % rise of |θ| to its first peak (s), :func:`pendulab.metrics.rise_time`.
    iae, ise, itae : float
        Integral criteria of the error −θ (rad·s, rad²·s, rad·s²),
        :func:`pendulab.metrics.integral_criteria`.
    stability_method : str
        ``"matignon"`` or ``"principal-sheet poles"``
        (:meth:`FractionalTF.stability_method`).
    method : str
        The time-domain method.
    """

    rejection: DisturbanceRejection
    rise_time: float | None
    iae: float
    ise: float
    itae: float
    stability_method: str
    method: str

    def to_dict(self) -> dict:
        """The integer route's keys plus ``rise_time``, ``iae``, ``ise``, ``itae``, methods.

        Returns
        -------
        dict
            As :meth:`DisturbanceRejection.to_dict`, with ``closed_loop_poles``
            None when λ or μ is not an integer, and the extra figures of merit.
        """
        out = self.rejection.to_dict()
        if len(self.rejection.closed_loop_poles) == 0:
            out["closed_loop_poles"] = None
        out.update(
            rise_time=self.rise_time,
            iae=self.iae,
            ise=self.ise,
            itae=self.itae,
            stability_method=self.stability_method,
            method=self.method,
        )
        return out


def fopid_rejection(
    controller: FOPID,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    method: str = "direct",
    nonlinear: bool = False,
    t_final: float = T_FINAL,
    time_step: float = TIME_STEP,
    **options,
) -> FopidRejection:
    """Simulate the pulse under a fractional PID and summarize it (:func:`simulate_fopid_pulse`).

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    params : CartPoleParameters
        The cart-pole's parameters.
    method : {"direct", "discrete", "exact", "oustaloup"}
        The time-domain method; ``"oustaloup"`` simulates
        :func:`oustaloup_law` (N = 5 on 1e-3…1e3 rad/s) with chapter 7's
        exact linear route or its nonlinear solver. Stability is always
        decided on the exact loop.
    nonlinear : bool, default False
        Simulate the nonlinear plant.
    t_final : float, default 5
        Simulated time (s).
    time_step : float, default 0.001
        Step (s).
    **options
        ``memory``, ``force_limit``, ``noise``, ``seed`` of :func:`simulate_fopid_pulse`.

    Returns
    -------
    FopidRejection
        The response's numbers; stability from the exact loop, by Matignon's
        test where the orders are commensurate.
    """
    if method == "oustaloup":
        if options:
            raise ValueError(f"method='oustaloup' takes no {', '.join(options)}")
        response = simulate_pulse(
            oustaloup_law(controller),
            params,
            nonlinear=nonlinear,
            t_final=t_final,
            time_step=time_step,
        )
    else:
        response = simulate_fopid_pulse(
            controller,
            params,
            method=method,
            nonlinear=nonlinear,
            t_final=t_final,
            time_step=time_step,
            **options,
        )
    loop = angle_loop_transfer_function(controller, params)
    stable = loop.is_stable()
    poles = loop.poles() if controller.is_integer else np.zeros(0, complex)
    t = response.time
    status = "completed" if t[-1] >= t_final - 1.5 * time_step else "diverged"
    rejection = summarize_pulse(
        response,
        status,
        controller=controller.name,
        poles=poles,
        stable=stable,
        gravity=params.gravity,
        nonlinear=nonlinear,
        impulse=float(np.sum(response.outputs[5]) * (t[1] - t[0])),
    )
    theta = np.asarray(response.outputs[2])
    with np.errstate(over="ignore"):  # an unstable loop may overflow e²: reported as inf
        criteria = integral_criteria(t, -theta)
        rise = rise_time(t, theta)
    return FopidRejection(
        rejection=rejection,
        rise_time=rise,
        iae=criteria["iae"],
        ise=criteria["ise"],
        itae=criteria["itae"],
        stability_method=loop.stability_method(),
        method=method,
    )


def oustaloup_law(
    controller: FOPID,
    band: tuple[float, float] = OUSTALOUP_BAND,
    order: int = OUSTALOUP_ORDER,
    refined: bool = False,
) -> FeedbackLaw:
    """The FOPID with each fractional power replaced by an Oustaloup filter, as a feedback law.

    The rational route of the thesis (and FOMCON): Kp + Ki F_{−λ} + Kd F_{μ−n}
    s^n with modal Oustaloup filters
    (:func:`~pendulab.fractional.oustaloup_realization.oustaloup_terms_ss`);
    the integer part of the derivative, n ≤ 1, acts on the measured θ̇ (the
    derivative on the measurement), so no improper term is realized.

    Parameters
    ----------
    controller : FOPID
        The controller, μ < 2.
    band : (float, float), default (1e-3, 1e3)
        The filters' band (rad/s).
    order : int, default 5
        N of each filter (2N + 1 pole–zero pairs).
    refined : bool, default False
        Refined Oustaloup filters.

    Returns
    -------
    FeedbackLaw
        For :func:`~pendulab.cartpole.angle_loop.disturbance_rejection`.
    """
    if controller.mu >= 2:
        raise ValueError("oustaloup_law: mu must be below 2 (the state gives only θ̇)")
    c = controller
    terms = [(c.kp, 0.0), (c.ki, -c.lam), (c.kd, c.mu)]
    system = oustaloup_terms_ss([t for t in terms if t[0] != 0], *band, order, refined)
    # inputs: e = -θ and, when present, ė = -θ̇
    select = np.zeros((system.ninputs, 4))
    select[0, _THETA] = -1.0
    if system.ninputs > 1:
        select[1, _RATE] = -1.0
    A, B = np.asarray(system.A, float), np.asarray(system.B, float)
    C, D = np.asarray(system.C, float), np.asarray(system.D, float)
    return FeedbackLaw(
        A.reshape(system.nstates, system.nstates),
        B.reshape(system.nstates, system.ninputs) @ select,
        C.reshape(1, system.nstates),
        D.reshape(1, system.ninputs) @ select,
        # python-control refuses '.' in system names: the orders are in the controller's name
        name=f"Oustaloup FOPID, N = {order}",
    )
