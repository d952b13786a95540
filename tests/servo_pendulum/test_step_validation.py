"""Steps beside their models (:mod:`pendulab.servo_pendulum.step_validation`).

Independent routes: the closed-form step response of the critically damped servo, python-control's
step response on a shifted time grid for the report's model, and errors whose value is known in
closed form (a model that is the recording times 1.1 is 10 % off, over any window).
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

import pendulab
from pendulab import data
from pendulab.data import StepEvent
from pendulab.delay import delayed_step_response
from pendulab.servo_pendulum import identify_servo
from pendulab.servo_pendulum.models import critically_damped_servo_tf, full_plant_tf
from pendulab.servo_pendulum.plant_gain import PlantIdentification, PlantStepFit
from pendulab.servo_pendulum.step_validation import plant_step_panels, servo_step_panels, table1

K, GAMMA, POLE, WN, ZETA = -0.87, 241.0, -14.7, 7.9, 0.022


def _shifted_step(system, t, start, amplitude):
    """``amplitude`` times the step response of ``system`` from ``start`` (python-control)."""
    y = np.zeros_like(t)
    after = t >= start
    y[after] = amplitude * ct.step_response(system, T=t[after] - start).outputs
    return y


def _plant(perturbation_after=None):
    """A plant fit whose recordings are its own model's responses (dead time 40 ms)."""
    t = np.arange(0.0, 8.0, 0.01)
    unit_model = full_plant_tf(1.0, GAMMA, POLE, WN, ZETA)
    steps = []
    for stem, amplitude in (
        ("plant_step_plus_pi_6", np.pi / 6),
        ("plant_step_minus_pi_9", -np.pi / 9),
    ):
        unit = delayed_step_response(unit_model, t, 1.0, amplitude, 0.04)
        measured = K * unit
        if perturbation_after is not None:
            measured = measured + np.where(t >= perturbation_after, 0.01, 0.0)
        steps.append(
            PlantStepFit(
                source=f"data/{stem}.csv",
                step=StepEvent(time=1.0, index=100, initial=0.0, final=amplitude),
                delay=0.04,
                gain=K,
                t=t,
                measured=measured,
                unit_response=unit,
            )
        )
    return PlantIdentification(K, GAMMA, POLE, WN, ZETA, steps)


def test_table1_errors_in_closed_form():
    plant = _plant()
    report = full_plant_tf(1.1 * K, GAMMA, POLE, WN, ZETA)  # exactly 1.1 times the recording
    table = table1(plant, report, 0.04)
    assert list(table.index) == ["plant_step_plus_pi_6", "plant_step_minus_pi_9"]
    assert list(table["step"]) == ["u\u00a0=\u00a0+π/6", "u\u00a0=\u00a0−π/9"]
    # Measured: 0 and 1.4e-14 percentage points (rounding); allowed 1e-9.
    assert list(table["our model (%)"]) == pytest.approx([0.0, 0.0], abs=1e-9)
    assert list(table["report's G on our data (%)"]) == pytest.approx([10.0, 10.0], abs=1e-9)


def test_table1_looks_only_inside_the_window():
    # The recordings differ from the model from 6.5 s: outside a 5 s window from the 1 s step.
    plant = _plant(perturbation_after=6.5)
    model = full_plant_tf(K, GAMMA, POLE, WN, ZETA)
    inside = table1(plant, model, 0.04, window=5.0)
    longer = table1(plant, model, 0.04, window=6.0)
    assert list(inside["our model (%)"]) == pytest.approx([0.0, 0.0], abs=1e-9)
    assert all(longer["our model (%)"] > 0.1)
    with pytest.raises(ValueError, match="window"):
        table1(plant, model, 0.04, window=0.0)


def test_plant_step_panels():
    plant = _plant(perturbation_after=3.0)
    report = full_plant_tf(1.1 * K, GAMMA, POLE, WN, ZETA)
    panels = plant_step_panels(plant, report, 0.0)
    assert [p["title"] for p in panels] == [
        "u\u00a0=\u00a0+π/6",
        "u\u00a0=\u00a0+π/6: model − recording",
        "u\u00a0=\u00a0−π/9",
        "u\u00a0=\u00a0−π/9: model − recording",
    ]
    names = ["recording", "our model", "report's G, 0 s dead time"]
    for step, (response, residual) in zip(
        plant.steps, zip(panels[::2], panels[1::2], strict=True), strict=True
    ):
        assert list(response["series"]) == names and list(residual["series"]) == names
        assert response["xlim"] == (0.5, 8.0)
        expected = _shifted_step(report, step.t, 1.0, step.step.amplitude)
        # Measured: 1.7e-15 rad between the two step-response routes; allowed 1e-12.
        np.testing.assert_allclose(response["series"][names[2]], expected, atol=1e-12)
        np.testing.assert_array_equal(response["series"]["recording"], step.measured)
        np.testing.assert_array_equal(residual["series"]["recording"], 0.0)
        np.testing.assert_allclose(
            residual["series"]["our model"], K * step.unit_response - step.measured, atol=1e-15
        )


@pytest.fixture(scope="module")
def servo_data():
    paths = sorted(pendulab.DATA_DIR.glob("servo_step_*.csv"))
    recordings = [data.load_recording(p, "servo") for p in paths]
    return recordings, identify_servo(recordings)


def test_servo_step_panels_against_the_closed_form(servo_data):
    recordings, servo = servo_data
    report = critically_damped_servo_tf(250.0, -15.0)
    panels = servo_step_panels(servo, recordings, report)
    assert [p["title"] for p in panels] == [
        "u\u00a0=\u00a0−π/6",
        "u\u00a0=\u00a0−π/9",
        "u\u00a0=\u00a0+π/6",
        "u\u00a0=\u00a0+π/9",
    ]
    gamma, p = servo.gain, servo.pole
    for recording, step, panel in zip(recordings, servo.steps, panels, strict=True):
        t, event = recording.t, step.step
        series = list(panel["series"].values())
        np.testing.assert_array_equal(series[0], recording["phi"])
        # gamma / (s - p)^2: h(x) = gamma / p^2 (1 - e^{px} + p x e^{px}), x after the dead time.
        x = np.clip(t - event.time - step.critical.delay, 0.0, None)
        h = gamma / p**2 * (1 - np.exp(p * x) + p * x * np.exp(p * x))
        # Measured: 7.8e-16 rad (and 2.2e-16 for the report's model); allowed 1e-12.
        np.testing.assert_allclose(series[1], event.amplitude * h, atol=1e-12)
        expected = _shifted_step(report, t, event.time, event.amplitude)
        np.testing.assert_allclose(series[2], expected, atol=1e-12)
        assert panel["xlim"] == (0.8, 2.5)
    with pytest.raises(ValueError, match="recordings"):
        servo_step_panels(servo, recordings[:2], report)
