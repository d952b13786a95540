"""The gain ``K`` of the full plant (:mod:`pendulab.servo_pendulum.plant_gain`) on steps of a known
linear truth (no drag, white sensor noise of 0.1 degree), the damping refit, and the models.

Each accuracy tolerance is about three times the largest error measured, stated next to it.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import NOISE_SD, plant_recordings, white_noise_imu

from pendulab.sensors import Potentiometer
from pendulab.servo_pendulum import PlantIdentification, identify_plant
from pendulab.servo_pendulum.truth import PendulumTruth, ServoTruth, TruthModel

WN, ZETA, POLE, DC, K, TS = 6.5, 0.02, -12.0, 1.05, -0.7, 0.01
GAMMA = DC * POLE**2
# Small commands keep the pendulum within a few degrees (linear); delays off the grid.
PLANT_STEPS = [(0.05, 0.023), (-0.05, 0.047), (0.08, 0.061), (-0.08, 0.034)]
TRUTH = TruthModel(
    pendulum=PendulumTruth(WN, ZETA, quadratic_drag=0.0),
    servo=ServoTruth(pole_ccw=POLE, pole_cw=POLE, dc_gain_ccw=DC, dc_gain_cw=DC),
    imu=white_noise_imu(NOISE_SD),
    potentiometer=Potentiometer(noise=NOISE_SD),
    plant_gain=K,
    sample_time=TS,
)


@pytest.fixture(scope="module")
def recordings():
    return plant_recordings(TRUTH, PLANT_STEPS, seed=80, folder="folder/")


def test_identify_plant_recovers_gain_and_delays():
    recordings = plant_recordings(TRUTH, PLANT_STEPS, seed=60)
    result = identify_plant(recordings, GAMMA, POLE, WN, ZETA)
    assert result.plant_gain == pytest.approx(K, rel=0.002)  # measured 0.060 %
    for fit, (u, delay) in zip(result.steps, PLANT_STEPS, strict=True):
        assert abs(fit.delay - delay) <= 0.5 * TS  # measured 0.15 Ts (quarter-sample grid)
        assert fit.gain == pytest.approx(K, rel=0.02)  # measured 0.70 %
        assert fit.step.amplitude == pytest.approx(u)
    assert result.delay == max(f.delay for f in result.steps)
    # K is the least-squares gain over all steps at once: sum <y, y1> / sum <y1, y1>.
    num = sum(f.measured @ f.unit_response for f in result.steps)
    den = sum(f.unit_response @ f.unit_response for f in result.steps)
    assert result.plant_gain == pytest.approx(num / den, rel=1e-12)
    # The pendulum is the one given, not refitted.
    assert (result.natural_frequency, result.damping_ratio) == (WN, ZETA)


def test_identify_plant_needs_recordings():
    with pytest.raises(ValueError):
        identify_plant([], 100.0, -10.0, 7.0, 0.02)


# The fits below are the slow part of this file; each is made once, inside one test.
def test_damping_refit_from_above_recovers_zeta_K_and_the_per_step_table(recordings):
    refit = identify_plant(recordings, GAMMA, POLE, WN, 2 * ZETA, fit_pendulum_damping=True)
    assert refit.damping_ratio == pytest.approx(ZETA, rel=0.005)  # measured 0.098 %
    assert refit.pendulum_a1 == pytest.approx(2 * ZETA * WN, rel=0.005)
    assert refit.plant_gain == pytest.approx(K, rel=0.004)  # measured 0.043 %
    assert refit.natural_frequency == WN
    assert refit.servo_gain == GAMMA and refit.servo_pole == POLE
    for fit, (_u, delay) in zip(refit.steps, PLANT_STEPS, strict=True):
        assert abs(fit.delay - delay) <= 0.6 * TS  # measured 0.20 Ts
    assert refit.delay == max(s.delay for s in refit.steps)
    table = refit.table()
    assert list(table.columns) == [
        "recording",
        "u (rad)",
        "dead time (s)",
        "own K",
        "error over 5 s (%)",
    ]
    assert list(table["recording"]) == [f"plant{i}" for i in range(len(PLANT_STEPS))]
    np.testing.assert_allclose(table["u (rad)"], [u for u, _ in PLANT_STEPS], atol=1e-4)
    np.testing.assert_allclose(table["dead time (s)"], [d for _, d in PLANT_STEPS], atol=0.6 * TS)
    np.testing.assert_allclose(table["own K"], K, rtol=0.02)  # measured 0.62 %
    # The error column: 100 ||y - K y1|| / ||y|| over the window after the step, recomputed here.
    for window in (5.0, 2.0):
        column = refit.table(window)[f"error over {window:g} s (%)"]
        for value, s in zip(column, refit.steps, strict=True):
            inside = (s.t >= s.step.time) & (s.t < s.step.time + window)
            residual = s.measured[inside] - refit.plant_gain * s.unit_response[inside]
            expected = 100 * np.linalg.norm(residual) / np.linalg.norm(s.measured[inside])
            assert value == pytest.approx(expected, abs=0.006)
            assert 0 < value < 30


def test_damping_refit_from_below_and_the_bias_without_it(recordings):
    result = identify_plant(recordings, GAMMA, POLE, WN, 0.5 * ZETA, fit_pendulum_damping=True)
    assert result.damping_ratio == pytest.approx(ZETA, rel=0.005)  # measured 0.18 %
    assert result.plant_gain == pytest.approx(K, rel=0.004)  # measured 0.13 %
    wrong = identify_plant(recordings, GAMMA, POLE, WN, 2 * ZETA, fit_pendulum_damping=False)
    assert wrong.damping_ratio == 2 * ZETA
    # The resonant part scales like K / a1: doubling a1 pushes |K| up far beyond the refit's error.
    assert abs(wrong.plant_gain / K - 1) > 0.15  # measured 29 %
    assert abs(wrong.plant_gain) > abs(K)


def test_plant_models_agree():
    gain, gamma, p, a1, a0 = -0.9, 240.0, -14.7, 0.3, 62.0
    wn, zeta = np.sqrt(a0), a1 / (2 * np.sqrt(a0))
    result = PlantIdentification(
        plant_gain=gain,
        servo_gain=gamma,
        servo_pole=p,
        natural_frequency=wn,
        damping_ratio=zeta,
        steps=[],
    )
    assert result.pendulum_a1 == pytest.approx(a1, rel=1e-15)
    assert result.pendulum_a0 == pytest.approx(a0, rel=1e-15)
    tf, ss = result.transfer_function, result.state_space
    # Same characteristic polynomial; the double servo pole makes the eigenvalues themselves
    # sensitive at the sqrt(machine epsilon) level, hence the absolute tolerance on them.
    expected_den = np.polymul([1, -2 * p, p**2], [1, a1, a0])
    np.testing.assert_allclose(np.poly(np.asarray(ss.A)), expected_den, rtol=1e-10)
    np.testing.assert_allclose(tf.den[0][0] / tf.den[0][0][0], expected_den, rtol=1e-12)
    np.testing.assert_allclose(
        np.sort_complex(np.linalg.eigvals(np.asarray(ss.A))),
        np.sort_complex(tf.poles()),
        atol=1e-5,
    )
    for w in (0.5, 7.9, 14.7, 60.0):
        s = 1j * w
        by_hand = gain * gamma * s**2 / ((s - p) ** 2 * (s**2 + a1 * s + a0))
        assert complex(tf(s)) == pytest.approx(by_hand, rel=1e-10)
        assert complex(ss(s)) == pytest.approx(by_hand, rel=1e-8)
    assert result.numerator_gain == pytest.approx(gain * gamma, rel=1e-15)
