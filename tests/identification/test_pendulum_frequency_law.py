"""The frequency law the damped-sinusoid fit uses, checked against the exact pendulum.

The fit writes the frequency in the amplitude ``a`` of the *fundamental*:
``omega / omega_0 = 1 - a^2/16 + a^4/1024``. In the peak amplitude ``A`` the
same law reads ``1 - A^2/16 + A^4/3072``, because the third harmonic makes
``A = a - a^3/192``. Both are checked here against an integrated pendulum.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.special import ellipk


def _fundamental(peak: float) -> tuple[float, float]:
    """Exact frequency ratio and fundamental amplitude of a pendulum released at ``peak`` (rad)."""
    ratio = np.pi / (2 * ellipk(np.sin(peak / 2) ** 2))  # omega / omega_0, omega_0 = 1
    period = 2 * np.pi / ratio
    t = np.linspace(0.0, period, 4097)
    solution = solve_ivp(
        lambda _t, x: [x[1], -np.sin(x[0])],
        (0, period),
        [peak, 0.0],
        t_eval=t,
        rtol=1e-12,
        atol=1e-14,
        method="DOP853",
    )
    theta = solution.y[0][:-1]
    phase = 2 * np.pi * t[:-1] / period
    return float(ratio), float(2 * np.mean(theta * np.cos(phase)))


@pytest.mark.parametrize("peak", [0.35, 0.7, 1.0])
def test_frequency_law_in_the_fundamental_amplitude(peak):
    ratio, a = _fundamental(peak)
    error = abs(1 - a**2 / 16 + a**4 / 1024 - ratio)
    # The next term is O(a^6): measured error / a^6 = 1.5e-5 to 1.6e-5 at 0.35, 0.7 and 1 rad.
    assert error < 5e-5 * a**6
    # The peak amplitude's coefficient (1/3072) applied to the fundamental is far worse.
    assert abs(1 - a**2 / 16 + a**4 / 3072 - ratio) > 10 * error
    # And in the peak amplitude the law holds with 1/3072 (measured 5.8e-8 to 3.3e-5).
    assert abs(1 - peak**2 / 16 + peak**4 / 3072 - ratio) < 1e-4 * peak**6
    # The third harmonic: peak = a - a^3/192 + O(a^5) (measured 2.1e-4 at 1 rad).
    assert peak == pytest.approx(a - a**3 / 192, abs=6e-4 * a**5)
