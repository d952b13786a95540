"""Servo tables (:mod:`pendulab.servo_pendulum.servo_tables`) on the shipped recordings.

The recordings are synthetic, so each step's true dead time is known
(:data:`pendulab.servo_pendulum.experiments.REFERENCE_EXPERIMENTS`), independently of the
fit: a row labelled with the wrong step would miss it by the spacing of the true dead times
(at least 7 ms), far beyond the fit's error. The fit tables are checked against the fitted
models through python-control (poles, DC gain, step_info's overshoot), and the hypothesis
table against its own arithmetic, all to the printed digits.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

import pendulab
from pendulab import data
from pendulab.second_order import CRITICAL_SETTLING_CONSTANT
from pendulab.servo_pendulum import identify_servo
from pendulab.servo_pendulum.experiments import REFERENCE_EXPERIMENTS
from pendulab.servo_pendulum.identification import settling_time_hypothesis
from pendulab.servo_pendulum.servo_tables import (
    critical_fit_table,
    dead_time_table,
    free_fit_table,
    settling_hypothesis_table,
)
from pendulab.servo_pendulum.step_labels import step_label

TRUE_DELAYS = {e.name: e.delay for e in REFERENCE_EXPERIMENTS}
LABELS = {
    "servo_step_plus_pi_6": "u = +π/6",
    "servo_step_minus_pi_6": "u = −π/6",
    "servo_step_plus_pi_9": "u = +π/9",
    "servo_step_minus_pi_9": "u = −π/9",
}


@pytest.fixture(scope="module")
def servo_recordings():
    return [
        data.load_recording(p, "servo") for p in sorted(pendulab.DATA_DIR.glob("servo_step_*.csv"))
    ]


@pytest.mark.parametrize("reverse", [False, True])
def test_dead_time_rows_are_the_named_steps(servo_recordings, reverse):
    recordings = servo_recordings[::-1] if reverse else servo_recordings
    table = dead_time_table(identify_servo(recordings), space=" ")
    # One row per step, in the order of the recordings, named by its command.
    assert list(table.index) == [LABELS[r.name.removesuffix(".csv")] for r in recordings]
    assert list(table.columns) == ["dead time (ms)"]
    for recording in recordings:
        stem = recording.name.removesuffix(".csv")
        fitted = table.loc[LABELS[stem], "dead time (ms)"]
        # Measured: at most 0.64 ms from the truth's dead time.
        assert fitted == pytest.approx(1000 * TRUE_DELAYS[stem], abs=2.0)


def test_dead_time_labels_keep_together_by_default(servo_recordings):
    table = dead_time_table(identify_servo(servo_recordings[:1]))
    assert table.index[0] == "u\u00a0=\u00a0−π/6"


# --------------------------------------------------------------------------- the fit tables
def _number(text: str) -> float:
    return float(text.replace("−", "-"))


@pytest.fixture(scope="module")
def servo(servo_recordings):
    return identify_servo(servo_recordings)


def test_free_fit_table_against_python_control(servo):
    table = free_fit_table(servo)
    assert list(table.columns) == [step_label(s.step.amplitude) for s in servo.steps]
    for label, step in zip(table.columns, servo.steps, strict=True):
        column = table[label]
        # The conjugate pair, from the poles of the fitted model.
        pole = max(step.free.model.poles(), key=lambda p: p.imag)
        assert column["free fit: poles p₁,₂ (rad/s)"] == (
            f"{pole.real:.2f} ± {pole.imag:.2f}j".replace("-", "−")
        )
        # Overshoot of the model's step response, by python-control's step_info: half the
        # printed digit plus step_info's grid error (measured: 0.0013 %).
        overshoot = ct.step_info(step.free.model)["Overshoot"]
        assert _number(column["free fit: overshoot (%)"]) == pytest.approx(overshoot, abs=0.06)
        settling = _number(column["2 % settling time tₛ from the step (s)"])
        assert settling == pytest.approx(step.settling.settling_time, abs=0.005)
        assert _number(column["report's rule −4/tₛ (rad/s)"]) == pytest.approx(
            -4 / step.settling.settling_time, abs=0.005
        )


def test_critical_fit_table_against_the_model(servo):
    table = critical_fit_table(servo)
    for label, step in zip(table.columns, servo.steps, strict=True):
        column, model = table[label], step.critical.model
        assert _number(column["double pole p (rad/s)"]) == pytest.approx(
            model.poles().real.mean(), abs=0.005
        )
        assert _number(column["DC gain γ/p²"]) == pytest.approx(ct.dcgain(model), abs=5e-5)
        assert _number(column["γ (1/s²)"]) == pytest.approx(model.num[0][0][-1], abs=0.05)
        stem = step.source.rsplit("/", 1)[-1].removesuffix(".csv")
        # Measured: at most 0.64 ms from the truth's dead time (as above).
        assert _number(column["dead time τ (ms)"]) == pytest.approx(
            1000 * TRUE_DELAYS[stem], abs=2
        )


def test_settling_hypothesis_table_is_consistent_with_itself(servo):
    hypothesis = settling_time_hypothesis(servo)
    table = settling_hypothesis_table(hypothesis)
    assert list(table.columns) == [step_label(u) for u in hypothesis["u"]] + ["mean"]
    numbers = table.map(_number)
    net, rule, exact = (numbers.iloc[i] for i in (2, 3, 4))
    assert table.index[3] == "−4/(tₛ − 1 s − τ) (rad/s)"
    assert table.index[4] == f"−{CRITICAL_SETTLING_CONSTANT:.3f}/(tₛ − 1 s − τ) (rad/s)"
    steps = table.columns[:-1]
    # Each pole is its constant over the net settling time (to the printed digits).
    np.testing.assert_allclose(rule[steps], -4 / net[steps], atol=0.03)
    np.testing.assert_allclose(exact[steps], -CRITICAL_SETTLING_CONSTANT / net[steps], atol=0.05)
    # The net settling time is the settling time less the step time and the dead time.
    start, delay = numbers.iloc[0], numbers.iloc[1]
    np.testing.assert_allclose(net[steps], start[steps] - 1.0 - delay[steps] / 1000, atol=0.001)
    # The mean column is the mean of the steps, to one unit of each row's last printed digit.
    last_digit = np.array([1e-3, 0.1, 1e-3, 0.01, 0.01, 0.01])
    assert np.all(np.abs(numbers["mean"] - numbers[steps].mean(axis=1)) <= last_digit)


def test_settling_hypothesis_table_needs_one_step_time(servo):
    hypothesis = settling_time_hypothesis(servo)
    hypothesis.loc[0, "step_time"] = 1.5
    with pytest.raises(ValueError, match="different times"):
        settling_hypothesis_table(hypothesis)
