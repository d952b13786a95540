"""Regression tests on the shipped recordings in ``data/``: not evidence of accuracy.

The recordings are synthesized from :data:`pendulab.servo_pendulum.truth.REFERENCE_TRUTH`,
whose constants were calibrated once so that the report's own methods, applied to them, give
approximately the report's published numbers. Agreement with the report here is therefore by
construction; these tests only guard against the analysis or the data drifting. Accuracy is
tested on other truths, in ``test_identification.py``, ``test_plant_gain.py`` and
``test_realistic_sensors.py``.
"""

from __future__ import annotations

import numpy as np
import pytest

import pendulab
from pendulab.data import load_recording
from pendulab.published import get
from pendulab.servo_pendulum import identify_pendulum, identify_plant, identify_rig, identify_servo
from pendulab.servo_pendulum.experiments import REFERENCE_EXPERIMENTS
from pendulab.servo_pendulum.models import COMMAND_LIMIT
from pendulab.servo_pendulum.truth import REFERENCE_TRUTH

LIMIT = COMMAND_LIMIT
#: Dead times of the AR(2)-model fit against the synthesized ones: measured at most 11 ms.
DELAY_TOLERANCE = 0.035


SERVO_FILES = [
    "servo_step_plus_pi_6.csv",
    "servo_step_minus_pi_6.csv",
    "servo_step_plus_pi_9.csv",
    "servo_step_minus_pi_9.csv",
]


PLANT_FILES = [name.replace("servo", "plant") for name in SERVO_FILES]


def published(key):
    return get(key).value


@pytest.fixture(scope="module")
def shipped_pendulum():
    return identify_pendulum(
        load_recording(pendulab.data_path("pendulum_free_response.csv"), "pendulum")
    )


@pytest.fixture(scope="module")
def shipped_servo():
    return identify_servo([load_recording(pendulab.data_path(n), "servo") for n in SERVO_FILES])


@pytest.fixture(scope="module")
def shipped_plant(shipped_pendulum, shipped_servo):
    # As the report does: the averaged critically damped servo and the AR(2) pendulum.
    wn, zeta = shipped_pendulum.ar_natural_frequency_and_damping
    recordings = [load_recording(pendulab.data_path(n), "plant") for n in PLANT_FILES]
    return identify_plant(recordings, shipped_servo.gain, shipped_servo.pole, wn, zeta)


class TestShippedData:
    """The shipped recordings, analysed the report's way, give the report's numbers (by
    construction)."""

    @pytest.fixture
    def pendulum(self, shipped_pendulum):
        return shipped_pendulum

    @pytest.fixture
    def servo(self, shipped_servo):
        return shipped_servo

    @pytest.fixture
    def plant(self, shipped_plant):
        return shipped_plant

    def test_ar_coefficients(self, pendulum):
        c1, c2 = pendulum.ar_coefficients
        assert c1 == pytest.approx(published("pendulum.ar_c1"), rel=0.005)
        assert c2 == pytest.approx(published("pendulum.ar_c2"), rel=0.005)

    def test_ar_continuous_pole(self, pendulum):
        p = pendulum.ar_continuous_poles[0]
        assert p.imag == pytest.approx(published("pendulum.pole_imag"), rel=0.01)
        assert p.real == pytest.approx(published("pendulum.pole_real"), rel=0.15)

    def test_ar_model_from_ar_poles(self, pendulum):
        p = pendulum.ar_continuous_poles[0]
        wn, zeta = pendulum.ar_natural_frequency_and_damping
        assert 2 * zeta * wn == pytest.approx(-2 * p.real, rel=1e-12)
        assert wn**2 == pytest.approx(p.real**2 + p.imag**2, rel=1e-12)
        assert wn**2 == pytest.approx(published("pendulum.a0"), rel=0.02)

    def test_critically_damped_servo(self, servo):
        assert servo.pole == pytest.approx(published("servo.pole"), rel=0.05)
        assert servo.gain == pytest.approx(published("servo.gain"), rel=0.05)

    def test_free_fit_poles_complex_for_every_step(self, servo):
        assert len(servo.steps) == 4
        for step in servo.steps:
            p1, p2 = step.free.poles
            assert p1.imag > 0 and p2.imag < 0, step.source
            assert step.free.overshoot > 0

    def test_worst_dead_time(self, servo):
        # The report's worst observed dead time is 0.06 s (§2.4.3).
        assert servo.delay == pytest.approx(published("delay.worst"), abs=0.01)

    def test_plant_gain(self, plant):
        expected = published("plant.numerator") / published("servo.gain")
        assert plant.plant_gain == pytest.approx(expected, rel=0.05)
        assert len(plant.steps) == 4

    def test_plant_dead_times_are_the_synthesized_ones(self, plant):
        # The dead time of each shipped plant step is known: the experiment's.
        truth = {f"{e.name}.csv": e.delay for e in REFERENCE_EXPERIMENTS if e.kind == "plant"}
        for step in plant.steps:
            name = step.source.replace("\\", "/").split("/")[-1]
            assert step.delay == pytest.approx(truth[name], abs=DELAY_TOLERANCE), name


def test_identify_rig_on_the_shipped_data():
    rig = identify_rig(pendulab.DATA_DIR)
    assert rig.plant.servo_pole == rig.servo.pole
    assert rig.plant.servo_gain == rig.servo.gain
    assert rig.plant.natural_frequency == rig.pendulum.natural_frequency
    assert len(rig.servo.steps) == 4 and len(rig.plant.steps) == 4
    assert all("servo_step_" in s.source for s in rig.servo.steps)
    assert all("plant_step_" in s.source for s in rig.plant.steps)
    assert rig.pendulum.source.endswith("pendulum_free_response.csv")
    # The damping is refitted on the steps by default: a1 moves away from the free response's.
    assert rig.plant.damping_ratio != rig.pendulum.damping_ratio
    assert 0 < rig.plant.damping_ratio < 5 * rig.pendulum.damping_ratio
    # Without the refit a1 is the free response's, and K lands further from the truth behind data/.
    plain = identify_rig(pendulab.DATA_DIR, pendulum_model="free-response")
    assert plain.plant.damping_ratio == rig.pendulum.damping_ratio
    truth = REFERENCE_TRUTH.plant_gain
    assert abs(rig.plant.plant_gain - truth) < abs(plain.plant.plant_gain - truth)
    assert rig.plant.plant_gain == pytest.approx(truth, rel=0.1)


def test_shipped_loop_recordings_load_and_respect_the_servo_range():
    for name in ("loop_p_tap", "loop_pd_backward_tap", "loop_pd_tustin_tap"):
        recording = load_recording(pendulab.DATA_DIR / f"{name}.csv")
        assert recording.kind == "loop"
        # Written with 8 significant digits, so pi/3 itself may round up by < 5e-8.
        assert np.max(np.abs(recording["u"])) <= LIMIT * (1 + 5e-8)
