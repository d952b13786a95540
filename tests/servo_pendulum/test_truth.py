"""The truth model of the rig (:mod:`pendulab.servo_pendulum.truth`): its parameters and its
equations.

The equations are checked against the linear four-state model of the report at small angles,
and the documented equivalent damping ratio of the drag against the energy it removes per cycle.
"""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.sensors import Imu, Potentiometer
from pendulab.servo_pendulum.models import full_plant_ss
from pendulab.servo_pendulum.truth import (
    REFERENCE_IMU,
    REFERENCE_POTENTIOMETER,
    REFERENCE_TRUTH,
    PendulumTruth,
    ServoTruth,
    TruthModel,
    dynamics,
    noiseless,
)


@pytest.mark.parametrize("amplitude", [0.05, 0.3])
def test_equivalent_damping_ratio_removes_the_same_energy_per_cycle(amplitude):
    # Over one cycle of theta = A cos(w t), the drag c |v| v removes int c |v| v^2 dt and a viscous
    # 2 zeta w v removes int 2 zeta w v^2 dt: the equivalent zeta equates them (numerical
    # quadrature).
    p = PendulumTruth(natural_frequency=5.0, damping_ratio=0.01, quadratic_drag=0.3)
    w = p.natural_frequency
    t = np.linspace(0.0, 2 * np.pi / w, 200001)
    v = -amplitude * w * np.sin(w * t)
    drag_loss = np.trapezoid(p.quadratic_drag * np.abs(v) * v**2, t)
    viscous_loss_per_zeta = np.trapezoid(2 * w * v**2, t)
    expected = p.damping_ratio + drag_loss / viscous_loss_per_zeta
    assert p.equivalent_damping_ratio(amplitude) == pytest.approx(expected, rel=1e-8)
    assert p.equivalent_damping_ratio(0.0) == p.damping_ratio


def test_asymmetric_servo_uses_direction():
    s = ServoTruth(pole_ccw=-11.0, pole_cw=-9.0, dc_gain_ccw=1.05, dc_gain_cw=0.97)
    assert s.parameters(+0.1) == (11.0, 1.05)
    assert s.parameters(-0.1) == (9.0, 0.97)
    assert s.parameters(0.0) == (11.0, 1.05)  # no move counts as counter-clockwise


def test_reference_truth_uses_the_reference_sensors():
    assert REFERENCE_TRUTH.imu == REFERENCE_IMU
    assert REFERENCE_TRUTH.potentiometer == REFERENCE_POTENTIOMETER
    assert REFERENCE_IMU.complementary_filter and REFERENCE_IMU.accelerometer_noise > 0
    # A 10-bit converter over 300 degrees.
    assert REFERENCE_POTENTIOMETER.resolution == pytest.approx(np.deg2rad(300.0) / 1024, rel=1e-15)


def test_noiseless_keeps_the_dynamics_and_idealizes_the_sensors():
    ideal = noiseless(REFERENCE_TRUTH, sample_time=0.005)
    assert ideal.pendulum == REFERENCE_TRUTH.pendulum
    assert ideal.servo == REFERENCE_TRUTH.servo
    assert ideal.plant_gain == REFERENCE_TRUTH.plant_gain
    assert ideal.sample_time == 0.005
    assert ideal.imu == Imu(complementary_filter=False)
    assert ideal.potentiometer == Potentiometer()


def test_dynamics_at_small_angles_is_the_linear_four_state_model():
    # Without drag and for small angles, sin(theta) = theta and cos(theta) = 1: the right-hand side
    # is A x + B u of the report's model with gamma = dc omega^2 and p = -omega.
    truth = TruthModel(pendulum=PendulumTruth(6.0, 0.03, quadratic_drag=0.0), plant_gain=-0.8)
    omega, dc, u = 12.0, 1.1, 0.3
    linear = full_plant_ss(-0.8, dc * omega**2, -omega, 6.0, 0.03)
    A, B = np.asarray(linear.A), np.asarray(linear.B)[:, 0]
    rhs = dynamics(truth, omega, dc, u)
    rng = np.random.default_rng(0)
    for _ in range(5):
        x = rng.normal(0.0, 1e-4, 4)
        np.testing.assert_allclose(rhs(0.0, x), A @ x + B * u, rtol=1e-7, atol=1e-12)


def test_dynamics_includes_gravity_and_drag_nonlinearities():
    truth = TruthModel(pendulum=PendulumTruth(5.0, 0.0, quadratic_drag=0.2), plant_gain=-0.8)
    rhs = dynamics(truth, 10.0, 1.0, 0.0)
    # At rest at 1 rad with the arm still: theta'' = -wn^2 sin(1).
    assert rhs(0.0, [1.0, 0.0, 0.0, 0.0])[1] == pytest.approx(-25.0 * np.sin(1.0), rel=1e-14)
    # Moving at -2 rad/s through 0: theta'' = -c |v| v = +0.8.
    assert rhs(0.0, [0.0, -2.0, 0.0, 0.0])[1] == pytest.approx(0.8, rel=1e-14)
