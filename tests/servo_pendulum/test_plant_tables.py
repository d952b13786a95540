"""Tables of the plant identification (:mod:`pendulab.servo_pendulum.plant_tables`).

The plant fits are built by hand from known numbers, and every cell is checked against an
independent route: the transfer function's coefficients and poles, closed-form errors, and the
state-space matrices of the report's §2.4.2 written out from their formulas.
"""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.data import StepEvent
from pendulab.servo_pendulum.models import full_plant_ss
from pendulab.servo_pendulum.plant_gain import PlantIdentification, PlantStepFit
from pendulab.servo_pendulum.plant_tables import (
    gain_table,
    plant_step_table,
    state_space_entries,
)

# K, gamma (1/s²), p (rad/s), omega_n (rad/s), zeta: close to the book's plant.
K, GAMMA, POLE, WN, ZETA = -0.87, 241.0, -14.7, 7.9, 0.022


def _plant(gain=K, zeta=ZETA, steps=()):
    return PlantIdentification(gain, GAMMA, POLE, WN, zeta, list(steps))


def _number(text: str) -> float:
    return float(text.replace("−", "-"))


def test_gain_table_against_the_transfer_function():
    truth = -0.92
    plants = {"first": _plant(), "second": _plant(gain=1.05 * truth, zeta=0.03)}
    table = gain_table(plants, truth)
    assert list(table.index) == ["first", "second"]
    for name, plant in plants.items():
        row = table.loc[name]
        G = plant.transfer_function
        # Each printed number is within half its last digit of the independent value.
        # K gamma is the leading numerator coefficient of G (the denominator is monic).
        assert _number(row["Kγ (1/s²)"]) == pytest.approx(G.num[0][0][0], abs=0.005)
        # zeta from the pendulum's poles of G, the pair nearest omega_n.
        pendulum = min(G.poles(), key=lambda p: abs(abs(p) - WN))
        assert _number(row["pendulum ζ"]) == pytest.approx(
            -pendulum.real / abs(pendulum), abs=5e-5
        )
        assert _number(row["K"]) == pytest.approx(plant.plant_gain, abs=5e-5)
    assert table.loc["second", "error against the truth's K (%)"] == "5.00"
    assert table.loc["first", "K"] == "−0.8700"  # Unicode minus


@pytest.mark.parametrize("truth", [0.0, np.nan])
def test_gain_table_needs_a_true_gain(truth):
    with pytest.raises(ValueError, match="true plant gain"):
        gain_table({"a": _plant()}, truth)


def _step(stem, amplitude, delay, relative_error):
    """A step whose recording is the common model's response times (1 + relative_error)."""
    t = np.arange(0.0, 8.0, 0.01)
    after = np.clip(t - 1.0 - delay, 0.0, None)
    unit = amplitude * np.exp(-0.2 * after) * np.sin(7.9 * after)
    return PlantStepFit(
        source=f"data/{stem}.csv",
        step=StepEvent(time=1.0, index=100, initial=0.0, final=amplitude),
        delay=delay,
        gain=1.1 * K,
        t=t,
        measured=(1 + relative_error) * K * unit,
        unit_response=unit,
    )


def test_plant_step_table_rows_and_errors():
    steps = [
        _step("plant_step_minus_pi_6", -np.pi / 6, 0.05, 0.10),
        _step("plant_step_plus_pi_9", np.pi / 9, 0.0375, 0.02),
    ]
    true = {"plant_step_minus_pi_6": 0.038, "plant_step_plus_pi_9": 0.041}
    table = plant_step_table(_plant(steps=steps), true)
    assert list(table.index) == ["u\u00a0=\u00a0−π/6", "u\u00a0=\u00a0+π/9"]
    assert list(table["fitted τ (ms)"]) == ["50.0", "37.5"]
    assert list(table["truth's τ (ms)"]) == ["38.0", "41.0"]
    assert list(table["τ error (ms)"]) == ["12.0", "−3.5"]
    assert list(table["this step's K"]) == ["−0.9570"] * 2
    # y = (1 + e) K u against K u: ||y - K u|| / ||y|| = e / (1 + e), whatever u is.
    errors = [_number(v) for v in table["common model's error, 5 s (%)"]]
    assert errors == pytest.approx([100 * 0.10 / 1.10, 100 * 0.02 / 1.02], abs=0.005)


def test_plant_step_table_needs_every_true_delay():
    steps = [_step("plant_step_plus_pi_6", np.pi / 6, 0.05, 0.0)]
    with pytest.raises(KeyError, match="plant_step_plus_pi_6"):
        plant_step_table(_plant(steps=steps), {})


def test_state_space_entries_are_the_formulas_of_section_2_4_2():
    system = full_plant_ss(K, GAMMA, POLE, WN, ZETA)
    keys = ["ss.A21", "ss.A22", "ss.A23", "ss.A24", "ss.A43", "ss.A44", "ss.B2", "ss.B4"]
    entries = state_space_entries(system, keys)
    alpha, beta = POLE**2, -2 * POLE  # the critically damped servo (s - p)²
    expected = [-(WN**2), -2 * ZETA * WN, -K * alpha, -K * beta, -alpha, -beta, K * GAMMA, GAMMA]
    assert list(entries) == keys
    assert list(entries.values()) == pytest.approx(expected, rel=1e-12)
    assert state_space_entries(system, ["C1", "D11"]) == {"C1": 1.0, "D11": 0.0}


@pytest.mark.parametrize("key", ["ss.E11", "ss.A55", "ss.B13", "ss.matrix"])
def test_state_space_entries_refuse_what_is_not_an_entry(key):
    with pytest.raises(ValueError, match="ss."):
        state_space_entries(full_plant_ss(K, GAMMA, POLE, WN, ZETA), [key])
