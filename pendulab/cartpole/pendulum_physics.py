"""The physics the thesis builds up to the cart-pole (§2.1–2.5, §2.7): oscillators and pendulums.

Notation of the thesis' §2.4–2.5: the angle ``theta`` (rad) from the stable
equilibrium, counter-clockwise positive; the natural frequency ``omega_0``
(rad/s), for its rod pivoted at one end ``omega_0^2 = 3 g / (2 l)`` (eq.
2.4.3); the damping rate ``gamma = b / I`` (1/s) of the torque ``-b
theta_dot``, so that ``theta_dd + gamma theta_d + omega_0^2 sin(theta) = 0``
(eq. 2.5.2). Every function takes arrays where that makes sense and returns
numpy arrays or python-control ``TimeResponseData``.

The closed forms here correct two sign slips of the thesis: with
``theta(0) = 0`` the solution is ``+theta_dot_0/omega sin(omega t)`` (its
2.4.14 and 2.5.6 print a minus), and the damped frequency is
``sqrt(4 omega_0^2 - gamma^2)/2`` (it prints ``sqrt((4 omega_0^2 - gamma^2)/2)``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.special import ellipk

from .model import THESIS_PARAMETERS, CartPoleParameters, cartpole_system, linear_state_space

__all__ = [
    "REGIMES",
    "rod_natural_frequency",
    "oscillator_response",
    "critical_damping",
    "damping_regime",
    "pendulum_energy",
    "linear_pendulum",
    "simulate_pendulum",
    "pendulum_period",
    "PhasePortrait",
    "phase_portrait",
    "maclaurin_sin",
    "maclaurin_relative_error",
    "maclaurin_remainder_bound",
    "linearization_error_angle",
    "simulate_cartpole",
    "LinearizationBreakdown",
    "linearization_breakdown",
]

#: The three damping regimes of §2.5, in order of increasing damping.
REGIMES = ("underdamped", "critically damped", "overdamped")


def _positive(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a positive finite number, got {value}")
    return value


def _non_negative(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value < 0:
        raise ValueError(f"{name} must be a finite number >= 0, got {value}")
    return value


def _finite_array(name: str, value) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite (no NaN or inf)")
    return array


def rod_natural_frequency(length: float, gravity: float = 9.81, rod: bool = True) -> float:
    """Natural frequency of a pendulum: a uniform rod pivoted at one end, or a point mass.

    Parameters
    ----------
    length : float
        Length of the rod, or of the string of the point mass (m).
    gravity : float
        Gravitational acceleration (m/s²).
    rod : bool
        True (the thesis' §2.4): ``I = m l^2/3`` with the centre of mass at
        ``l/2``, so ``omega_0 = sqrt(3 g/(2 l))``; False: a point mass,
        ``omega_0 = sqrt(g/l)``.

    Returns
    -------
    float
        ``omega_0`` (rad/s).
    """
    length, gravity = _positive("length", length), _positive("gravity", gravity)
    return math.sqrt((1.5 if rod else 1.0) * gravity / length)


def critical_damping(omega0: float) -> float:
    """The damping rate that separates the under- from the over-damped pendulum.

    Parameters
    ----------
    omega0 : float
        Natural frequency ``omega_0`` (rad/s).

    Returns
    -------
    float
        ``gamma_c = 2 omega_0`` (1/s), where ``gamma^2 = 4 omega_0^2`` (§2.5);
        the torque coefficient is ``b_c = gamma_c I`` (N·m·s/rad).
    """
    return 2.0 * _positive("omega0", omega0)


def damping_regime(damping: float, omega0: float, rel_tol: float = 1e-9) -> str:
    """Classify the linearized damped pendulum (§2.5's three cases).

    Parameters
    ----------
    damping : float
        Damping rate ``gamma`` (1/s), >= 0.
    omega0 : float
        Natural frequency (rad/s).
    rel_tol : float
        Relative tolerance within which ``gamma = 2 omega_0`` counts as critical.

    Returns
    -------
    str
        One of :data:`REGIMES`.
    """
    gamma = _non_negative("damping", damping)
    critical = critical_damping(omega0)
    if math.isclose(gamma, critical, rel_tol=rel_tol):
        return "critically damped"
    return "underdamped" if gamma < critical else "overdamped"


def oscillator_response(
    t,
    omega0: float,
    damping: float = 0.0,
    theta0: float = 0.0,
    theta_dot0: float = 1.0,
) -> np.ndarray:
    """Closed-form solution of ``theta_dd + gamma theta_d + omega_0^2 theta = 0``.

    The harmonic oscillator (``gamma = 0``, eq. 2.4.9) and the three damped
    cases of §2.5 (eqs. 2.5.3–2.5.6, with the thesis' sign slips corrected),
    for any initial state.

    Parameters
    ----------
    t : array_like
        Times (s).
    omega0 : float
        Natural frequency (rad/s).
    damping : float
        Damping rate ``gamma`` (1/s).
    theta0 : float
        Initial angle (rad); the thesis takes 0.
    theta_dot0 : float
        Initial angular velocity (rad/s).

    Returns
    -------
    numpy.ndarray
        ``theta(t)`` (rad), the shape of ``t``.
    """
    t = _finite_array("t", t)
    omega0 = _positive("omega0", omega0)
    gamma = _non_negative("damping", damping)
    theta0 = float(_finite_array("theta0", theta0))
    theta_dot0 = float(_finite_array("theta_dot0", theta_dot0))
    regime = damping_regime(gamma, omega0)
    decay = np.exp(-0.5 * gamma * t)
    if regime == "critically damped":
        return decay * (theta0 + (theta_dot0 + 0.5 * gamma * theta0) * t)
    if regime == "underdamped":
        omega_d = math.sqrt(omega0**2 - 0.25 * gamma**2)
        return decay * (
            theta0 * np.cos(omega_d * t)
            + (theta_dot0 + 0.5 * gamma * theta0) / omega_d * np.sin(omega_d * t)
        )
    root = math.sqrt(gamma**2 - 4.0 * omega0**2)
    alpha1, alpha2 = 0.5 * (gamma - root), 0.5 * (gamma + root)
    a = (theta_dot0 + alpha2 * theta0) / (alpha2 - alpha1)
    return a * np.exp(-alpha1 * t) + (theta0 - a) * np.exp(-alpha2 * t)


def pendulum_energy(theta, theta_dot, omega0: float) -> np.ndarray:
    """Energy of the undamped pendulum per unit moment of inertia about the pivot.

    Parameters
    ----------
    theta : array_like
        Angle (rad).
    theta_dot : array_like
        Angular velocity (rad/s).
    omega0 : float
        Natural frequency (rad/s).

    Returns
    -------
    numpy.ndarray
        ``theta_dot^2/2 + omega_0^2 (1 - cos(theta))`` (rad²/s², i.e. J per
        kg·m²); constant along an undamped trajectory, ``2 omega_0^2`` on the
        separatrix.
    """
    omega0 = _positive("omega0", omega0)
    theta, theta_dot = np.asarray(theta, dtype=float), np.asarray(theta_dot, dtype=float)
    return 0.5 * theta_dot**2 + omega0**2 * (1.0 - np.cos(theta))


def linear_pendulum(omega0: float, damping: float = 0.0) -> ct.StateSpace:
    """The linearized pendulum ``theta_dd + gamma theta_d + omega_0^2 theta = u`` (eq. 2.5.2).

    Parameters
    ----------
    omega0 : float
        Natural frequency (rad/s).
    damping : float
        Damping rate ``gamma`` (1/s).

    Returns
    -------
    control.StateSpace
        States ``[theta, theta_dot]`` (rad, rad/s), input ``u`` (a torque over
        the moment of inertia, rad/s²), output ``theta`` (rad).
    """
    omega0 = _positive("omega0", omega0)
    gamma = _non_negative("damping", damping)
    return ct.ss(
        [[0.0, 1.0], [-(omega0**2), -gamma]],
        [[0.0], [1.0]],
        [[1.0, 0.0]],
        [[0.0]],
        inputs="u",
        outputs="theta",
        states=["theta", "theta_dot"],
        name="linear pendulum",
    )


def simulate_pendulum(
    omega0: float,
    theta0,
    theta_dot0=0.0,
    damping: float = 0.0,
    t_final: float = 10.0,
    n_points: int = 501,
    linear: bool = False,
    rtol: float = 1e-9,
    atol: float = 1e-11,
) -> ct.TimeResponseData:
    """Free motion of the (nonlinear) pendulum from one or many initial states at once.

    Integrates ``theta_dd = -omega_0^2 sin(theta) - gamma theta_dot`` with
    :func:`scipy.integrate.solve_ivp` (DOP853); several initial states are
    stacked into one vectorized ODE, so a phase portrait's trajectories cost
    one integration.

    Parameters
    ----------
    omega0 : float
        Natural frequency (rad/s).
    theta0 : float or array_like
        Initial angle(s) (rad).
    theta_dot0 : float or array_like
        Initial angular velocity(ies) (rad/s), broadcast against ``theta0``.
    damping : float
        Damping rate ``gamma`` (1/s).
    t_final : float
        Duration (s).
    n_points : int
        Number of output times, evenly spaced from 0 to ``t_final``.
    linear : bool
        Replace ``sin(theta)`` by ``theta`` (eq. 2.4.8).
    rtol, atol : float
        Tolerances of the integrator.

    Returns
    -------
    control.TimeResponseData
        Output ``theta`` (rad), states ``[theta, theta_dot]`` (rad, rad/s);
        one trace per initial state when ``theta0`` or ``theta_dot0`` is an
        array (``outputs`` then has shape ``(1, n_traces, n_points)``, ``states``
        ``(2, n_traces, n_points)``).
    """
    omega0 = _positive("omega0", omega0)
    gamma = _non_negative("damping", damping)
    t_final = _positive("t_final", t_final)
    if int(n_points) < 2:
        raise ValueError(f"n_points must be at least 2, got {n_points}")
    multi = np.ndim(theta0) > 0 or np.ndim(theta_dot0) > 0
    th0, om0 = np.broadcast_arrays(
        _finite_array("theta0", theta0).ravel(), _finite_array("theta_dot0", theta_dot0).ravel()
    )
    n = th0.size
    w2 = omega0**2
    restoring = (lambda th: th) if linear else np.sin

    def rhs(_t, y):
        th, om = y[:n], y[n:]
        return np.concatenate([om, -w2 * restoring(th) - gamma * om])

    time = np.linspace(0.0, t_final, int(n_points))
    solution = solve_ivp(
        rhs,
        (0.0, t_final),
        np.concatenate([th0, om0]),
        method="DOP853",
        t_eval=time,
        rtol=rtol,
        atol=atol,
    )
    if not solution.success:
        raise RuntimeError(f"pendulum integration failed: {solution.message}")
    states = solution.y.reshape(2, n, time.size)
    if multi:
        return ct.TimeResponseData(
            time,
            states[:1],
            states=states,
            output_labels=["theta"],
            state_labels=["theta", "theta_dot"],
            multi_trace=True,
            issiso=False,
            sysname="pendulum",
        )
    return ct.TimeResponseData(
        time,
        states[:1, 0],
        states=states[:, 0],
        output_labels=["theta"],
        state_labels=["theta", "theta_dot"],
        issiso=True,
        sysname="pendulum",
    )


def pendulum_period(omega0: float, amplitude) -> np.ndarray:
    """Period of the undamped pendulum at any amplitude: ``T = 4 K(sin^2(theta_0/2)) / omega_0``.

    Parameters
    ----------
    omega0 : float
        Natural frequency (rad/s).
    amplitude : float or array_like
        Amplitude ``theta_0`` (rad), ``0 <= |theta_0| < pi``.

    Returns
    -------
    numpy.ndarray
        The period (s); ``2 pi/omega_0`` at zero amplitude (eq. 2.4.15 for the
        thesis' rod), longer as the amplitude grows, infinite at ``pi``.
    """
    omega0 = _positive("omega0", omega0)
    amplitude = np.abs(_finite_array("amplitude", amplitude))
    if np.any(amplitude >= np.pi):
        raise ValueError("amplitude must be below pi rad (the pendulum would go over the top)")
    return 4.0 * ellipk(np.sin(0.5 * amplitude) ** 2) / omega0


@dataclass(frozen=True)
class PhasePortrait:
    """The pendulum's vector field on a grid of the phase plane.

    Attributes
    ----------
    theta : numpy.ndarray
        Angles of the grid (rad), shape ``(n_rate, n_theta)``.
    theta_dot : numpy.ndarray
        Angular velocities of the grid (rad/s), same shape.
    d_theta : numpy.ndarray
        ``d theta/dt`` at each point (rad/s).
    d_theta_dot : numpy.ndarray
        ``d theta_dot/dt`` at each point (rad/s²).
    energy : numpy.ndarray
        :func:`pendulum_energy` at each point (rad²/s²), for contour plots.
    """

    theta: np.ndarray
    theta_dot: np.ndarray
    d_theta: np.ndarray
    d_theta_dot: np.ndarray
    energy: np.ndarray


def phase_portrait(
    omega0: float,
    damping: float = 0.0,
    theta_limits: tuple[float, float] = (-2 * np.pi, 2 * np.pi),
    rate_limits: tuple[float, float] | None = None,
    n_theta: int = 41,
    n_rate: int = 31,
) -> PhasePortrait:
    """Vector field of the nonlinear pendulum for a phase portrait (Figs. 5, 7, 9).

    Parameters
    ----------
    omega0 : float
        Natural frequency (rad/s).
    damping : float
        Damping rate ``gamma`` (1/s).
    theta_limits : tuple of float
        Range of angles (rad); the thesis' Fig. 5 spans ``-2 pi`` to ``2 pi``.
    rate_limits : tuple of float, optional
        Range of angular velocities (rad/s); default ``±3 omega_0`` (the
        separatrix reaches ``±2 omega_0``).
    n_theta, n_rate : int
        Grid size along each axis.

    Returns
    -------
    PhasePortrait
    """
    omega0 = _positive("omega0", omega0)
    gamma = _non_negative("damping", damping)
    if rate_limits is None:
        rate_limits = (-3.0 * omega0, 3.0 * omega0)
    for name, (low, high) in (("theta_limits", theta_limits), ("rate_limits", rate_limits)):
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            raise ValueError(f"{name} must be finite with low < high, got {(low, high)}")
    theta, rate = np.meshgrid(
        np.linspace(*theta_limits, int(n_theta)), np.linspace(*rate_limits, int(n_rate))
    )
    return PhasePortrait(
        theta,
        rate,
        rate.copy(),
        -(omega0**2) * np.sin(theta) - gamma * rate,
        pendulum_energy(theta, rate, omega0),
    )


def _check_order(order: int) -> int:
    if isinstance(order, bool) or int(order) != order or order < 1 or order % 2 == 0:
        raise ValueError(f"order must be an odd positive integer (1, 3, 5, ...), got {order!r}")
    return int(order)


def maclaurin_sin(theta, order: int = 1) -> np.ndarray:
    """Maclaurin polynomial of ``sin(theta)`` up to ``theta^order`` (eq. 2.4.6).

    Parameters
    ----------
    theta : array_like
        Angle (rad).
    order : int
        Highest (odd) power kept: 1 is the linearization ``sin(theta) ≈ theta``
        (eq. 2.4.7), 3 adds ``-theta^3/3!``, and so on.

    Returns
    -------
    numpy.ndarray
        The polynomial's value, the shape of ``theta``.
    """
    order = _check_order(order)
    theta = np.asarray(theta, dtype=float)
    total = np.zeros_like(theta)
    for k in range(1, order + 1, 2):
        total = total + (-1) ** ((k - 1) // 2) * theta**k / math.factorial(k)
    return total


def maclaurin_relative_error(theta, order: int = 1) -> np.ndarray:
    """Relative error of the Maclaurin polynomial against ``sin(theta)``.

    Parameters
    ----------
    theta : array_like
        Angle (rad), ``|theta| < pi``.
    order : int
        Highest power kept (see :func:`maclaurin_sin`).

    Returns
    -------
    numpy.ndarray
        ``|P(theta) - sin(theta)| / |sin(theta)|`` (dimensionless), 0 at
        ``theta = 0`` (its limit); for ``order = 1`` this is
        ``theta/sin(theta) - 1``.
    """
    theta = np.asarray(theta, dtype=float)
    sine = np.sin(theta)
    error = np.abs(maclaurin_sin(theta, order) - sine)
    with np.errstate(divide="ignore", invalid="ignore"):
        relative = np.where(theta == 0.0, 0.0, error / np.abs(sine))
    return relative


def maclaurin_remainder_bound(theta, order: int = 1) -> np.ndarray:
    """Error band of the Maclaurin polynomial: Lagrange's bound on the remainder.

    Parameters
    ----------
    theta : array_like
        Angle (rad).
    order : int
        Highest power kept (see :func:`maclaurin_sin`).

    Returns
    -------
    numpy.ndarray
        ``|theta|^(order+2) / (order+2)!`` (rad), a bound on
        ``|P(theta) - sin(theta)|`` for every ``theta`` (the ``theta^(order+1)``
        term of the series is zero).
    """
    order = _check_order(order)
    theta = np.asarray(theta, dtype=float)
    return np.abs(theta) ** (order + 2) / math.factorial(order + 2)


def linearization_error_angle(threshold: float = 0.01, order: int = 1) -> float:
    """The angle where the Maclaurin polynomial's relative error reaches ``threshold``.

    Root of ``maclaurin_relative_error(theta, order) = threshold`` on
    ``(0, pi)`` by :func:`scipy.optimize.brentq`; below it the error is smaller
    (the error grows monotonically on that interval).

    Parameters
    ----------
    threshold : float
        Relative error, e.g. 0.01 for 1 % (dimensionless, > 0).
    order : int
        Highest power kept (see :func:`maclaurin_sin`).

    Returns
    -------
    float
        The angle (rad); about 0.2441 rad (13.99°) for 1 % and 0.7490 rad
        (42.9°) for 10 % with ``order = 1``.
    """
    threshold = _positive("threshold", threshold)
    order = _check_order(order)

    def excess(theta: float) -> float:
        return float(maclaurin_relative_error(theta, order)) - threshold

    return float(brentq(excess, 1e-9, np.pi - 1e-9, xtol=1e-14, rtol=1e-14))


def simulate_cartpole(
    initial_angle: float = 0.01,
    t_final: float = 3.0,
    n_points: int = 601,
    params: CartPoleParameters = THESIS_PARAMETERS,
    linear: bool = False,
) -> ct.TimeResponseData:
    """Free (unforced) cart-pole from an initial pole angle, nonlinear or linearized (Figs. 13–15).

    Parameters
    ----------
    initial_angle : float
        ``theta(0)`` (rad) from upright; the thesis uses 0.01 rad. The cart
        and the pole start at rest.
    t_final : float
        Duration (s).
    n_points : int
        Number of output times.
    params : CartPoleParameters
        Physical parameters.
    linear : bool
        Simulate :func:`~pendulab.cartpole.model.linear_state_space` (with
        :func:`control.initial_response`) instead of the nonlinear ``nlsys``
        (with :func:`control.input_output_response`).

    Returns
    -------
    control.TimeResponseData
        Outputs ``[x, theta]`` (m, rad), states ``[x, x_dot, theta, theta_dot]``.
    """
    initial_angle = float(_finite_array("initial_angle", initial_angle))
    t_final = _positive("t_final", t_final)
    if int(n_points) < 2:
        raise ValueError(f"n_points must be at least 2, got {n_points}")
    time = np.linspace(0.0, t_final, int(n_points))
    x0 = [0.0, 0.0, initial_angle, 0.0]
    if linear:
        return ct.initial_response(linear_state_space(params), time, x0)
    return ct.input_output_response(
        cartpole_system(params),
        time,
        0.0,
        x0,
        solve_ivp_method="DOP853",
        solve_ivp_kwargs={"rtol": 1e-9, "atol": 1e-12},
    )


@dataclass(frozen=True)
class LinearizationBreakdown:
    """Where the linearized cart-pole stops following the nonlinear one.

    Attributes
    ----------
    threshold : float
        Relative error ``|theta_lin - theta| / |theta|`` (dimensionless).
    time : float
        First time the error reaches ``threshold`` (s).
    angle : float
        The nonlinear pole angle at that time (rad).
    linear_angle : float
        The linear model's angle at that time (rad).
    """

    threshold: float
    time: float
    angle: float
    linear_angle: float


def linearization_breakdown(
    initial_angle: float = 0.01,
    thresholds: tuple[float, ...] = (0.01, 0.1),
    params: CartPoleParameters = THESIS_PARAMETERS,
    t_final: float = 2.0,
    n_points: int = 4001,
) -> list[LinearizationBreakdown]:
    """Angles beyond which the linearization's error exceeds each threshold, in simulation.

    Both models fall freely from ``theta(0) = initial_angle`` (the thesis'
    Figs. 13 and 15); the first crossing of each threshold is interpolated
    linearly between output samples.

    Parameters
    ----------
    initial_angle : float
        ``theta(0)`` (rad), nonzero.
    thresholds : tuple of float
        Relative errors, e.g. ``(0.01, 0.1)`` for 1 % and 10 %.
    params : CartPoleParameters
        Physical parameters.
    t_final : float
        Duration simulated (s); long enough for the pole to fall past the
        largest threshold.
    n_points : int
        Output samples of each simulation.

    Returns
    -------
    list of LinearizationBreakdown
        One per threshold, in the given order.
    """
    initial_angle = float(_finite_array("initial_angle", initial_angle))
    if initial_angle == 0.0:
        raise ValueError("initial_angle must be nonzero: from 0 rad the pole never falls")
    levels = [_positive("threshold", level) for level in thresholds]
    nonlinear = simulate_cartpole(initial_angle, t_final, n_points, params)
    linear = simulate_cartpole(initial_angle, t_final, n_points, params, linear=True)
    time = nonlinear.time
    theta, theta_lin = nonlinear.outputs[1], linear.outputs[1]
    with np.errstate(divide="ignore", invalid="ignore"):
        error = np.abs(theta_lin - theta) / np.abs(theta)
    result = []
    for level in levels:
        above = np.flatnonzero(error >= level)
        if above.size == 0:
            raise ValueError(
                f"the error stays below {level} within t_final = {t_final} s; raise t_final"
            )
        k = int(above[0])
        if k == 0:
            fraction, k = 0.0, 1
        else:
            fraction = (level - error[k - 1]) / (error[k] - error[k - 1])
        t_cross = float(time[k - 1] + fraction * (time[k] - time[k - 1]))
        result.append(
            LinearizationBreakdown(
                level,
                t_cross,
                float(np.interp(t_cross, time, theta)),
                float(np.interp(t_cross, time, theta_lin)),
            )
        )
    return result
