"""Every public result type has ``to_dict()`` returning plain, JSON-serializable data."""

from __future__ import annotations

import json

import numpy as np
import pytest
from helpers import pendulum_recording, plant_recordings, servo_recording, white_noise_imu

from pendulab.identification import (
    AmplitudeDamping,
    CriticallyDampedFit,
    DampedSinusoidFit,
    SettlingTimeFit,
    TwoPoleFit,
    fit_amplitude_damping,
    local_damping,
)
from pendulab.published import lab_report_transfer_function
from pendulab.sensors import Potentiometer
from pendulab.servo_pendulum import (
    PendulumIdentification,
    PlantIdentification,
    RigIdentification,
    ServoIdentification,
    identify_pendulum,
    identify_plant,
    identify_servo,
)
from pendulab.servo_pendulum.identification import ServoStep
from pendulab.servo_pendulum.plant_gain import PlantStepFit
from pendulab.servo_pendulum.truth import PendulumTruth, ServoTruth, TruthModel
from pendulab.simulation import LoopCrossings, loop_crossings


def _plain(value) -> bool:
    """True if ``value`` is made of dicts with str keys, lists, str, bool, int, float and None."""
    if isinstance(value, dict):
        return all(isinstance(k, str) and _plain(v) for k, v in value.items())
    if isinstance(value, list):
        return all(_plain(v) for v in value)
    return value is None or type(value) in (str, bool, int, float)


@pytest.fixture(scope="module")
def results():
    pendulum = identify_pendulum(pendulum_recording(6.0, 0.03, 0.01, angle=0.1, duration=8.0))
    servo = identify_servo([servo_recording(-12.0, 1.0, 0.03, 0.01, 0.4, seed=1)])
    truth = TruthModel(
        pendulum=PendulumTruth(6.0, 0.03, quadratic_drag=0.0),
        servo=ServoTruth(-12.0, -12.0, 1.0, 1.0),
        imu=white_noise_imu(),
        potentiometer=Potentiometer(),
        plant_gain=-0.8,
    )
    plant = identify_plant(
        plant_recordings(truth, [(0.05, 0.03)], duration=4.0), 144.0, -12.0, 6.0, 0.03
    )
    release = pendulum_recording(6.0, 0.03, 0.01, angle=0.3, duration=20.0)
    return {
        "DampedSinusoidFit": pendulum.fit,
        "AmplitudeDamping": fit_amplitude_damping(local_damping(release.t, release["theta"])),
        "TwoPoleFit": TwoPoleFit(gain=100.0, beta=15.0, alpha=110.0, rms_error=1e-3),
        "CriticallyDampedFit": CriticallyDampedFit(
            pole=-12.0, dc_gain=1.0, delay=0.03, rms_error=1e-3
        ),
        "SettlingTimeFit": SettlingTimeFit(
            settling_time=0.5, dc_gain=1.0, pole=-8.0, pole_exact=-11.7
        ),
        "PendulumIdentification": pendulum,
        "ServoStep": servo.steps[0],
        "ServoIdentification": servo,
        "PlantStepFit": plant.steps[0],
        "PlantIdentification": plant,
        "RigIdentification": RigIdentification(pendulum, servo, plant),
        "LoopCrossings": loop_crossings(-0.4 * lab_report_transfer_function(), 0.065),
    }


TYPES = {
    "DampedSinusoidFit": DampedSinusoidFit,
    "AmplitudeDamping": AmplitudeDamping,
    "TwoPoleFit": TwoPoleFit,
    "CriticallyDampedFit": CriticallyDampedFit,
    "SettlingTimeFit": SettlingTimeFit,
    "PendulumIdentification": PendulumIdentification,
    "ServoStep": ServoStep,
    "ServoIdentification": ServoIdentification,
    "PlantStepFit": PlantStepFit,
    "PlantIdentification": PlantIdentification,
    "RigIdentification": RigIdentification,
    "LoopCrossings": LoopCrossings,
}


@pytest.mark.parametrize("name", TYPES)
def test_to_dict_is_json_serializable(results, name):
    result = results[name]
    assert isinstance(result, TYPES[name])
    d = result.to_dict()
    assert isinstance(d, dict) and d
    assert _plain(d), d  # no numpy scalars or arrays, no complex numbers
    text = json.dumps(d, allow_nan=False)  # strict JSON: no NaN or infinity either
    assert json.loads(text) == d


def test_to_dict_carries_the_numbers(results):
    crossings = results["LoopCrossings"]
    d = crossings.to_dict()
    np.testing.assert_array_equal(d["gain_crossovers"], crossings.gain_crossovers)
    assert len(d["phase_margins_deg"]) == len(crossings.gain_crossovers)
    plant = results["PlantIdentification"].to_dict()
    assert plant["plant_gain"] == results["PlantIdentification"].plant_gain
    assert plant["per_step"] == [results["PlantStepFit"].to_dict()]
    rig = results["RigIdentification"].to_dict()
    assert rig["servo"] == results["ServoIdentification"].to_dict()
