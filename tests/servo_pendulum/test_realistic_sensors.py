"""Identification accuracy with realistic sensors, on truths that differ from the report's.

The recordings are synthesized as the shipped data are, but on two other rigs: the pendulum
angle comes through a complementary-filter IMU (noisy gyro and accelerometer), the arm angle
through a noisy potentiometer quantized by its converter, the servo is asymmetric (its pole and
DC gain depend on the direction of the move) and the pendulum feels aerodynamic drag. Nothing
here was calibrated to the estimators, so agreement is evidence of accuracy.

Each tolerance is about three times the largest error measured over the 2 truths x 2 seeds,
stated next to it.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import to_recording

from pendulab.identification import fit_critically_damped_step
from pendulab.sensors import Imu, Potentiometer
from pendulab.servo_pendulum import identify_pendulum, identify_plant, identify_servo
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.truth import PendulumTruth, ServoTruth, TruthModel

TRUTHS = {
    # A slow pendulum with strong drag, a slow servo, 10-bit converter, sampled at 50 Hz.
    "slow": TruthModel(
        pendulum=PendulumTruth(5.5, 0.02, quadratic_drag=0.25),
        servo=ServoTruth(pole_ccw=-11.0, pole_cw=-9.5, dc_gain_ccw=1.05, dc_gain_cw=0.97),
        imu=Imu(accelerometer_noise=0.004, gyro_noise=0.001, filter_coefficient=0.98),
        potentiometer=Potentiometer(noise=0.0015, resolution=float(np.deg2rad(300.0)) / 1024),
        plant_gain=-0.75,
        sample_time=0.02,
        seed=1,
    ),
    # A fast, lightly damped pendulum, a fast servo faster clockwise, 12-bit converter, 100 Hz.
    "fast": TruthModel(
        pendulum=PendulumTruth(9.5, 0.008, quadratic_drag=0.08),
        servo=ServoTruth(pole_ccw=-19.0, pole_cw=-16.5, dc_gain_ccw=0.92, dc_gain_cw=0.96),
        imu=Imu(accelerometer_noise=0.006, gyro_noise=0.002, filter_coefficient=0.95),
        potentiometer=Potentiometer(noise=0.001, resolution=float(np.deg2rad(270.0)) / 4096),
        plant_gain=-1.1,
        sample_time=0.01,
        seed=2,
    ),
}
SEEDS = (100, 200)
#: (command, dead time) of the servo steps and of the full-plant steps: both directions.
SERVO_STEPS = [(np.pi / 6, 0.043), (-np.pi / 6, 0.031), (np.pi / 9, 0.052), (-np.pi / 9, 0.024)]
PLANT_STEPS = [(0.1, 0.037), (-0.1, 0.049), (0.15, 0.028), (-0.15, 0.055)]
CASES = [(name, seed) for name in TRUTHS for seed in SEEDS]


def _recordings(truth, kind, steps, duration, seed):
    recordings = []
    for i, (command, delay) in enumerate(steps):
        experiment = Experiment(f"{kind}{i}", kind, duration, command=command, delay=delay)
        frame = simulate_experiment(truth, experiment, seed=seed + i)
        recordings.append(to_recording(frame, f"{kind}{i}", kind))
    return recordings


@pytest.fixture(scope="module")
def rigs():
    """Every recording and estimate, made once per (truth, seed)."""
    results = {}
    for name, seed in CASES:
        truth = TRUTHS[name]
        servo_recordings = _recordings(truth, "servo", SERVO_STEPS, 3.0, seed)
        free = simulate_experiment(
            truth, Experiment("free", "pendulum", 20.0, initial_angle=0.2), seed=seed + 10
        )
        pendulum = identify_pendulum(to_recording(free, "free", "pendulum"))
        servo = identify_servo(servo_recordings)
        plant = identify_plant(
            _recordings(truth, "plant", PLANT_STEPS, 8.0, seed + 20),
            servo.gain,
            servo.pole,
            pendulum.natural_frequency,
            pendulum.damping_ratio,
            fit_pendulum_damping=True,
        )
        results[name, seed] = {
            "truth": truth,
            "steps": [fit_critically_damped_step(r) for r in servo_recordings],
            "pendulum": pendulum,
            "plant": plant,
        }
    return results


@pytest.mark.parametrize("name, seed", CASES)
def test_servo_pole_gain_and_delay_for_each_direction(rigs, name, seed):
    rig = rigs[name, seed]
    for (command, delay), fit in zip(SERVO_STEPS, rig["steps"], strict=True):
        omega, dc_gain = rig["truth"].servo.parameters(command)
        # The fit of each step finds the pole and gain of that step's direction.
        assert fit.pole == pytest.approx(-omega, rel=0.04)  # measured 1.3 %
        assert fit.dc_gain == pytest.approx(dc_gain, rel=0.0035)  # measured 0.11 %
        assert fit.delay == pytest.approx(delay, abs=0.0075)  # measured 2.4 ms (Ts = 20 ms)


@pytest.mark.parametrize("name, seed", CASES)
def test_pendulum_natural_frequency_through_the_imu(rigs, name, seed):
    rig = rigs[name, seed]
    wn = rig["truth"].pendulum.natural_frequency
    assert rig["pendulum"].natural_frequency == pytest.approx(wn, rel=1.1e-3)  # measured 0.036 %


@pytest.mark.parametrize("name, seed", CASES)
def test_plant_gain_with_the_damping_refitted(rigs, name, seed):
    # The chain of the book: averaged (symmetric) servo model, damped-sinusoid pendulum, damping
    # refitted on the steps. The averaging over an asymmetric servo is most of the error.
    rig = rigs[name, seed]
    assert rig["plant"].plant_gain == pytest.approx(rig["truth"].plant_gain, rel=0.1)  # 3.3 %
    # With drag, the damping that fits the steps exceeds the viscous part alone.
    assert rig["plant"].damping_ratio > rig["truth"].pendulum.damping_ratio
