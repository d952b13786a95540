"""The controllers' pulse responses as one table (:mod:`pendulab.cartpole.response_tables`).

Independent routes: the poles written in the table, read back, against
``control.feedback`` of ``P_pend`` and ``C(s)`` (no ``minreal``, the pole at
the origin dropped by hand); the PID's slow pole against its closed form
``-(ki - b g)/(kp - (M + m) g)``; the peak force of a proportional controller
against ``kp`` times the largest ``|theta|`` (``F = -kp theta`` exactly).
"""

from __future__ import annotations

import re

import control as ct
import numpy as np
import pytest

from pendulab.cartpole.angle_loop import angle_pid, disturbance_rejection
from pendulab.cartpole.model import THESIS_PARAMETERS, pendulum_tf
from pendulab.cartpole.response_tables import (
    DISTURBANCE_COLUMNS,
    disturbance_table,
    settling_text,
)

GAINS = {
    "P 10": (10.0, 0.0, 0.0),
    "PI 100/1": (100.0, 1.0, 0.0),
    "PID 100/1/20": (100.0, 1.0, 20.0),
}


@pytest.fixture(scope="module")
def runs():
    return {label: disturbance_rejection(angle_pid(*gains)) for label, gains in GAINS.items()}


@pytest.fixture(scope="module")
def table(runs):
    return disturbance_table(runs)


def _read_roots(text: str) -> np.ndarray:
    """'−4.9120, −0.0908 ± 20.5748j' back to complex numbers, each pair as two."""
    values = []
    for part in text.replace("−", "-").split(", "):
        pair = re.fullmatch(r"(-?[\d.]+) ± ([\d.]+)j", part)
        if pair:
            re_, im = float(pair[1]), float(pair[2])
            values += [complex(re_, im), complex(re_, -im)]
        else:
            values.append(complex(float(part)))
    return np.sort_complex(np.array(values))


def test_rows_and_columns(table):
    assert list(table.index) == list(GAINS)
    assert table.index.name == "controller"
    assert tuple(table.columns) == DISTURBANCE_COLUMNS


@pytest.mark.parametrize("label", list(GAINS))
def test_poles_read_back_match_control_feedback(table, label):
    C = angle_pid(*GAINS[label]).transfer_function()
    poles = np.asarray(ct.feedback(pendulum_tf(), C).poles(), complex)
    if GAINS[label][1]:  # the integrator's pole at the origin cancels P_pend's zero
        poles = np.delete(poles, np.argmin(np.abs(poles)))
    written = _read_roots(table.loc[label, "closed-loop poles (rad/s)"])
    # Four decimals: measured differences below 5e-5 rad/s (the rounding).
    assert written == pytest.approx(np.sort_complex(poles), abs=6e-5)


def test_slow_pole_of_the_pid_is_not_written_as_zero(table):
    p = THESIS_PARAMETERS
    kp, ki, _ = GAINS["PID 100/1/20"]
    slow = -(ki - p.cart_friction * p.gravity) / (kp - (p.cart_mass + p.pole_mass) * p.gravity)
    written = _read_roots(table.loc["PID 100/1/20", "closed-loop poles (rad/s)"])
    nearest = written[np.argmin(np.abs(written))]
    # Closed form −2.040e-4 rad/s; written to four decimals as −0.0002.
    assert nearest.real == pytest.approx(slow, abs=6e-5)
    assert nearest.real < 0


def test_peak_force_of_a_proportional_controller_is_kp_times_the_largest_angle(runs, table):
    theta = np.asarray(runs["P 10"].response.outputs[2], float)
    expected = GAINS["P 10"][0] * np.max(np.abs(theta))
    # F = -kp theta at every sample: equal to the written rounding (0.05 N).
    assert float(table.loc["P 10", "peak force (N)"]) == pytest.approx(expected, abs=0.051)


def test_settling_says_why_there_is_none(runs, table):
    assert table.loc["P 10", "settling time (s)"] == "unstable"
    assert table.loc["PI 100/1", "settling time (s)"] == "not settled"
    assert float(table.loc["PID 100/1/20", "settling time (s)"]) < 5.0
    assert settling_text(runs["PID 100/1/20"], digits=1) == f"{runs['PID 100/1/20'].settling_time:.1f}"


def test_negative_numbers_have_a_unicode_minus_and_no_negative_zero(table):
    text = " ".join(table.to_numpy().ravel())
    assert "-" not in text
    assert table.loc["PID 100/1/20", "final cart velocity (m/s)"].startswith("−")
    assert not re.search(r"−0\.0+(?![\d])", text)


def test_bad_input():
    with pytest.raises(ValueError, match="no results"):
        disturbance_table({})
    with pytest.raises(ValueError, match="expected a DisturbanceRejection"):
        disturbance_table({"bad": 1.0})
    with pytest.raises(ValueError, match="expected a DisturbanceRejection"):
        settling_text(None)
