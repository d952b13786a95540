"""Damping that grows with amplitude: the straight-line fit of chapter 1 against known truths."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from pendulab.synthesis import (
    Experiment,
    ImuTruth,
    PendulumTruth,
    TruthModel,
    simulate_experiment,
)

from pendulab.identification import fit_amplitude_damping, local_damping


def _fit(viscous: float, drag: float):
    truth = TruthModel(
        pendulum=PendulumTruth(natural_frequency=6.0, damping_ratio=viscous, quadratic_drag=drag),
        imu=ImuTruth(complementary_filter=False, white_noise=0.0),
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
