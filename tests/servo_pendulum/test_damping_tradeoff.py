"""The K-damping trade-off (:mod:`pendulab.servo_pendulum.damping_tradeoff`).

Two independent routes: at ``omega_n`` the pendulum factor of ``G`` is ``1 / (j a1 omega_n)``,
so scaling the damping by ``f`` divides the peak by exactly ``f``; and the oscillation a step
leaves is measured on the simulated step response (python-control), by least squares on the
pendulum's decaying mode once the servo's fast modes have died out.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab.servo_pendulum.damping_tradeoff import damping_tradeoff
from pendulab.servo_pendulum.models import full_plant_tf
from pendulab.servo_pendulum.plant_gain import PlantIdentification

K, GAMMA, POLE, WN, ZETA = -0.87, 241.0, -14.7, 7.9, 0.022
STEP = np.pi / 6


def _plant(zeta=ZETA):
    return PlantIdentification(K, GAMMA, POLE, WN, zeta, [])


def _simulated_oscillation(zeta):
    """Initial amplitude of the pendulum mode, fitted to the simulated step after 2 s."""
    G = full_plant_tf(K, GAMMA, POLE, WN, zeta)
    t = np.linspace(0.0, 12.0, 4801)
    response = STEP * ct.step_response(G, T=t).outputs
    late = t >= 2.0  # the servo's modes: e^(-14.7 * 2) ~ 1e-13 of their start
    t, response = t[late], response[late]
    pole = min(G.poles(), key=lambda p: abs(p - 1j * WN))
    decay = np.exp(pole.real * t)
    basis = np.column_stack([decay * np.cos(pole.imag * t), decay * np.sin(pole.imag * t)])
    (c, s), *_ = np.linalg.lstsq(basis, response, rcond=None)
    return np.hypot(c, s)


@pytest.mark.parametrize("factor", [2.0, 3.0, 0.5])
def test_the_peak_scales_by_the_damping_factor(factor):
    result = damping_tradeoff(_plant(), STEP, factor)
    assert result.factor == factor
    # Measured: 4.4e-15 relative (rounding only); allowed 1e-13.
    assert result.peak_ratio == pytest.approx(factor, rel=1e-13)


@pytest.mark.parametrize("zeta", [0.01, 0.022, 0.05])
def test_the_oscillation_change_against_the_simulated_step(zeta):
    result = damping_tradeoff(_plant(zeta), STEP, 2.0)
    simulated = 100 * (1 - _simulated_oscillation(2 * zeta) / _simulated_oscillation(zeta))
    # Measured: at most 2.9e-10 percentage points (over the three damping ratios).
    assert result.oscillation_change == pytest.approx(simulated, abs=1e-9)
    # Doubling the damping halves the peak but changes the oscillation by a few % only.
    assert abs(result.oscillation_change) < 10


@pytest.mark.parametrize(("amplitude", "factor"), [(0.0, 2.0), (np.nan, 2.0), (STEP, 0.0)])
def test_bad_input_is_refused(amplitude, factor):
    with pytest.raises(ValueError):
        damping_tradeoff(_plant(), amplitude, factor)
