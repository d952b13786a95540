"""Linear models of the servo-pendulum, as python-control objects.

Notation follows the lab report (§2.2–2.4):

* pendulum: ``Theta(s)/Tau(s) = k1 / (s^2 + a1 s + a0)`` with
  ``a1 = 2 zeta omega_n`` (1/s) and ``a0 = omega_n^2`` (rad^2/s^2);
* servo: ``Phi(s)/U(s) = gamma / (s^2 + beta s + alpha)``; the critically
  damped model is ``gamma / (s - p)^2`` with a double pole ``p < 0`` (rad/s);
* full plant: ``G(s) = Theta(s)/U(s) = K gamma s^2 / ((s - p)^2 (s^2 + a1 s + a0))``
  where ``K = k1 k2`` couples the arm's angular acceleration to the pendulum.
"""

from __future__ import annotations

import control as ct
import numpy as np

__all__ = [
    "second_order_poles",
    "poles_to_natural_frequency",
    "pendulum_tf",
    "servo_tf",
    "critically_damped_servo_tf",
    "full_plant_tf",
    "full_plant_ss",
    "pendulum_period_ratio",
    "pendulum_linearization",
]


def second_order_poles(natural_frequency: float, damping_ratio: float) -> np.ndarray:
    """Poles of ``s^2 + 2 zeta omega_n s + omega_n^2`` (rad/s), upper one first."""
    return np.roots([1.0, 2.0 * damping_ratio * natural_frequency, natural_frequency**2]).astype(complex)


def poles_to_natural_frequency(poles) -> tuple[float, float]:
    """Natural frequency (rad/s) and damping ratio of a pair of poles.

    For a complex pair ``-sigma +/- j omega_d``: ``omega_n = |p|`` and
    ``zeta = sigma / omega_n``. For two real poles the same formulas apply to
    the product and sum (``omega_n^2 = p1 p2``, ``2 zeta omega_n = -(p1 + p2)``).
    """
    p = np.asarray(poles, dtype=complex)
    if p.shape != (2,):
        raise ValueError(f"expected two poles, got {p.shape}")
    product = float(np.real(p[0] * p[1]))
    total = float(np.real(p[0] + p[1]))
    if product <= 0:
        raise ValueError("poles do not form a second-order system with positive omega_n^2")
    natural_frequency = float(np.sqrt(product))
    return natural_frequency, -total / (2.0 * natural_frequency)


def pendulum_tf(natural_frequency: float, damping_ratio: float, gain: float = 1.0) -> ct.TransferFunction:
    """Linearized pendulum ``gain / (s^2 + 2 zeta omega_n s + omega_n^2)``.

    Parameters
    ----------
    natural_frequency : float
        Undamped natural frequency ``omega_n = sqrt(g/l)`` (rad/s).
    damping_ratio : float
        ``zeta = b / (2 m l^2 omega_n)`` (dimensionless).
    gain : float
        Numerator ``k1 = 1/(m l^2)``; the report leaves it unknown (default 1).
    """
    return ct.tf([gain], [1.0, 2.0 * damping_ratio * natural_frequency, natural_frequency**2],
                 inputs="tau", outputs="theta", name="pendulum")


def servo_tf(gain: float, beta: float, alpha: float) -> ct.TransferFunction:
    """Two-pole servo model ``gamma / (s^2 + beta s + alpha)`` (report §2.3.1)."""
    return ct.tf([gain], [1.0, beta, alpha], inputs="u", outputs="phi", name="servo")


def critically_damped_servo_tf(gain: float, pole: float) -> ct.TransferFunction:
    """Critically damped servo ``gamma / (s - p)^2`` with double pole ``p < 0`` (rad/s)."""
    if pole >= 0:
        raise ValueError(f"the servo pole must be negative (stable), got {pole:g} rad/s")
    return servo_tf(gain, -2.0 * pole, pole**2)


def full_plant_tf(
    plant_gain: float,
    servo_gain: float,
    servo_pole: float,
    pendulum_a1: float,
    pendulum_a0: float,
) -> ct.TransferFunction:
    """Full plant ``G(s) = K gamma s^2 / ((s - p)^2 (s^2 + a1 s + a0))`` (report §2.4.1).

    Parameters
    ----------
    plant_gain : float
        ``K = k1 k2``: pendulum angular acceleration per arm angular
        acceleration (dimensionless; negative for this rig).
    servo_gain : float
        ``gamma`` (rad/s^2 per rad).
    servo_pole : float
        Double servo pole ``p`` (rad/s, negative).
    pendulum_a1, pendulum_a0 : float
        Pendulum denominator coefficients (1/s and 1/s^2).
    """
    servo = critically_damped_servo_tf(servo_gain, servo_pole)
    num = plant_gain * servo_gain * np.array([1.0, 0.0, 0.0])
    den = np.polymul(servo.den[0][0], [1.0, pendulum_a1, pendulum_a0])
    return ct.tf(num, den, inputs="u", outputs="theta", name="plant")


def full_plant_ss(
    plant_gain: float,
    servo_gain: float,
    servo_beta: float,
    servo_alpha: float,
    pendulum_a1: float,
    pendulum_a0: float,
) -> ct.StateSpace:
    """Four-state model of report §2.4.2 with states ``[theta, theta_dot, phi, phi_dot]``.

    The pendulum is driven by the arm's angular acceleration,
    ``theta_ddot = -a0 theta - a1 theta_dot + K phi_ddot`` with
    ``phi_ddot = -alpha phi - beta phi_dot + gamma u``, which gives::

        A = [[0,   1,   0,       0      ],
             [-a0, -a1, -K alpha, -K beta],
             [0,   0,   0,       1      ],
             [0,   0,   -alpha,  -beta  ]]
        B = [0, K gamma, 0, gamma]^T,  C = [1, 0, 0, 0]

    The output is ``theta`` (rad); ``phi`` is the third state.
    """
    K, g, b, a = plant_gain, servo_gain, servo_beta, servo_alpha
    A = [[0.0, 1.0, 0.0, 0.0],
         [-pendulum_a0, -pendulum_a1, -K * a, -K * b],
         [0.0, 0.0, 0.0, 1.0],
         [0.0, 0.0, -a, -b]]
    B = [[0.0], [K * g], [0.0], [g]]
    C = [[1.0, 0.0, 0.0, 0.0]]
    return ct.ss(A, B, C, [[0.0]], inputs="u", outputs="theta",
                 states=["theta", "theta_dot", "phi", "phi_dot"], name="plant")


def pendulum_period_ratio(amplitude: float) -> float:
    """Period of the undamped nonlinear pendulum over the linear one, at swing ``amplitude`` (rad).

    ``T / T0 = 2 K(sin^2(amplitude / 2)) / pi`` with ``K`` the complete elliptic
    integral of the first kind (parameter ``m = k^2``).
    """
    from scipy.special import ellipk

    return float(2.0 * ellipk(np.sin(amplitude / 2.0) ** 2) / np.pi)


def pendulum_linearization() -> dict:
    """Derive the linearized pendulum of report §2.2 with sympy.

    Starting from ``I theta'' + b theta' + m g l sin(theta) = tau`` with
    ``I = m l^2``, replace ``sin(theta)`` by its first-order Taylor polynomial
    about ``theta = 0`` and take the Laplace transform with zero initial
    conditions.

    Returns
    -------
    dict
        ``"nonlinear"`` and ``"linear"`` (sympy equations), ``"A"``, ``"B"``
        (state matrices for ``x = [theta, theta']``), ``"state_equation"``
        (``x' = A x + B tau``, unevaluated for display) and
        ``"transfer_function"`` (the equation ``Theta(s)/Tau(s) = ...``).
    """
    import sympy as sp

    t, s = sp.symbols("t s")
    m, l, g, b = sp.symbols("m l g b", positive=True)
    theta = sp.Function("theta")(t)
    tau = sp.Function("tau")(t)
    inertia = m * l**2
    nonlinear = sp.Eq(inertia * theta.diff(t, 2) + b * theta.diff(t) + m * g * l * sp.sin(theta), tau)
    x = sp.Symbol("x")
    sine_first_order = sp.series(sp.sin(x), x, 0, 2).removeO().subs(x, theta)
    linear = sp.Eq(nonlinear.lhs.subs(sp.sin(theta), sine_first_order), tau)
    acceleration = sp.solve(linear, theta.diff(t, 2))[0]
    A = sp.Matrix([[0, 1], [sp.diff(acceleration, theta), sp.diff(acceleration, theta.diff(t))]])
    B = sp.Matrix([[0], [sp.diff(acceleration, tau)]])
    Theta, Tau = sp.symbols("Theta Tau")
    laplace = linear.lhs.subs({theta.diff(t, 2): s**2 * Theta, theta.diff(t): s * Theta}).subs(theta, Theta)
    transfer = sp.solve(sp.Eq(laplace, Tau), Theta)[0] / Tau
    # Written as the report does: (1/(m l^2)) / (s^2 + b/(m l^2) s + g/l).
    denominator = sp.expand(sp.cancel(1 / (transfer * inertia)))
    assert sp.simplify(transfer - 1 / (inertia * denominator)) == 0
    transfer = sp.UnevaluatedExpr(1 / inertia) / denominator
    x_vector = sp.Matrix([theta, theta.diff(t)])
    state_equation = sp.Eq(x_vector.diff(t), sp.MatAdd(sp.MatMul(A, x_vector, evaluate=False),
                                                        sp.MatMul(B, sp.Matrix([tau]), evaluate=False),
                                                        evaluate=False), evaluate=False)
    return {"nonlinear": nonlinear, "linear": linear, "A": A, "B": B, "state_equation": state_equation,
            "transfer_function": sp.Eq(sp.Symbol(r"\frac{\Theta(s)}{T_{ext}(s)}"), transfer, evaluate=False)}
