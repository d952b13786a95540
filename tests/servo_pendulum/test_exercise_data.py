"""The exercise recordings in ``data/exercises/``: reproducible, and each recovers its own truth.

The files are synthesized from :data:`~pendulab.servo_pendulum.exercise_data.EXERCISE_TRUTH`
("rig B"), not from the book's reference truth; the identification chain of chapters 1-3 (and
chapter 5's tap fit) must find rig B's numbers in them, not the book's. Tolerances are about
three times the error measured on the shipped files, stated in each test.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import pendulab
from pendulab.data import load_recording
from pendulab.identification import (
    fit_amplitude_damping,
    fit_critically_damped_step,
    local_damping,
)
from pendulab.servo_pendulum import identify_pendulum, identify_plant
from pendulab.servo_pendulum.closed_loop import compare_tap, nearest_samples
from pendulab.servo_pendulum.exercise_data import (
    EXERCISE_EXPERIMENTS,
    EXERCISE_TRUTH,
    exercise_dead_times,
    exercise_files,
    exercise_recordings,
    write_exercise_data,
)
from pendulab.servo_pendulum.identification import identify_rig
from pendulab.servo_pendulum.models import full_plant_ss
from pendulab.servo_pendulum.truth import REFERENCE_TRUTH

FOLDER = pendulab.DATA_DIR / "exercises"
SERVO_FILES = sorted(FOLDER.glob("servo_step_*.csv"))
PLANT_FILES = sorted(FOLDER.glob("plant_step_*.csv"))


@pytest.fixture(scope="module")
def free_response():
    return load_recording(FOLDER / "pendulum_free_response.csv", "pendulum")


@pytest.fixture(scope="module")
def pendulum(free_response):
    return identify_pendulum(free_response)


def test_regenerated_exercise_data_is_byte_identical(tmp_path):
    shipped = sorted(FOLDER.glob("*.csv"))
    written = write_exercise_data(tmp_path / "exercises")
    assert [p.name for p in written] == [f"{e.name}.csv" for _, e in exercise_files()]
    assert sorted(p.name for p in written) == [p.name for p in shipped]
    for path in written:
        assert path.read_bytes() == (FOLDER / path.name).read_bytes(), path.name
    # The in-memory recordings are the files' contents (8 significant digits).
    recordings = exercise_recordings()
    for name, frame in recordings.items():
        loaded = load_recording(FOLDER / f"{name}.csv")
        for column in frame.columns:
            np.testing.assert_allclose(loaded[column], frame[column], rtol=1e-7, atol=1e-12)


def test_files_are_small_and_load_as_their_kind():
    sizes = {}
    for truth, experiment in exercise_files():
        path = FOLDER / f"{experiment.name}.csv"
        recording = load_recording(path, experiment.kind)
        assert len(recording) == round(experiment.duration / truth.sample_time)
        sizes[path.name] = path.stat().st_size
    assert max(sizes.values()) < 200_000, sizes
    assert sum(sizes.values()) < 1_000_000, sizes


def test_the_truth_is_another_rig():
    # Every part differs from the book's truth, so an answer copied from the chapters is wrong.
    assert EXERCISE_TRUTH.pendulum.natural_frequency != REFERENCE_TRUTH.pendulum.natural_frequency
    assert EXERCISE_TRUTH.servo.pole_ccw != REFERENCE_TRUTH.servo.pole_ccw
    assert EXERCISE_TRUTH.plant_gain != REFERENCE_TRUTH.plant_gain
    assert EXERCISE_TRUTH.seed != REFERENCE_TRUTH.seed
    delays = exercise_dead_times()
    assert set(delays) == {e.name for _, e in exercise_files()}
    servo_delays = [delays[p.stem] for p in SERVO_FILES]
    assert min(servo_delays) > 0.06  # longer than the book's worst case


def test_pendulum_natural_frequency_is_recovered(pendulum):
    truth = EXERCISE_TRUTH.pendulum
    # Measured: 5.60005 rad/s against 5.6, an error of 5e-5 rad/s (its std is 9e-4 rad/s).
    assert pendulum.natural_frequency == pytest.approx(truth.natural_frequency, abs=1.5e-4)
    # With drag the fitted damping ratio is an average over the swing amplitudes: between the
    # viscous part and the equivalent ratio at the release (measured 0.01127).
    release = EXERCISE_EXPERIMENTS[0].initial_angle
    assert truth.damping_ratio < pendulum.damping_ratio < truth.equivalent_damping_ratio(release)


def test_pendulum_damping_law_is_recovered(free_response):
    trend = fit_amplitude_damping(local_damping(free_response.t, free_response["theta"]))
    truth = EXERCISE_TRUTH.pendulum
    # Measured: viscous 0.00652 against 0.006 (error 5.2e-4); drag 0.0744 against 0.08 /rad.
    assert trend.viscous_damping_ratio == pytest.approx(truth.damping_ratio, abs=0.0016)
    assert trend.quadratic_drag == pytest.approx(truth.quadratic_drag, abs=0.017)


def test_noisier_angle_biases_the_ar2_damping(pendulum):
    # Chapter 1's exercise relies on it: the noisier IMU of rig B makes the report's AR(2)
    # least squares overestimate the damping ratio many times (measured 7.1 times), while its
    # natural frequency stays within 0.3 % (measured 0.24 %).
    ar_frequency, ar_damping = pendulum.ar_natural_frequency_and_damping
    assert ar_damping > 3 * pendulum.damping_ratio
    assert ar_frequency == pytest.approx(EXERCISE_TRUTH.pendulum.natural_frequency, rel=0.005)


@pytest.mark.parametrize("path", SERVO_FILES, ids=lambda p: p.stem)
def test_servo_step_recovers_its_pole_gain_and_dead_time(path):
    fit = fit_critically_damped_step(load_recording(path, "servo"), "phi")
    step = next(e for e in EXERCISE_EXPERIMENTS if e.name == path.stem)
    omega, dc_gain = EXERCISE_TRUTH.servo.parameters(step.command)
    # Measured over the four steps: pole within 0.104 rad/s, DC gain within 0.0016,
    # dead time within 1.4 ms.
    assert fit.pole == pytest.approx(-omega, abs=0.3)
    assert fit.dc_gain == pytest.approx(dc_gain, abs=0.005)
    assert fit.delay == pytest.approx(step.delay, abs=0.004)


def test_plant_gain_is_recovered_by_the_book_chain():
    rig = identify_rig(FOLDER)
    # Measured: K = -0.5877 against -0.6 (2.1 % low, like the book's rig).
    assert rig.plant.plant_gain == pytest.approx(EXERCISE_TRUTH.plant_gain, rel=0.065)
    # Dead times of the plant steps, fitted on the pendulum angle: measured within 10 ms.
    for step in rig.plant.steps:
        true = exercise_dead_times()[Path(step.source).stem]
        assert step.delay == pytest.approx(true, abs=0.03)


def test_plant_gain_with_the_ar2_pendulum_is_far_off(pendulum):
    # Chapter 3's exercise relies on it: with the AR(2) pendulum (damping ratio 7 times too
    # large) the regression compensates with K; measured -1.025 against -0.6 (+71 %).
    fits = [fit_critically_damped_step(load_recording(p, "servo"), "phi") for p in SERVO_FILES]
    gain, pole = np.mean([f.gain for f in fits]), np.mean([f.pole for f in fits])
    plants = [load_recording(p, "plant") for p in PLANT_FILES]
    ar = identify_plant(plants, gain, pole, *pendulum.ar_natural_frequency_and_damping)
    fitted = identify_plant(plants, gain, pole, pendulum.natural_frequency, pendulum.damping_ratio)
    assert abs(ar.plant_gain / EXERCISE_TRUTH.plant_gain - 1) > 0.5
    # Measured: -0.5740 with the damped-sinusoid pendulum (4.3 % low).
    assert fitted.plant_gain == pytest.approx(EXERCISE_TRUTH.plant_gain, rel=0.13)


def test_tap_strength_is_recovered():
    tap = next(e for e in EXERCISE_EXPERIMENTS if e.kind == "loop")
    recording = load_recording(FOLDER / f"{tap.name}.csv", "loop")
    truth, servo = EXERCISE_TRUTH, EXERCISE_TRUTH.servo
    pole = (servo.pole_ccw + servo.pole_cw) / 2
    dc_gain = (servo.dc_gain_ccw + servo.dc_gain_cw) / 2
    plant = full_plant_ss(
        truth.plant_gain,
        dc_gain * pole**2,
        pole,
        truth.pendulum.natural_frequency,
        truth.pendulum.damping_ratio,
    )
    samples = nearest_samples(tap.delay, truth.sample_time)
    comparison = compare_tap(
        recording, {"truth": plant}, tap.controller, tap.method, truth.sample_time, samples
    )
    # Measured: 0.5906 rad/s against 0.6 (1.6 % low: the linear model's damping and servo).
    assert comparison.strength == pytest.approx(tap.kick_rate, rel=0.05)
    # Under the P loop the tap dies out: the last second's peak is a small fraction of the
    # first second's (measured 0.058).
    t, theta = recording.t, recording["theta"]
    first = np.abs(theta[(t >= 1) & (t < 2)]).max()
    last = np.abs(theta[t >= t[-1] - 1]).max()
    assert last < 0.2 * first
