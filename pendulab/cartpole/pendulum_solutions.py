"""The linearized pendulum solved on sympy, and the thesis' printed solutions (§2.4–2.5).

The thesis solves ``theta_dd + gamma theta_d + omega_0^2 theta = 0`` (eq. 2.5.2
linearized; ``gamma = 0`` is eq. 2.4.8) by hand for ``theta(0) = 0`` and
``theta_dot(0) = theta_dot_0``. Here :func:`sympy.dsolve` does it, in terms of
the damped frequency ``omega'`` (``omega_0^2 = omega'^2 + gamma^2/4``, so that
the underdamped solution comes out real). :func:`thesis_underdamped_solution`
is the thesis' eq. 2.5.6 as printed, with its three slips (the sign, the
missing decay ``e^(-gamma t/2)`` and the damped frequency
``sqrt((4 omega_0^2 - gamma^2)/2)``), for comparison only.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import sympy as sp

from .pendulum_physics import _positive

__all__ = [
    "SOLUTION_SYMBOLS",
    "pendulum_solution",
    "damped_frequency_symbolic",
    "thesis_damped_frequency",
    "thesis_underdamped_solution",
]

_t = sp.Symbol("t", nonnegative=True)
_gamma = sp.Symbol("gamma", positive=True)
_omega0 = sp.Symbol("omega_0", positive=True)
_omega_d = sp.Symbol(r"\omega'", positive=True)
_rate0 = sp.Symbol(r"\dot{\theta}_0", real=True)
_theta = sp.Function("theta")

#: The symbols of the solutions: time ``t`` (s), damping rate ``gamma`` (1/s), natural
#: frequency ``omega_0`` (rad/s), damped frequency ``omega'`` (rad/s), initial rate (rad/s).
SOLUTION_SYMBOLS = {
    "t": _t,
    "gamma": _gamma,
    "omega0": _omega0,
    "omega_d": _omega_d,
    "theta_dot0": _rate0,
}


@lru_cache(maxsize=2)
def pendulum_solution(damped: bool = True) -> sp.Eq:
    """``theta(t)`` of the linearized pendulum launched from ``theta = 0`` at ``theta_dot_0``.

    Parameters
    ----------
    damped : bool
        True: ``theta_dd + gamma theta_d + (omega'^2 + gamma^2/4) theta = 0``,
        the underdamped case of §2.5 written with the damped frequency
        ``omega'`` (rad/s); False: the harmonic oscillator
        ``theta_dd + omega_0^2 theta = 0`` of §2.4 (eq. 2.4.8), the same
        solution with ``gamma = 0``, where ``omega' = omega_0``.

    Returns
    -------
    sympy.Eq
        ``theta(t) = theta_dot_0 e^(-gamma t/2) sin(omega' t)/omega'`` (rad),
        or ``theta_dot_0 sin(omega_0 t)/omega_0`` undamped, as
        :func:`sympy.dsolve` returns it; symbols in :data:`SOLUTION_SYMBOLS`.
    """
    if not damped:  # gamma = 0, where omega' = omega_0
        solution = pendulum_solution(damped=True)
        return sp.Eq(solution.lhs, solution.rhs.subs({_gamma: 0, _omega_d: _omega0}))
    theta = _theta(_t)
    ode = theta.diff(_t, 2) + _gamma * theta.diff(_t) + (_omega_d**2 + _gamma**2 / 4) * theta
    initial = {_theta(0): 0, theta.diff(_t).subs(_t, 0): _rate0}
    return sp.dsolve(ode, theta, hint="nth_linear_constant_coeff_homogeneous", ics=initial)


def damped_frequency_symbolic() -> sp.Eq:
    """The damped frequency in terms of ``omega_0`` and ``gamma``, solved by sympy.

    Returns
    -------
    sympy.Eq
        ``omega' = sqrt(4 omega_0^2 - gamma^2)/2`` (rad/s), the positive root of
        ``omega_0^2 = omega'^2 + gamma^2/4``.
    """
    roots = sp.solve(sp.Eq(_omega0**2, _omega_d**2 + _gamma**2 / 4), _omega_d)
    return sp.Eq(_omega_d, roots[0])


def thesis_damped_frequency(omega0: float, damping: float) -> float:
    """The thesis' printed damped frequency ``omega' = sqrt((4 omega_0^2 - gamma^2)/2)`` (§2.5).

    Parameters
    ----------
    omega0 : float
        Natural frequency ``omega_0`` (rad/s).
    damping : float
        Damping rate ``gamma`` (1/s), ``0 <= gamma < 2 omega_0``.

    Returns
    -------
    float
        The printed formula's value (rad/s). The right one is
        ``sqrt(4 omega_0^2 - gamma^2)/2``; at ``gamma = 0`` the printed one gives
        ``sqrt(2) omega_0`` instead of ``omega_0``.
    """
    omega0 = _positive("omega0", omega0)
    gamma = float(damping)
    if not math.isfinite(gamma) or gamma < 0:
        raise ValueError(f"damping must be a finite number >= 0, got {damping}")
    if gamma >= 2.0 * omega0:
        raise ValueError(f"damping {gamma} is not below 2*omega0 = {2 * omega0}: not underdamped")
    return math.sqrt((4.0 * omega0**2 - gamma**2) / 2.0)


def thesis_underdamped_solution(
    t, omega0: float, damping: float, theta_dot0: float = 1.0
) -> np.ndarray:
    """The thesis' eq. 2.5.6 as printed: ``theta(t) = -theta_dot_0/omega' sin(omega' t)``.

    With the printed ``omega'`` of :func:`thesis_damped_frequency` and no decay
    factor; for comparison with the right solution (:func:`pendulum_solution`,
    :func:`pendulab.cartpole.oscillator_response`), never as a model.

    Parameters
    ----------
    t : array_like
        Times (s).
    omega0 : float
        Natural frequency (rad/s).
    damping : float
        Damping rate ``gamma`` (1/s), below ``2 omega_0``.
    theta_dot0 : float
        Initial angular velocity (rad/s).

    Returns
    -------
    numpy.ndarray
        The printed formula's ``theta(t)`` (rad), the shape of ``t``.
    """
    t = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(t)):
        raise ValueError("t must be finite (no NaN or inf)")
    theta_dot0 = float(theta_dot0)
    if not math.isfinite(theta_dot0):
        raise ValueError(f"theta_dot0 must be finite, got {theta_dot0}")
    omega = thesis_damped_frequency(omega0, damping)
    return -theta_dot0 / omega * np.sin(omega * t)
