"""The thesis' §3.3–3.4 numbers (:mod:`pendulab.published.thesis_pid`) and their checks.

Expected values are recomputed here by hand from the printed numbers; the
printed closed loop ``G1(s)`` is compared with our model's closed loop.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

from pendulab.cartpole.angle_loop import angle_pid
from pendulab.cartpole.feedback_law import angle_feedback, closed_loop_poles
from pendulab.published import CLAIMS, THESIS, VALUES, get, lab_report, thesis_model, thesis_pid


def checks(key):
    return [c for c in thesis_pid.consistency_checks() if c.key == key]


def test_entries_are_well_formed_and_do_not_collide():
    keys = [entry.key for entry in thesis_pid._ENTRIES]
    assert len(keys) == len(set(keys))
    assert not set(keys) & (set(thesis_model.VALUES) | set(lab_report.VALUES))
    assert not set(thesis_pid.CLAIMS) & (set(thesis_model.CLAIMS) | set(lab_report.CLAIMS))
    for key, entry in thesis_pid.VALUES.items():
        assert VALUES[key] is entry and entry.document == THESIS
        assert entry.section.startswith("§") and entry.description
        assert 0 < entry.tolerance < 1
        assert key.split(".")[0] in ("pid", "rootlocus", "pulse")
    assert set(thesis_pid.CLAIMS) <= set(CLAIMS)


def test_values_as_printed():
    assert get("rootlocus.k").value == 260.0
    assert (get("rootlocus.kp").value, get("rootlocus.kd").value) == (150.8, 21.45)
    assert get("rootlocus.target").value == -3.38 + 1.2j
    assert get("rootlocus.omega_n").printed == "−0.824"
    assert (get("pid.kp").value, get("pid.ki").value, get("pid.kd").value) == (100, 1, 20)


def test_the_gains_follow_from_the_printed_time_constants_not_the_zeros():
    by_time_constants, by_zeros = checks("rootlocus.kp")
    assert by_time_constants.consistent and not by_zeros.consistent
    assert by_zeros.recomputed == pytest.approx(260 * (1 / 3 + 1 / 4))
    kd_time_constants, kd_zeros = checks("rootlocus.kd")
    assert kd_time_constants.recomputed == pytest.approx(260 * 0.33 * 0.25)
    assert kd_time_constants.consistent and not kd_zeros.consistent
    assert all(c.consistent for c in checks("rootlocus.ki"))


def test_the_design_arithmetic():
    (omega_n,) = checks("rootlocus.omega_n")
    assert omega_n.recomputed == pytest.approx(-4 / 4.75) and not omega_n.consistent
    (omega_d,) = checks("rootlocus.omega_d")
    assert omega_d.recomputed == pytest.approx(4 / 4.75 * math.sqrt(1 - 0.95**2))
    assert not omega_d.consistent
    (target,) = checks("rootlocus.target")
    assert not target.consistent
    (zeta,) = checks("rootlocus.zeta")
    assert zeta.recomputed == pytest.approx(3.38 / abs(3.38 + 1.2j)) and zeta.consistent


def test_g1_is_the_closed_loop_of_150_260_21_not_of_100_1_20():
    for key in ("pid.g1_den3", "pid.g1_den2", "pid.g1_den1"):
        stated, rounded, *rest = checks(key)
        assert not stated.consistent, key
        assert rounded.consistent, key
    (with_150_8,) = checks("pid.g1_den2")[2:]
    assert not with_150_8.consistent  # 150.8 gives 0.0015048, not the printed 0.001496


def test_printed_g1_has_the_poles_of_our_model_with_150_260_21():
    G1 = ct.minreal(thesis_pid.closed_loop_transfer_function(), verbose=False)
    ours = closed_loop_poles(angle_feedback(angle_pid(150.0, 260.0, 21.0)))
    # Measured: 0.019 rad/s apart at most (2.2e-4 of the fast pole), the dominant pair 0.24 %
    # apart (G1's 0.00022 has two digits).
    printed = np.sort_complex(G1.poles())
    assert np.abs(printed - ours).max() / np.abs(ours).max() < 1e-3
    assert printed[-1] == pytest.approx(ours[-1], rel=7e-3)


def test_other_findings():
    (settling,) = checks("pid.claimed_settling_time")
    assert settling.recomputed == 5.0 and not settling.consistent
    (impulse,) = checks("cartpole.impulse")
    assert impulse.consistent and impulse.recomputed == pytest.approx(1.0)
    assert {c.published.section for c in thesis_pid.consistency_checks("§3.4")} == {"§3.4"}
