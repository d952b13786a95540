"""Linear models of the servo-pendulum, as python-control objects, and the rig's limits.

Notation follows the lab report (§2.2–2.4):

* pendulum: ``Theta(s)/Tau(s) = k1 / (s^2 + a1 s + a0)`` with
  ``a1 = 2 zeta omega_n`` (1/s) and ``a0 = omega_n^2`` (rad^2/s^2);
* servo: ``Phi(s)/U(s) = gamma / (s^2 + beta s + alpha)``; the critically
  damped model is ``gamma / (s - p)^2`` with a double pole ``p < 0`` (rad/s);
* full plant: ``G(s) = Theta(s)/U(s) = K gamma s^2 / ((s - p)^2 (s^2 + a1 s + a0))``
  where ``K = k1 k2`` couples the arm's angular acceleration to the pendulum.

Every factory names the same quantity the same way and in the same order:
``plant_gain`` (K), ``servo_gain`` (gamma), ``servo_pole`` (p), then the
pendulum's ``natural_frequency`` (omega_n) and ``damping_ratio`` (zeta).
"""

from __future__ import annotations

import control as ct
import numpy as np
from scipy.special import ellipk

__all__ = [
    "COMMAND_LIMIT",
    "pendulum_tf",
    "servo_tf",
    "critically_damped_servo_tf",
    "full_plant_tf",
    "full_plant_ss",
    "pendulum_period_ratio",
]

#: The servo accepts commands within +/- pi/3 rad (report §3).
COMMAND_LIMIT = float(np.pi / 3)


def _pendulum_denominator(natural_frequency: float, damping_ratio: float) -> list[float]:
    return [1.0, 2.0 * damping_ratio * natural_frequency, natural_frequency**2]


def pendulum_tf(
    natural_frequency: float, damping_ratio: float, gain: float = 1.0
) -> ct.TransferFunction:
    """Linearized pendulum ``gain / (s^2 + 2 zeta omega_n s + omega_n^2)``.

    Parameters
    ----------
    natural_frequency : float
        Undamped natural frequency ``omega_n = sqrt(g/l)`` (rad/s).
    damping_ratio : float
        ``zeta = b / (2 m l^2 omega_n)`` (dimensionless).
    gain : float
        Numerator ``k1 = 1/(m l^2)``; the report leaves it unknown (default 1).

    Returns
    -------
    control.TransferFunction
        Input ``tau``, output ``theta`` (rad).
    """
    return ct.tf(
        [gain],
        _pendulum_denominator(natural_frequency, damping_ratio),
        inputs="tau",
        outputs="theta",
        name="pendulum",
    )


def servo_tf(servo_gain: float, servo_beta: float, servo_alpha: float) -> ct.TransferFunction:
    """Two-pole servo model ``gamma / (s^2 + beta s + alpha)`` (report §2.3.1).

    Parameters
    ----------
    servo_gain : float
        ``gamma`` (1/s^2).
    servo_beta : float
        ``beta`` (1/s).
    servo_alpha : float
        ``alpha`` (1/s^2).

    Returns
    -------
    control.TransferFunction
        Input ``u`` (rad), output ``phi`` (rad).
    """
    return ct.tf(
        [servo_gain], [1.0, servo_beta, servo_alpha], inputs="u", outputs="phi", name="servo"
    )


def critically_damped_servo_tf(servo_gain: float, servo_pole: float) -> ct.TransferFunction:
    """Critically damped servo ``gamma / (s - p)^2``.

    Parameters
    ----------
    servo_gain : float
        ``gamma`` (1/s^2).
    servo_pole : float
        The double pole ``p`` (rad/s), negative.

    Returns
    -------
    control.TransferFunction
        Input ``u`` (rad), output ``phi`` (rad).
    """
    if servo_pole >= 0:
        raise ValueError(f"the servo pole must be negative (stable), got {servo_pole:g} rad/s")
    return servo_tf(servo_gain, -2.0 * servo_pole, servo_pole**2)


def full_plant_tf(
    plant_gain: float,
    servo_gain: float,
    servo_pole: float,
    natural_frequency: float,
    damping_ratio: float,
) -> ct.TransferFunction:
    """Full plant ``G(s) = K gamma s^2 / ((s - p)^2 (s^2 + a1 s + a0))`` (report §2.4.1).

    Parameters
    ----------
    plant_gain : float
        ``K = k1 k2``: pendulum angular acceleration per arm angular
        acceleration (dimensionless; negative for this rig).
    servo_gain : float
        ``gamma`` (1/s^2).
    servo_pole : float
        Double servo pole ``p`` (rad/s, negative).
    natural_frequency : float
        Pendulum ``omega_n`` (rad/s).
    damping_ratio : float
        Pendulum ``zeta``.

    Returns
    -------
    control.TransferFunction
        Input ``u`` (rad), output ``theta`` (rad).
    """
    servo = critically_damped_servo_tf(servo_gain, servo_pole)
    num = plant_gain * servo_gain * np.array([1.0, 0.0, 0.0])
    den = np.polymul(servo.den[0][0], _pendulum_denominator(natural_frequency, damping_ratio))
    return ct.tf(num, den, inputs="u", outputs="theta", name="plant")


def full_plant_ss(
    plant_gain: float,
    servo_gain: float,
    servo_pole: float,
    natural_frequency: float,
    damping_ratio: float,
) -> ct.StateSpace:
    """Four-state model of report §2.4.2 with states ``[theta, theta_dot, phi, phi_dot]``.

    The pendulum is driven by the arm's angular acceleration,
    ``theta_ddot = -a0 theta - a1 theta_dot + K phi_ddot`` with
    ``phi_ddot = -alpha phi - beta phi_dot + gamma u``, ``beta = -2p`` and
    ``alpha = p^2``, which gives::

        A = [[0,   1,   0,        0      ],
             [-a0, -a1, -K alpha, -K beta],
             [0,   0,   0,        1      ],
             [0,   0,   -alpha,   -beta  ]]
        B = [0, K gamma, 0, gamma]^T,  C = [1, 0, 0, 0]

    Parameters
    ----------
    plant_gain, servo_gain, servo_pole, natural_frequency, damping_ratio : float
        As for :func:`full_plant_tf`.

    Returns
    -------
    control.StateSpace
        Input ``u`` (rad), output ``theta`` (rad); ``phi`` is the third state.
    """
    if servo_pole >= 0:
        raise ValueError(f"the servo pole must be negative (stable), got {servo_pole:g} rad/s")
    K, g = plant_gain, servo_gain
    b, a = -2.0 * servo_pole, servo_pole**2
    _, a1, a0 = _pendulum_denominator(natural_frequency, damping_ratio)
    A = [
        [0.0, 1.0, 0.0, 0.0],
        [-a0, -a1, -K * a, -K * b],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, -a, -b],
    ]
    B = [[0.0], [K * g], [0.0], [g]]
    C = [[1.0, 0.0, 0.0, 0.0]]
    return ct.ss(
        A,
        B,
        C,
        [[0.0]],
        inputs="u",
        outputs="theta",
        states=["theta", "theta_dot", "phi", "phi_dot"],
        name="plant",
    )


def pendulum_period_ratio(amplitude: float) -> float:
    """Period of the undamped nonlinear pendulum over the linear one, at a swing amplitude.

    ``T / T0 = 2 K(sin^2(amplitude / 2)) / pi`` with ``K`` the complete
    elliptic integral of the first kind (parameter ``m = k^2``).

    Parameters
    ----------
    amplitude : float
        Swing amplitude (rad).

    Returns
    -------
    float
        ``T / T0`` (dimensionless, at least 1).
    """
    return float(2.0 * ellipk(np.sin(amplitude / 2.0) ** 2) / np.pi)
