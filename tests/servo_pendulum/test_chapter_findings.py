"""The findings chapters 1–3 state about the lab report and about our recordings, each checked
through the package function behind it.

Numbers on the shipped recordings (``data/``) are regression values: they move if the data or
the estimators change, and the chapters' prose must move with them.
"""

from __future__ import annotations

import numpy as np
import pytest

import pendulab
from pendulab import data, published
from pendulab.servo_pendulum import (
    full_plant_tf,
    identify_pendulum,
    identify_plant,
    identify_servo,
)
from pendulab.servo_pendulum.experiments import REFERENCE_EXPERIMENTS
from pendulab.servo_pendulum.identification import settling_time_hypothesis
from pendulab.servo_pendulum.plant_gain import (
    dead_time_errors,
    step_final_value,
    step_oscillation_amplitude,
    zeros_at_origin,
)


@pytest.fixture(scope="module")
def servo():
    paths = sorted(pendulab.DATA_DIR.glob("servo_step_*.csv"))
    return identify_servo([data.load_recording(p, "servo") for p in paths])


@pytest.fixture(scope="module")
def plant(servo):
    pendulum = identify_pendulum(
        data.load_recording(pendulab.data_path("pendulum_free_response.csv"), "pendulum")
    )
    paths = sorted(pendulab.DATA_DIR.glob("plant_step_*.csv"))
    return identify_plant(
        [data.load_recording(p, "plant") for p in paths],
        servo.gain,
        servo.pole,
        pendulum.natural_frequency,
        pendulum.damping_ratio,
        fit_pendulum_damping=True,
    )


# ------------------------------------------------------------------ chapter 1
def test_linear_model_overestimates_the_restoring_torque_by_4_7_percent_at_30_degrees():
    theta = np.deg2rad(30.0)
    assert 100 * (theta / np.sin(theta) - 1) == pytest.approx(4.72, abs=0.005)
    # 4.5 % is the same error relative to the linear torque, not to sin(theta).
    assert 100 * (1 - np.sin(theta) / theta) == pytest.approx(4.51, abs=0.005)


# ------------------------------------------------------------------ chapter 2
def test_report_rule_on_our_recordings_gives_about_minus_9(servo):
    rule = np.mean([s.settling.pole for s in servo.steps])
    assert rule == pytest.approx(-9.07, abs=0.01)


def test_settling_hypothesis_on_our_recordings(servo):
    table = settling_time_hypothesis(servo)
    assert len(table) == 4
    assert np.allclose(
        table.net_settling, table.settling_from_start - table.step_time - table.delay
    )
    mean = table.mean(numeric_only=True)
    # Our recordings settle later than the report's printed 1.3025 s ...
    assert mean.settling_from_start == pytest.approx(1.445, abs=1e-3)
    # ... so the hypothesis, with the report's constant 4, does not give the published pole
    assert mean.rule_pole == pytest.approx(-10.12, abs=0.01)
    assert abs(mean.rule_pole / published.get("servo.pole").value - 1) > 0.25
    # while the exact constant of a double pole gives our critically damped fit.
    assert mean.exact_pole == pytest.approx(mean.fitted_pole, rel=0.01)


# ------------------------------------------------------------------ chapter 3
def test_report_state_space_loses_both_zeros_at_the_origin():
    assert zeros_at_origin(published.lab_report_transfer_function()) == 2
    assert zeros_at_origin(published.lab_report_state_space()) == 0


def test_report_state_space_leaves_the_pendulum_at_minus_12_degrees():
    ss = published.lab_report_state_space()
    u = published.get("steps.large").value  # pi/6
    assert np.rad2deg(step_final_value(ss, u)) == pytest.approx(-12.33, abs=0.01)
    assert step_final_value(ss, 1.0) == pytest.approx(-0.411, abs=5e-4)
    assert step_final_value(published.lab_report_transfer_function(), u) == 0.0


def test_step_final_value_refuses_an_unstable_system():
    import control as ct

    with pytest.raises(ValueError, match="not stable"):
        step_final_value(ct.tf([1.0], [1.0, -1.0]), 1.0)


def test_zeros_at_origin_counts_multiplicity():
    import control as ct

    assert zeros_at_origin(ct.tf([1.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0, 4.0])) == 3
    assert zeros_at_origin(ct.tf([1.0, 2.0], [1.0, 3.0])) == 0


def test_resonant_peak_scales_like_k_over_a1_but_the_step_oscillation_does_not():
    wn, u = 7.88, np.pi / 6
    light, heavy = (full_plant_tf(-0.87, 240.96, -14.68, wn, z) for z in (0.02, 0.04))
    assert abs(light(1j * wn)) / abs(heavy(1j * wn)) == pytest.approx(2.0, rel=0.01)
    ratio = step_oscillation_amplitude(light, u, wn) / step_oscillation_amplitude(heavy, u, wn)
    assert ratio == pytest.approx(1.0, abs=0.03)  # measured 0.982


def test_step_oscillation_amplitude_of_a_plain_second_order():
    import control as ct

    # 1/(s^2 + 1) after a unit step: 1 - cos t, an oscillation of amplitude 1 (zeta -> 0).
    system = ct.tf([1.0], [1.0, 2e-6, 1.0])
    assert step_oscillation_amplitude(system, 1.0, 1.0) == pytest.approx(1.0, rel=1e-5)


def test_plant_dead_time_errors_against_the_truth(plant):
    truth = {e.name: e.delay for e in REFERENCE_EXPERIMENTS}
    errors = dead_time_errors(plant, truth)
    assert len(errors) == 4
    assert np.allclose(errors.error, errors.fitted - errors.true)
    assert 1000 * errors.error.abs().max() == pytest.approx(12.0, abs=0.1)
    with pytest.raises(KeyError, match="no known dead time"):
        dead_time_errors(plant, {})


def test_table1_errors_of_our_model_range_from_3_9_to_8_7_percent(plant):
    errors = plant.table().iloc[:, -1]
    assert errors.min() == pytest.approx(3.93, abs=0.01)
    assert errors.max() == pytest.approx(8.67, abs=0.01)
