"""Damping that grows with amplitude (:mod:`pendulab.identification.amplitude_damping`): local
damping ratios of closed-form oscillations, and the straight-line fit against known truths.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from helpers import white_noise_imu

from pendulab.identification import fit_amplitude_damping, local_damping
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.truth import PendulumTruth, TruthModel


def damped_cosine(t, zeta, wn, amplitude=1.0):
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    return amplitude * np.exp(-sigma * t) * np.cos(wd * t)


@pytest.mark.parametrize("zeta", [0.005, 0.01, 0.05])
def test_local_damping_of_a_linear_oscillator_is_constant(zeta):
    wn, dt = 2 * np.pi, 0.001
    # 20 s: the last tenth, whose median is the rest value, spans two whole periods.
    t = np.arange(0.0, 20.0, dt)
    frame = local_damping(t, damped_cosine(t, zeta, wn))
    assert list(frame.columns) == ["time", "amplitude", "damping_ratio"]
    assert len(frame) >= 30
    # Same-sign peaks one period apart: ln(A_k / A_k+2) / (2 pi) = sigma / omega_d = zeta / sqrt(1
    # - zeta^2).
    # (Swings under 1 % of the release are left out: there the small error of the median rest
    # value, relative to the swing, is no longer negligible.)
    large = frame["amplitude"] > 0.01
    assert large.sum() >= 25
    np.testing.assert_allclose(
        frame.loc[large, "damping_ratio"], zeta / np.sqrt(1 - zeta**2), rtol=2e-3
    )
    np.testing.assert_allclose(
        frame.loc[large, "damping_ratio"], zeta, rtol=0.01 if zeta < 0.02 else 0.002 + zeta**2
    )
    assert np.all(np.diff(frame["amplitude"]) < 0)
    assert np.all(np.diff(frame["time"]) > 0)
    # Geometric mean of two peaks = the envelope at their mean time.
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    np.testing.assert_allclose(
        frame.loc[large, "amplitude"],
        (wd / wn) * np.exp(-sigma * frame.loc[large, "time"]),
        rtol=1e-3,
    )


def test_local_damping_with_an_offset():
    # The offset is removed with the rest value (the median of the last tenth); were it not, the
    # same-sign ratios (P + c)/(P' + c) would be off by about c/P, beyond 1 % for the late swings.
    zeta, wn, dt = 0.01, 2 * np.pi, 0.001
    t = np.arange(0.0, 20.0, dt)
    offset = 0.05
    frame = local_damping(t, damped_cosine(t, zeta, wn) + offset)
    np.testing.assert_allclose(frame["damping_ratio"], zeta, rtol=0.01)
    # The amplitude is measured from the rest value, not from zero.
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    np.testing.assert_allclose(
        frame["amplitude"], (wd / wn) * np.exp(-sigma * frame["time"]), rtol=0.01
    )


def test_local_damping_of_a_linear_oscillator_that_ends_mid_swing():
    # 12 s of zeta = 0.01 at 1 Hz: the last tenth (1.2 s) still swings at half the release
    # amplitude.
    zeta, wn, dt = 0.01, 2 * np.pi, 0.001
    t = np.arange(0.0, 12.0, dt)
    frame = local_damping(t, damped_cosine(t, zeta, wn))
    np.testing.assert_allclose(frame["damping_ratio"], zeta, rtol=0.05)


def test_local_damping_grows_with_amplitude_under_quadratic_drag():
    # The truth model with aerodynamic drag: equivalent zeta = zeta_v + 4 c A / (3 pi).
    truth = TruthModel(
        pendulum=PendulumTruth(2 * np.pi, 0.005, quadratic_drag=0.2),
        imu=white_noise_imu(0.0),
        sample_time=0.002,
    )
    frame = simulate_experiment(truth, Experiment("free", "pendulum", 20.0, initial_angle=0.3))
    local = local_damping(frame["t"].to_numpy(), frame["theta"].to_numpy())
    assert local["damping_ratio"].iloc[0] > 2 * local["damping_ratio"].iloc[-1]
    pendulum = truth.pendulum
    for _, row in local.iloc[[0, len(local) // 2, -1]].iterrows():
        expected = pendulum.equivalent_damping_ratio(row["amplitude"])
        assert row["damping_ratio"] == pytest.approx(expected, rel=0.1)


def _fit(viscous: float, drag: float):
    truth = TruthModel(
        pendulum=PendulumTruth(natural_frequency=6.0, damping_ratio=viscous, quadratic_drag=drag),
        imu=white_noise_imu(0.0),
    )
    record = simulate_experiment(truth, Experiment("free", "pendulum", 40.0, initial_angle=0.35))
    return fit_amplitude_damping(local_damping(record["t"].to_numpy(), record["theta"].to_numpy()))


@pytest.mark.parametrize("viscous, drag", [(0.0105, 0.13), (0.02, 0.05), (0.005, 0.3)])
def test_fit_recovers_viscous_damping_and_drag(viscous, drag):
    fit = _fit(viscous, drag)
    # The truth keeps sin(theta), which makes even purely viscous damping look slightly
    # amplitude-dependent. That part is the same with and without drag, so the drag is
    # measured against the same pendulum without it.
    baseline = _fit(viscous, 0.0)
    assert abs(baseline.quadratic_drag) < 0.1 * drag
    assert fit.quadratic_drag - baseline.quadratic_drag == pytest.approx(drag, rel=0.05)
    assert fit.viscous_damping_ratio == pytest.approx(viscous, rel=0.1)
    assert baseline.viscous_damping_ratio == pytest.approx(viscous, rel=0.02)


def test_fit_line_formula_and_too_few_points():
    amplitude = np.array([0.05, 0.1, 0.2, 0.3])
    zeta = 0.01 + 4 * 0.2 * amplitude / (3 * np.pi)
    fit = fit_amplitude_damping(pd.DataFrame({"amplitude": amplitude, "damping_ratio": zeta}))
    assert fit.viscous_damping_ratio == pytest.approx(0.01, rel=1e-12)
    assert fit.quadratic_drag == pytest.approx(0.2, rel=1e-12)
    np.testing.assert_allclose(fit.damping_ratio(amplitude), zeta, rtol=1e-12)
    with pytest.raises(ValueError, match="three"):
        fit_amplitude_damping(
            pd.DataFrame({"amplitude": amplitude[:2], "damping_ratio": zeta[:2]})
        )
