"""Identification of the rig's pendulum and servo (:mod:`pendulab.servo_pendulum.identification`)
on recordings synthesized from known truths, and the chain on a folder of recordings.

The truths differ from the report's rig. Sensor noise is white with a standard deviation of
0.1 degree (``NOISE_SD``). Each accuracy tolerance is about three times the largest error
measured over the cases of its test, stated next to it.
"""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from helpers import NOISE_SD, pendulum_recording, servo_recording
from scipy.optimize import brentq

import pendulab
from pendulab.data import MissingFileError, Recording
from pendulab.identification import fit_critically_damped_step
from pendulab.servo_pendulum import identify_pendulum, identify_rig, identify_servo
from pendulab.servo_pendulum.identification import find_rig_files

#: Root of (1 + x) e^{-x} = 0.02, found here independently of the package.
SETTLING_X = brentq(lambda x: (1 + x) * np.exp(-x) - 0.02, 1.0, 20.0, xtol=1e-14)


# =========================================================================== pendulum
PENDULUM_CASES = [
    # omega_n (rad/s), zeta, Ts (s), release angle (rad)
    (5.0, 0.05, 0.02, 0.3),
    (12.0, 0.01, 0.005, 0.2),
    (3.0, 0.005, 0.01, 0.2),
    (9.0, 0.02, 0.01, 0.1),
]


@pytest.mark.parametrize("wn, zeta, ts, angle", PENDULUM_CASES)
@pytest.mark.parametrize("seed", [11, 12])
def test_identify_pendulum_accuracy(wn, zeta, ts, angle, seed):
    recording = pendulum_recording(
        wn, zeta, ts, angle=angle, duration=20.0, noise=NOISE_SD, seed=seed
    )
    result = identify_pendulum(recording)
    assert result.natural_frequency == pytest.approx(wn, rel=3e-4)  # measured 0.0098 %, 4 x 2
    assert result.damping_ratio == pytest.approx(
        zeta, rel=0.01
    )  # measured 0.34 %, 4 truths x 2 seeds
    assert result.sample_time == pytest.approx(ts)
    assert result.source == recording.source


def test_identify_pendulum_tolerates_an_offset():
    # A constant offset of the rest angle (sensor mounting) must not move omega_n or zeta.
    wn, zeta, ts = 6.0, 0.03, 0.01
    recording = pendulum_recording(wn, zeta, ts, angle=0.2, seed=5)
    shifted = Recording.from_arrays(
        "offset", kind="pendulum", t=recording.t, theta=recording["theta"] + 0.05
    )
    fit = identify_pendulum(shifted).fit
    assert fit.natural_frequency == pytest.approx(wn, rel=3e-4)  # measured 0.010 %
    assert fit.damping_ratio == pytest.approx(zeta, rel=5e-3)  # measured 0.16 %
    assert fit.offset == pytest.approx(0.05, abs=1.5e-4)  # measured 4.9e-5 rad


# =========================================================================== servo
def test_identify_servo_averages_per_step_fits():
    pole, dc, ts = -10.0, 0.95, 0.01
    steps = [(np.pi / 6, 0.021, 41), (-np.pi / 6, 0.058, 42), (np.pi / 9, 0.037, 43)]
    recordings = [servo_recording(pole, dc, d, ts, u, seed=s) for u, d, s in steps]
    result = identify_servo(recordings)
    singles = [fit_critically_damped_step(r) for r in recordings]
    assert len(result.steps) == 3
    assert [s.source for s in result.steps] == [r.source for r in recordings]
    assert result.pole == pytest.approx(np.mean([f.pole for f in singles]), rel=1e-12)
    assert result.gain == pytest.approx(
        np.mean([f.dc_gain * f.pole**2 for f in singles]), rel=1e-12
    )
    assert result.delay == pytest.approx(max(f.delay for f in singles), rel=1e-12)
    # ... and the averages are right.
    assert result.pole == pytest.approx(pole, rel=0.007)  # measured 0.23 %
    assert result.gain == pytest.approx(dc * pole**2, rel=0.012)  # measured 0.40 %
    assert result.dc_gain == pytest.approx(dc, rel=0.012)
    assert abs(result.delay - 0.058) <= 0.03 * ts  # measured 0.010 Ts
    for step, (u, _, _) in zip(result.steps, steps, strict=True):
        assert step.step.amplitude == pytest.approx(u)
        assert step.step.time == pytest.approx(1.0)


def test_identify_servo_needs_recordings():
    with pytest.raises(ValueError):
        identify_servo([])


SERVO_POLE, SERVO_DC, SERVO_DELAY, SERVO_TS = -12.0, 1.05, 0.03, 0.01


SERVO_COMMANDS = (0.5, -0.35)


@pytest.fixture(scope="module")
def servo():
    recordings = [
        servo_recording(SERVO_POLE, SERVO_DC, SERVO_DELAY, SERVO_TS, u, seed=i)
        for i, u in enumerate(SERVO_COMMANDS)
    ]
    return identify_servo(recordings)


def test_servo_table(servo):
    table = servo.table()
    assert list(table.columns) == [
        "recording",
        "u (rad)",
        "free poles (rad/s)",
        "free overshoot (%)",
        "t_s (s)",
        "-4/t_s (rad/s)",
        "critical p (rad/s)",
        "gamma",
        "DC gain",
        "dead time (s)",
    ]
    assert len(table) == len(SERVO_COMMANDS)
    np.testing.assert_allclose(table["u (rad)"], SERVO_COMMANDS, atol=1e-4)
    np.testing.assert_allclose(
        table["critical p (rad/s)"], SERVO_POLE, rtol=0.01
    )  # measured 0.32 %
    np.testing.assert_allclose(table["DC gain"], SERVO_DC, rtol=2.5e-3)  # measured 0.076 %
    # measured 0.56 % (the table rounds gamma to 0.01)
    np.testing.assert_allclose(table["gamma"], SERVO_DC * SERVO_POLE**2, rtol=0.017)
    np.testing.assert_allclose(table["dead time (s)"], SERVO_DELAY, atol=0.1 * SERVO_TS)  # 0.03 Ts
    # t_s from the step: the dead time plus x / omega of a double pole.
    # measured 0.62 Ts (noise in the band's edge)
    expected_ts = SERVO_DELAY + SETTLING_X / -SERVO_POLE
    np.testing.assert_allclose(table["t_s (s)"], expected_ts, atol=2 * SERVO_TS)
    # The report's rule on that settling time: -4 / t_s, about 0.45 |p| here (not |p|).
    np.testing.assert_allclose(table["-4/t_s (rad/s)"], -4 / expected_ts, rtol=0.05)
    # The free two-pole fit of a delayed critical response is underdamped: complex poles,
    # overshoot.
    assert (table["free overshoot (%)"] > 0).all()
    assert all("j" in p and "+" in p for p in table["free poles (rad/s)"])


def test_servo_settling_time_is_the_mean_over_steps(servo):
    per_step = [s.settling.settling_time for s in servo.steps]
    assert servo.settling_time == pytest.approx(np.mean(per_step), rel=1e-12)
    assert servo.settling_time == pytest.approx(
        SERVO_DELAY + SETTLING_X / -SERVO_POLE, abs=2 * SERVO_TS
    )


def test_servo_to_dict(servo):
    d = servo.to_dict()
    assert set(d) == {"critical", "free", "delay", "settling_rule", "per_step"}
    assert d["critical"]["pole"] == pytest.approx(servo.pole)
    assert d["critical"]["gain"] == pytest.approx(servo.gain)
    assert d["critical"]["dc_gain"] == pytest.approx(servo.gain / servo.pole**2, rel=1e-12)
    assert d["delay"] == max(s.critical.delay for s in servo.steps)
    assert d["settling_rule"]["settling_time"] == pytest.approx(servo.settling_time)
    assert d["settling_rule"]["pole"] == pytest.approx(
        np.mean([-4 / s.settling.settling_time for s in servo.steps]), rel=1e-12
    )
    assert d["settling_rule"]["pole_exact"] == pytest.approx(
        np.mean([-SETTLING_X / s.settling.settling_time for s in servo.steps]), rel=1e-9
    )
    assert len(d["free"]["poles"]) == len(SERVO_COMMANDS)
    for pair in d["free"]["poles"]:
        (re1, im1), (re2, im2) = pair
        assert re1 == pytest.approx(re2) and im1 == pytest.approx(-im2) and im1 > 0
    assert len(d["per_step"]) == len(SERVO_COMMANDS)
    for step, u in zip(d["per_step"], SERVO_COMMANDS, strict=False):
        assert step["step_amplitude"] == pytest.approx(u)
        assert step["critical"]["pole"] == pytest.approx(SERVO_POLE, rel=0.01)
    # Plain numbers only: it survives a JSON round trip.
    assert json.loads(json.dumps(d)) == d


# =========================================================================== identify_rig
def test_find_rig_files_classifies_the_shipped_data():
    files = find_rig_files(pendulab.DATA_DIR)
    assert files.pendulum.name == "pendulum_free_response.csv"
    assert sorted(p.name for p in files.servo) == sorted(
        p.name for p in pendulab.DATA_DIR.glob("servo_step_*.csv")
    )
    assert len(files.servo) == 4 and len(files.plant) == 4
    assert all(p.name.startswith("plant_step_") for p in files.plant)


def test_identify_rig_on_an_empty_folder(tmp_path):
    with pytest.raises(MissingFileError) as error:
        identify_rig(tmp_path)
    message = str(error.value)
    assert str(tmp_path) in message
    assert "pendulum_free_response.csv" in message or "servo_step_*.csv" in message
    assert "\n" not in message


def test_identify_rig_on_a_missing_folder(tmp_path):
    with pytest.raises(MissingFileError, match="not a folder"):
        identify_rig(tmp_path / "nowhere")


def test_identify_rig_without_plant_steps(tmp_path):
    for path in pendulab.DATA_DIR.glob("servo_step_*.csv"):
        shutil.copy(path, tmp_path)
    shutil.copy(pendulab.data_path("pendulum_free_response.csv"), tmp_path)
    with pytest.raises(MissingFileError) as error:
        identify_rig(tmp_path)
    assert str(tmp_path) in str(error.value) and "plant_step_*.csv" in str(error.value)


def test_identify_rig_without_the_free_response(tmp_path):
    for pattern in ("servo_step_*.csv", "plant_step_*.csv"):
        for path in pendulab.DATA_DIR.glob(pattern):
            shutil.copy(path, tmp_path)
    with pytest.raises(MissingFileError, match="pendulum_free_response.csv"):
        identify_rig(tmp_path)
