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

The constants were calibrated once so that the report's own methods, applied
to these recordings, give approximately the report's published numbers: a
match of those methods with the report is therefore *by construction*. The
experiments run on this model are in
:mod:`pendulab.servo_pendulum.experiments`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..sensors import Imu, Potentiometer

__all__ = [
    "PendulumTruth",
    "ServoTruth",
    "REFERENCE_IMU",
    "REFERENCE_POTENTIOMETER",
    "TruthModel",
    "REFERENCE_TRUTH",
    "noiseless",
    "dynamics",
]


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
    """

    natural_frequency: float = 7.905
    damping_ratio: float = 0.0105
    quadratic_drag: float = 0.13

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
    """

    pendulum: PendulumTruth = field(default_factory=PendulumTruth)
    servo: ServoTruth = field(default_factory=ServoTruth)
    imu: Imu = REFERENCE_IMU
    potentiometer: Potentiometer = REFERENCE_POTENTIOMETER
    plant_gain: float = -0.92
    sample_time: float = 0.01
    seed: int = 20240901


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
        return [rate, acceleration, phi_rate, arm_acceleration]

    return rhs
