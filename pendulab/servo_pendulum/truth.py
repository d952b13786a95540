"""The documented "truth" of the servo-pendulum rig: the nonlinear model behind ``data/``.

The lab report's measurements are not public. The recordings shipped in
``data/`` are simulated from the nonlinear model below, with the effects the
report describes and its linear model leaves out:

* **amplitude-dependent damping** of the pendulum (aerodynamic drag
  ``c |theta_dot| theta_dot`` on top of a small viscous term), so small
  residual oscillations outlast the linear model's prediction (report §2.2.2);
* the **gravity nonlinearity** ``sin(theta)``;
* a **servo dead time that changes from step to step**, at most 0.06 s
  (report §2.4.3);
* **CW/CCW asymmetry** of the servo from the elastic band: moves towards
  positive ``phi`` (counter-clockwise) are faster and travel further
  (report §2.3.2);
* **sensor effects**: the IMU angle is a complementary filter of a noisy gyro
  and a noisy accelerometer angle, and the potentiometer is noisy and
  quantized by a 10-bit converter (:mod:`pendulab.sensors`).

For free swings of other pendulums (not the recordings in ``data/``, whose
defaults leave them unchanged) the truth also has **dry (Coulomb) friction**
``mu sgn(theta_dot)`` with true stick-slip (:func:`free_swing`), an optional
**encoder** instead of the IMU (:class:`pendulab.sensors.Encoder`), and, in
:class:`~pendulab.servo_pendulum.experiments.Experiment`, a release before the
recording starts and release angles up to the inverted position.

The constants were calibrated once so that the report's own methods, applied
to these recordings, give approximately the report's published numbers: a
match of those methods with the report is therefore *by construction*. The
experiments run on this model are in
:mod:`pendulab.servo_pendulum.experiments`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import solve_ivp

from ..sensors import Encoder, Imu, Potentiometer

__all__ = [
    "PendulumTruth",
    "ServoTruth",
    "REFERENCE_IMU",
    "REFERENCE_POTENTIOMETER",
    "TruthModel",
    "REFERENCE_TRUTH",
    "noiseless",
    "dynamics",
    "COULOMB_SMOOTHING",
    "free_swing",
]

#: Velocity scale (rad/s) of the smooth sign ``tanh(theta_dot / scale)`` that
#: :func:`dynamics` gives dry friction in forced experiments; a free swing
#: (:func:`free_swing`) uses the exact sign with stick-slip instead.
COULOMB_SMOOTHING = 1e-3


@dataclass(frozen=True)
class PendulumTruth:
    """The pendulum: a nonlinear, lightly and quadratically damped pendulum on the servo arm.

    Its equation of motion is::

        theta_ddot = -wn^2 sin(theta) - 2 zeta wn theta_dot
                     - c |theta_dot| theta_dot + K phi_ddot cos(theta)

    Attributes
    ----------
    natural_frequency : float
        ``omega_n = sqrt(g / l)`` of the linearized pendulum (rad/s).
    damping_ratio : float
        Viscous part of the damping (dimensionless).
    quadratic_drag : float
        Aerodynamic drag coefficient ``c`` (1/rad). Its equivalent damping
        ratio at swing amplitude ``A`` is ``4 c A / (3 pi)``, so large swings
        are damped more than small ones.
    coulomb_friction : float
        Dry friction ``mu`` (rad/s^2): a torque per unit inertia ``mu sgn(theta_dot)``
        opposing the motion, which also holds the pendulum still wherever
        ``omega_n^2 |sin(theta)| <= mu`` (stick-slip). A swing loses
        ``4 mu / omega_n^2`` of amplitude per cycle (small amplitude). 0 (the
        default, and the rig's) leaves every equation as without it.
    """

    natural_frequency: float = 7.905
    damping_ratio: float = 0.0105
    quadratic_drag: float = 0.13
    coulomb_friction: float = 0.0

    def equivalent_damping_ratio(self, amplitude: float) -> float:
        """Damping ratio of the linear model with the same energy loss per cycle at ``amplitude``.

        Parameters
        ----------
        amplitude : float
            Swing amplitude ``A`` (rad).

        Returns
        -------
        float
            ``zeta + 4 c A / (3 pi)`` (dimensionless).
        """
        return self.damping_ratio + 4.0 * self.quadratic_drag * amplitude / (3.0 * np.pi)


@dataclass(frozen=True)
class ServoTruth:
    """The servo arm: a second-order position loop with a dead time.

    Its equation of motion is
    ``phi_ddot = wn^2 (g u(t - tau) - phi) - 2 zeta wn phi_dot``. The
    parameters depend on the direction of the move (the elastic band).

    Attributes
    ----------
    pole_ccw, pole_cw : float
        ``-omega_n`` for moves towards positive / negative ``phi`` (rad/s).
    dc_gain_ccw, dc_gain_cw : float
        Final ``phi / u`` for those moves (dimensionless, rad per rad).
    damping_ratio : float
        ``zeta`` (dimensionless); 1 for a critically damped servo.
    """

    pole_ccw: float = -15.4
    pole_cw: float = -13.9
    dc_gain_ccw: float = 1.135
    dc_gain_cw: float = 1.10
    damping_ratio: float = 1.0

    def parameters(self, direction: float) -> tuple[float, float]:
        """``(omega_n, dc_gain)`` for a move of sign ``direction``.

        Parameters
        ----------
        direction : float
            Sign of the move: ``>= 0`` towards positive ``phi``
            (counter-clockwise), negative towards negative ``phi``.

        Returns
        -------
        omega_n : float
            Natural frequency of the servo for this move (rad/s).
        dc_gain : float
            Final ``phi / u`` for this move (dimensionless).
        """
        if direction >= 0:
            return -self.pole_ccw, self.dc_gain_ccw
        return -self.pole_cw, self.dc_gain_cw


#: The rig's IMU: a complementary filter (a = 0.98) of a noisy accelerometer angle and gyro.
REFERENCE_IMU = Imu(accelerometer_noise=0.004, gyro_noise=0.001)

#: The arm's potentiometer: noise, then a 10-bit converter over 300 degrees of travel.
REFERENCE_POTENTIOMETER = Potentiometer(noise=0.0015, resolution=float(np.deg2rad(300.0)) / 1024)


@dataclass(frozen=True)
class TruthModel:
    """Everything needed to synthesize recordings.

    Attributes
    ----------
    pendulum : PendulumTruth
        The pendulum.
    servo : ServoTruth
        The servo arm.
    imu : pendulab.sensors.Imu
        The pendulum-angle sensor.
    potentiometer : pendulab.sensors.Potentiometer
        The arm-angle sensor.
    plant_gain : float
        ``K``: pendulum angular acceleration per arm angular acceleration
        (minus the arm radius over the pendulum length, dimensionless).
    sample_time : float
        Ts (s).
    seed : int
        Base seed; each experiment adds its own index.
    encoder : pendulab.sensors.Encoder or None
        If set, a free response's angle is read by this encoder instead of
        the IMU (the reference rig has none).
    """

    pendulum: PendulumTruth = field(default_factory=PendulumTruth)
    servo: ServoTruth = field(default_factory=ServoTruth)
    imu: Imu = REFERENCE_IMU
    potentiometer: Potentiometer = REFERENCE_POTENTIOMETER
    plant_gain: float = -0.92
    sample_time: float = 0.01
    seed: int = 20240901
    encoder: Encoder | None = None


#: The truth model behind ``data/``.
REFERENCE_TRUTH = TruthModel()


def noiseless(truth: TruthModel, **changes) -> TruthModel:
    """The same truth with ideal sensors (no noise, no filter, no quantization).

    Parameters
    ----------
    truth : TruthModel
        The model to copy.
    **changes
        Fields of the result to replace, e.g. ``sample_time=0.005``.

    Returns
    -------
    TruthModel
        A copy of ``truth`` with a noiseless, unfiltered IMU and an ideal
        potentiometer, and ``changes`` applied.
    """
    return replace(
        truth,
        imu=Imu(complementary_filter=False),
        potentiometer=Potentiometer(),
        **changes,
    )


def dynamics(truth: TruthModel, omega: float, dc_gain: float, command: float):
    """Right-hand side of the truth model for a held servo command.

    States are ``[theta, theta_dot, phi, phi_dot]`` (rad, rad/s):
    ``phi_ddot = omega^2 (dc_gain u - phi) - 2 zeta omega phi_dot`` and
    ``theta_ddot = -wn^2 sin(theta) - 2 zeta wn theta_dot - c |theta_dot| theta_dot
    + K phi_ddot cos(theta)``.

    Parameters
    ----------
    truth : TruthModel
        The model.
    omega : float
        Servo natural frequency for this move (rad/s).
    dc_gain : float
        Servo final angle per unit command for this move (dimensionless).
    command : float
        The servo command ``u`` (rad), held.

    Returns
    -------
    callable
        ``rhs(t, x)`` for :func:`scipy.integrate.solve_ivp`.
    """
    p, s = truth.pendulum, truth.servo
    wn = p.natural_frequency

    def rhs(_t, x):
        theta, rate, phi, phi_rate = x
        arm_acceleration = (
            omega**2 * (dc_gain * command - phi) - 2.0 * s.damping_ratio * omega * phi_rate
        )
        acceleration = (
            -(wn**2) * np.sin(theta)
            - 2.0 * p.damping_ratio * wn * rate
            - p.quadratic_drag * abs(rate) * rate
            + truth.plant_gain * arm_acceleration * np.cos(theta)
        )
        if p.coulomb_friction > 0:
            acceleration -= p.coulomb_friction * np.tanh(rate / COULOMB_SMOOTHING)
        return [rate, acceleration, phi_rate, arm_acceleration]

    return rhs


def free_swing(pendulum: PendulumTruth, angle: float, times) -> tuple[np.ndarray, np.ndarray]:
    """The exact free swing of the truth pendulum released at rest, with stick-slip dry friction.

    Between reversals the friction's sign is constant, so each swing is a
    smooth ODE, integrated by :func:`scipy.integrate.solve_ivp` (DOP853,
    ``rtol = 1e-10``) up to the event ``theta_dot = 0``. At a reversal the
    pendulum sticks for good if gravity cannot overcome the dry friction,
    ``omega_n^2 |sin(theta)| <= mu``, and otherwise sets off the other way.
    With ``mu = 0`` it is the smooth pendulum of :func:`dynamics` (servo at rest).

    Parameters
    ----------
    pendulum : PendulumTruth
        The pendulum.
    angle : float
        Release angle (rad), from the hanging rest; ``|angle| < pi``.
    times : array_like
        Non-decreasing times since the release (s), all ``>= 0``.

    Returns
    -------
    theta : numpy.ndarray
        Angle at ``times`` (rad).
    rate : numpy.ndarray
        Angular velocity at ``times`` (rad/s).

    Raises
    ------
    ValueError
        If ``|angle| >= pi`` or the times are negative or decreasing.
    """
    times = np.asarray(times, dtype=float)
    if not abs(angle) < np.pi:
        raise ValueError(f"release angle must be inside (-pi, pi) rad, got {angle:g}")
    if len(times) and (times[0] < 0 or np.any(np.diff(times) < 0)):
        raise ValueError("free-swing times must be non-negative and non-decreasing")
    wn2 = pendulum.natural_frequency**2
    b = 2.0 * pendulum.damping_ratio * pendulum.natural_frequency
    c, mu = pendulum.quadratic_drag, pendulum.coulomb_friction
    theta, rate = np.empty(len(times)), np.empty(len(times))
    start, state, done = 0.0, np.array([float(angle), 0.0]), 0
    end = float(times[-1]) if len(times) else 0.0
    while done < len(times):
        gravity = -wn2 * np.sin(state[0])
        if state[1] == 0.0 and abs(gravity) <= mu:  # stuck for good
            theta[done:], rate[done:] = state[0], 0.0
            break
        direction = np.sign(state[1]) if state[1] != 0.0 else np.sign(gravity)

        def rhs(_t, x, direction=direction):
            return [x[1], -wn2 * np.sin(x[0]) - b * x[1] - c * abs(x[1]) * x[1] - mu * direction]

        def reversal(_t, x):
            return x[1]

        reversal.terminal = mu > 0
        reversal.direction = -direction
        inside = times[done:]
        solution = solve_ivp(
            rhs,
            (start, max(end, start)),
            state,
            method="DOP853",
            rtol=1e-10,
            atol=1e-12,
            dense_output=True,
            events=reversal if mu > 0 else None,
        )
        stop = float(solution.t[-1])
        count = int(np.searchsorted(inside, stop, side="right"))
        if count:
            theta[done : done + count], rate[done : done + count] = solution.sol(inside[:count])
        done += count
        if mu > 0 and solution.status == 1:
            state = np.array([float(solution.y_events[0][0][0]), 0.0])
            start = float(solution.t_events[0][0])
        else:
            break
    return theta, rate
