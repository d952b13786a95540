"""The PID and the FOPID tuned by the same search, under the same constraints."""

from __future__ import annotations

import pytest

from pendulab.cartpole import fopid_tuning as tuning
from pendulab.fractional import FOPID

GAINS = (150.0, 260.0, 21.0)


def test_the_thesis_pid_is_feasible_and_its_own_reference():
    # peak 0.041 rad, settling 1.56 s, peak force 91.4 N, crossover 95.3 rad/s: all inside.
    score = tuning.evaluate(FOPID(*GAINS))
    assert score.feasible and score.route == "exact"
    relative = tuning.evaluate(FOPID(*GAINS), reference_itae=score.metrics.itae)
    assert relative.cost == pytest.approx(1.0, rel=1e-12)


def test_violations_are_counted_relative_to_the_bound():
    tight = tuning.TuningConstraints(max_force=50.0)
    score = tuning.evaluate(FOPID(*GAINS), tight)
    assert score.violations["force"] == pytest.approx(score.metrics.peak_force / 50.0 - 1.0)
    assert not score.feasible


def test_an_unstable_loop_costs_the_most():
    score = tuning.evaluate(FOPID(*GAINS, 0.35, 1.1))
    assert score.reason == "unstable" and score.metrics is None
    with pytest.raises(ValueError, match="unstable"):
        tuning.tune(FOPID(*GAINS, 0.35, 1.1), orders_free=True, max_evaluations=5)


@pytest.fixture(scope="module")
def pid_result():
    return tuning.tune(FOPID(*GAINS), orders_free=False, max_evaluations=40)


def test_the_pid_search_improves_and_stays_feasible(pid_result):
    # 40 evaluations from the thesis' PID: ITAE 40 times lower (cost 0.0247), still feasible
    # when scored again exactly.
    assert pid_result.best.cost < 0.05 * pid_result.start.cost
    assert pid_result.verified.feasible and pid_result.best.controller.is_integer
    assert pid_result.verified.cost == pytest.approx(pid_result.best.cost, rel=1e-9)
    assert pid_result.history[-1] == pid_result.best.cost
    again = tuning.tune(FOPID(*GAINS), orders_free=False, max_evaluations=40)
    assert again.best.controller == pid_result.best.controller  # deterministic


def test_the_fopid_search_from_the_tuned_pid_cannot_do_worse(pid_result):
    # Its start is the 40-evaluation PID (λ = μ = 1); 25 evaluations reach λ = 1.05, μ = 1.1,
    # cost 0.70 of the start's; the Oustaloup route's cost and the direct solver's agree there
    # to 9.6e-5 (the tolerance allows the filter's 0.7 % on other points).
    best = pid_result.best.controller
    result = tuning.tune(
        FOPID(best.kp, best.ki, best.kd, 1.0, 1.0), orders_free=True, max_evaluations=25
    )
    assert result.best.cost <= result.start.cost
    assert result.verified.feasible
    assert result.verified.cost == pytest.approx(result.best.cost, rel=0.02)


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="max_evaluations"):
        tuning.tune(FOPID(*GAINS), orders_free=False, max_evaluations=0)
    with pytest.raises(ValueError, match="max_force"):
        tuning.TuningConstraints(max_force=-1.0)
