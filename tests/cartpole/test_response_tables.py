"""The controllers' pulse responses as one table (:mod:`pendulab.cartpole.response_tables`).

Independent routes: the poles written in the table, read back, against
``control.feedback`` of ``P_pend`` and ``C(s)`` (no ``minreal``, the pole at
the origin dropped by hand); the PID's slow pole against its closed form
``-(ki - b g)/(kp - (M + m) g)``; the peak force of a proportional controller
against ``kp`` times the largest ``|theta|`` (``F = -kp theta`` exactly); the
survival angle against :func:`~pendulab.cartpole.lqr_baseline.survives` on either
side of it, and a force limit that never widens the range.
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
    survival_table,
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
    # Four decimals: measured up to 4.2e-5 rad/s, the rounding (at most 5e-5).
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
    # F = -kp theta at every sample: measured 0.012 N, the rounding to 0.1 N (at most 0.05).
    assert float(table.loc["P 10", "peak F (N)"]) == pytest.approx(expected, abs=0.051)


def test_settling_says_why_there_is_none(runs, table):
    assert table.loc["P 10", "settling (s)"] == "unstable"
    assert table.loc["PI 100/1", "settling (s)"] == "not settled"
    assert float(table.loc["PID 100/1/20", "settling (s)"]) < 5.0
    assert (
        settling_text(runs["PID 100/1/20"], digits=1)
        == f"{runs['PID 100/1/20'].settling_time:.1f}"
    )


def test_negative_numbers_have_a_unicode_minus_and_no_negative_zero(table):
    text = " ".join(table.to_numpy().ravel())
    assert "-" not in text
    assert table.loc["PID 100/1/20", "cart drift (m/s)"].startswith("−")
    assert not re.search(r"−0\.0+(?![\d])", text)


def test_bad_input():
    with pytest.raises(ValueError, match="no results"):
        disturbance_table({})
    with pytest.raises(ValueError, match="expected a DisturbanceRejection"):
        disturbance_table({"bad": 1.0})
    with pytest.raises(ValueError, match="expected a DisturbanceRejection"):
        settling_text(None)


# --------------------------------------------------------------------------- survival
@pytest.fixture(scope="module")
def survival():
    from pendulab.cartpole.lqr_baseline import lqr_law

    controllers = {"LQR": lqr_law(), "PID 100/1/20": angle_pid(*GAINS["PID 100/1/20"])}
    return survival_table(controllers, force_limits=(None, 20.0), tolerance=0.01)


def test_survival_table_brackets_the_boundary(survival):
    from pendulab.cartpole.lqr_baseline import lqr_law, survives

    angle = float(survival.loc["LQR", "any force (rad)"])
    # Measured: the LQR recovers from 0.5952 rad and falls from 0.597; the table says 0.59.
    assert survives(lqr_law(), angle)
    assert not survives(lqr_law(), angle + 0.02)


def test_a_force_limit_never_widens_the_range(survival):
    # Measured: 0.595 → 0.515 rad (LQR) and 1.522 → 1.233 rad (PID) with 20 N.
    assert list(survival.columns) == ["any force (rad)", "|F| ≤ 20 N (rad)"]
    assert (survival["|F| ≤ 20 N (rad)"] < survival["any force (rad)"]).all()
    assert survival.index.name == "controller"


def test_survival_table_bad_input():
    with pytest.raises(ValueError, match="no controllers"):
        survival_table({})
    with pytest.raises(ValueError, match="no force limits"):
        survival_table({"P": angle_pid(10, 0, 0)}, force_limits=())
    with pytest.raises(ValueError, match="positive and finite"):
        survival_table({"P": angle_pid(10, 0, 0)}, force_limits=(-1.0,))
