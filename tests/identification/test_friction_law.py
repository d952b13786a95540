"""The friction-law diagnostic (:mod:`pendulab.identification.friction_law`): half-cycle energy
losses against numerical half swings, refined extrema against the truth's, and which law the
decrements follow on truths unlike the report's pendulum (5 s at 1 kHz, mid-swing start, 0.1-degree
noise or a 0.09-degree encoder). Whole file: ~3 s.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import NOISE_SD, one_line, white_noise_imu
from scipy.integrate import quad, solve_ivp

from pendulab.identification.friction_law import (
    friction_law_figure_data,
    half_cycle_energy_loss,
    identify_friction_law,
    law_name,
    measure_half_cycles,
    model_key,
    select_model,
    swing_action,
)
from pendulab.sensors import Encoder
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.truth import PendulumTruth, TruthModel, free_swing

STEP = np.deg2rad(0.09)
WN = 9.4
LAWS = {
    "viscous": PendulumTruth(WN, 0.01, 0.0, 0.0),
    "coulomb": PendulumTruth(WN, 0.0, 0.0, 0.4),
    "quadratic": PendulumTruth(WN, 0.0, 0.02, 0.0),
}
COEFFICIENT = {
    "viscous": "damping_ratio",
    "coulomb": "coulomb_friction",
    "quadratic": "quadratic_drag",
}


def swing(pendulum, degrees, sensor, *, start=0.37, zero=-0.05):
    encoder = Encoder(STEP, zero_angle=zero) if sensor == "encoder" else None
    truth = TruthModel(
        pendulum=pendulum, imu=white_noise_imu(NOISE_SD), sample_time=1e-3, encoder=encoder
    )
    experiment = Experiment(
        "swing", "pendulum", 5.0, initial_angle=np.deg2rad(degrees), recording_start=start
    )
    frame = simulate_experiment(truth, experiment)
    return frame["t"].to_numpy(), frame["theta"].to_numpy()


def numerical_half_swing(amplitude, zeta, c, mu):
    """The next amplitude after a half swing from rest at ``amplitude``, by solve_ivp."""

    def rhs(_t, x):  # moving towards negative angles: dry friction pushes positive
        return [x[1], -(WN**2) * np.sin(x[0]) - 2 * zeta * WN * x[1] - c * abs(x[1]) * x[1] + mu]

    def stop(_t, x):
        return x[1]

    stop.terminal, stop.direction = True, 1
    solution = solve_ivp(
        rhs, (0, 10), [amplitude, -1e-14], events=stop, rtol=1e-12, atol=1e-14, method="DOP853"
    )
    return -solution.y_events[0][0][0]


@pytest.mark.parametrize("amplitude", [0.01, 0.35, 1.0, 2.6, 3.0])
def test_swing_action_is_the_integral(amplitude):
    integral, _ = quad(
        lambda th: np.sqrt(max(0.0, 2 * (np.cos(th) - np.cos(amplitude)))),
        -amplitude,
        amplitude,
        epsabs=1e-13,
        epsrel=1e-13,
    )
    # measured 6e-12 (at 0.01 rad, quad's own error) and 1e-14 elsewhere
    assert swing_action(amplitude) == pytest.approx(integral, rel=2e-11)


def test_swing_action_small_amplitude_limit():
    # pi A^2 / 2: the half-disk of the linear oscillator's phase portrait; measured 5.2e-6 at
    # 0.01 rad (the A^2/16 correction)
    assert swing_action(0.01) == pytest.approx(np.pi * 0.01**2 / 2, rel=1e-5)


@pytest.mark.parametrize("degrees", [20.0, 100.0, 150.0])
@pytest.mark.parametrize("zeta, c, mu", [(1e-3, 0, 0), (0, 1e-3, 0), (0, 0, 0.05)])
def test_half_cycle_energy_loss_is_the_numerical_half_swing(degrees, zeta, c, mu):
    # First order in the friction: measured 6e-4 to 5.5e-3 relative for these light losses
    # (the largest for viscous friction at 150 degrees).
    a = np.deg2rad(degrees)
    loss = np.cos(numerical_half_swing(a, zeta, c, mu)) - np.cos(a)
    assert half_cycle_energy_loss(a, zeta, c, mu, WN) == pytest.approx(loss, rel=0.015)


def test_half_cycle_energy_loss_of_dry_friction_is_exact_per_path():
    # mu times the path A + A' is the exact work of dry friction, at any amplitude (measured
    # 1e-11 relative): with the two amplitudes' mean as the amplitude.
    a = np.deg2rad(150.0)
    after = numerical_half_swing(a, 0.0, 0.0, 0.4)
    loss = half_cycle_energy_loss(0.5 * (a + after), 0.0, 0.0, 0.4, WN)
    assert loss == pytest.approx(np.cos(after) - np.cos(a), rel=1e-9)


@pytest.mark.parametrize("sensor", ["noise", "encoder"])
@pytest.mark.parametrize("degrees", [20.0, 100.0, 150.0])
def test_half_cycles_against_the_truth(degrees, sensor):
    pendulum = LAWS["quadratic"]
    t, theta = swing(pendulum, degrees, sensor)
    cycles = measure_half_cycles(t, theta)
    fine = 0.37 + np.arange(0.0, 5.0, 1e-5)
    angle, rate = free_swing(pendulum, np.deg2rad(degrees), fine)
    turns = np.flatnonzero(np.sign(rate[1:]) != np.sign(rate[:-1]))
    offset = 0.0 if sensor == "noise" else 0.05 - STEP / 2
    for time, value in zip(cycles.extremum_times, cycles.extremum_angles, strict=True):
        k = turns[np.argmin(np.abs(fine[turns] - 0.37 - time))]
        # measured within 4.9e-4 s and 8.1e-4 rad (noise; the encoder's 1.2e-4 s, 2.9e-4 rad)
        assert time == pytest.approx(fine[k] - 0.37, abs=1.5e-3)
        assert value == pytest.approx(angle[k] + offset, abs=2.5e-3)
    # The amplitude-corrected half periods give omega_n: measured within 1.3e-4 (relative);
    # the offset within 4.9e-4 rad (its error cancels on alternate extrema).
    assert cycles.natural_frequency == pytest.approx(WN, rel=4e-4)
    assert cycles.offset == pytest.approx(offset, abs=1.5e-3)
    assert cycles.quantization == (pytest.approx(STEP) if sensor == "encoder" else 0.0)


# Read by the encoder every law at every release gets its own name, except drag at 150 degrees
# (see below). Measured: the coefficient within 4.5e-4 (2.9e-3 for drag at 150 degrees), omega_n
# from the half periods within 1.9e-4.
@pytest.mark.parametrize("degrees", [20.0, 60.0, 100.0, 150.0])
@pytest.mark.parametrize("law", ["viscous", "coulomb", "quadratic"])
def test_each_law_is_told_apart(law, degrees):
    pendulum = LAWS[law]
    t, theta = swing(pendulum, degrees, "encoder")
    result = identify_friction_law(t, theta)
    name = COEFFICIENT[law]
    if law == "quadratic" and degrees == 150.0:
        # Losing 12 degrees per half swing, drag strains the first-order energy balance
        # (~1e-3 of the loss) beyond the encoder's precision: a spurious extra term (mu 0.5 %
        # of a dry friction's typical size) is let in. The ODE fit (free_swing) is exact here.
        assert "quadratic" in result.terms
    else:
        assert result.law == law
        assert result.terms == (law,)
    assert getattr(result, name) == pytest.approx(getattr(pendulum, name), rel=9e-3)
    assert result.natural_frequency == pytest.approx(WN, rel=6e-4)
    assert result.criterion[model_key(result.terms)] <= min(result.criterion.values()) + 2.0


@pytest.mark.parametrize("law", ["viscous", "coulomb", "quadratic"])
def test_with_noise_a_law_is_never_mistaken_for_another(law):
    # 0.1-degree noise, 20 and 60 degrees, ten seeds each: measured 56 of the 60 right; the
    # four misses add a term to the right one (quadratic + coulomb for viscous friction once),
    # never name another single law. ~1 s per law.
    names = []
    for degrees in (20.0, 60.0):
        for seed in range(10):
            truth = TruthModel(
                pendulum=LAWS[law], imu=white_noise_imu(NOISE_SD), sample_time=1e-3, seed=seed
            )
            experiment = Experiment(
                "swing", "pendulum", 5.0, initial_angle=np.deg2rad(degrees), recording_start=0.37
            )
            frame = simulate_experiment(truth, experiment)
            names.append(identify_friction_law(frame["t"], frame["theta"]).law)
    assert names.count(law) >= 16
    assert set(names) <= {law, "mixed"}


def test_mixed_friction_is_reported_as_mixed():
    # Viscous plus dry friction read by the encoder, 60 degrees: measured zeta 0.8 %, mu 1.4 %.
    pendulum = PendulumTruth(10.9, 0.004, 0.0, 0.35)
    t, theta = swing(pendulum, 60.0, "encoder")
    result = identify_friction_law(t, theta)
    assert result.law == "mixed"
    assert result.terms == ("viscous", "coulomb")
    assert result.damping_ratio == pytest.approx(0.004, rel=0.03)
    assert result.coulomb_friction == pytest.approx(0.35, rel=0.05)


@pytest.mark.parametrize(
    "law, degrees, slope_sign",
    [("viscous", 60.0, 0), ("coulomb", 20.0, -1), ("quadratic", 100.0, 1)],
)
def test_figure_data_shows_the_signature(law, degrees, slope_sign):
    t, theta = swing(LAWS[law], degrees, "encoder")
    data = friction_law_figure_data(identify_friction_law(t, theta))
    half_cycles, laws = data["half_cycles"], data["laws"]
    assert list(half_cycles.columns) == ["amplitude", "decrement", "equivalent_damping_ratio"]
    assert list(laws.columns) == ["amplitude", "viscous", "quadratic", "coulomb", "selected"]
    assert np.all(half_cycles["decrement"] > 0)
    zeta = half_cycles["equivalent_damping_ratio"].to_numpy()
    amplitude = half_cycles["amplitude"].to_numpy()
    slope = np.polyfit(amplitude, zeta, 1)[0] * np.ptp(amplitude) / np.mean(zeta)
    # Relative change of zeta_eq over the amplitudes seen: measured -0.02 % (viscous), -41 %
    # (coulomb, 20 degrees), +35 % (quadratic, 100 degrees).
    if slope_sign == 0:
        assert abs(slope) < 0.01
        assert zeta == pytest.approx(0.01, rel=0.03)
    else:
        assert slope * slope_sign > 0.15
    # The selected law's curve goes through the half cycles: measured 0.3-1.3 % rms.
    curve = np.interp(amplitude, laws["amplitude"], laws["selected"])
    assert np.sqrt(np.mean((zeta / curve - 1) ** 2)) < 0.04
    np.testing.assert_array_equal(laws["selected"], laws[law])


def test_model_choice_rule():
    criterion = {"none": 10.0, "viscous": 1.5, "viscous+coulomb": 0.0, "coulomb": 9.0}
    # viscous is within 2 of the best and has fewer terms
    assert select_model(criterion) == "viscous"
    criterion["viscous"] = 2.5
    assert select_model(criterion) == "viscous+coulomb"
    assert model_key(()) == "none" and model_key(("viscous", "coulomb")) == "viscous+coulomb"
    assert law_name(()) == "none" and law_name(("coulomb",)) == "coulomb"
    assert law_name(("viscous", "quadratic")) == "mixed"


@pytest.mark.parametrize(
    "t, theta, message",
    [
        (np.arange(10) * 0.01, np.zeros(10), "too short"),
        (np.arange(300) * 0.01, np.full(300, 0.2), "does not oscillate"),
        (np.arange(300) * 0.01, np.r_[np.sin(np.arange(299)), np.inf], "NaN or infinite"),
        (np.arange(300) * 0.01, np.zeros(299), "same length"),
        (np.arange(150) * 0.01, 0.1 * np.cos(8 * np.arange(150) * 0.01), "friction law needs"),
    ],
)
def test_bad_records_raise_one_line_value_errors(t, theta, message):
    with pytest.raises(ValueError, match=message) as error:
        identify_friction_law(t, theta)
    assert one_line(str(error.value))
