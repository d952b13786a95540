"""The thesis' §5 and §6 numbers and claims (:mod:`pendulab.published.thesis_systems`).

The printed bounds are checked against what the theory gives, recomputed
here independently: the phase margin of Bode's ideal loop from its exact
frequency response (python-control's ``stability_margins``), and the
largest order for which Matignon's stable sector is not empty.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

from pendulab import published
from pendulab.fractional.transfer_function import FractionalTF
from pendulab.published import (
    CLAIMS,
    THESIS,
    VALUES,
    get,
    lab_report,
    thesis_calculus,
    thesis_model,
    thesis_pid,
    thesis_systems,
)


def test_entries_are_well_formed_and_do_not_collide():
    others = [lab_report, thesis_model, thesis_pid, thesis_calculus]
    assert not set(thesis_systems.VALUES) & set().union(*(set(m.VALUES) for m in others))
    assert not set(thesis_systems.CLAIMS) & set().union(*(set(m.CLAIMS) for m in others))
    for key, entry in thesis_systems.VALUES.items():
        assert VALUES[key] is entry and entry.document == THESIS
        assert entry.section.startswith(("§5", "§6")) and entry.description
        assert 0 < entry.tolerance < 1
        assert key.split(".")[0] in ("systems", "bode")
    for key, claim in thesis_systems.CLAIMS.items():
        assert CLAIMS[key] is claim and claim.document == THESIS
        assert key.split(".")[0] in ("systems", "bode") and claim.section.startswith(("§5", "§6"))


def test_values_as_printed():
    assert get("systems.matignon_q_max").value == 1.0
    assert get("systems.matignon_q_max").printed == "1"
    assert get("bode.alpha_max").value == 0.0 and get("bode.alpha_max").printed == "0"


def test_phase_margin_formula_holds_for_zero_to_two_and_not_for_negative_alpha():
    omega = np.logspace(-3, 3, 601)  # rad/s; the crossover is at 1 rad/s
    for alpha in (0.5, 1.0, 1.5, 1.9):
        loop = FractionalTF([(1.0, 0.0)], [(1.0, alpha)])
        margin = ct.stability_margins(loop.frequency_response(omega))[1]
        # measured 0 to 1e-13 degrees
        assert margin == pytest.approx(180 - 90 * alpha, abs=1e-9)
    # α = -0.5: the loop is s^0.5, a differentiator; its phase at the crossover is +45°,
    # so the thesis' formula gives 225°, which is no margin: python-control reads -135°.
    differentiator = FractionalTF([(1.0, 0.5)], [(1.0, 0.0)])
    margin = ct.stability_margins(differentiator.frequency_response(omega))[1]
    assert margin == pytest.approx(180 - 90 * -0.5 - 360, abs=1e-9)


def test_the_alpha_bound_is_inconsistent_with_the_thesis_margin():
    (check,) = thesis_systems.consistency_checks("§6")
    assert check.key == "bode.alpha_max" and not check.consistent
    # The thesis' φ_m = π − απ/2 vanishes at α = 2.
    assert check.recomputed == pytest.approx(2.0)
    assert thesis_systems.consistency_checks("§5") == []
    assert len(thesis_systems.consistency_checks()) == 1


def test_matignon_decides_correctly_above_the_printed_bound():
    # q = 1.2 > 1: roots of λ² - 2cos(θ)λ + 1 at ±θ; Matignon's boundary is qπ/2 = 108°.
    bound = get("systems.matignon_q_max").value
    t = np.linspace(0.0, 60.0, 241)  # s
    for angle, stable in ((100.0, False), (120.0, True)):
        c = -2 * math.cos(math.radians(angle))
        system = FractionalTF([(1.0, 0.0)], [(1.0, 2.4), (c, 1.2), (1.0, 0.0)])
        assert system.commensurate_order() == pytest.approx(1.2) and 1.2 > bound
        assert system.is_stable() is stable
        late = np.abs(system.step_response(t).outputs[t >= 45] - 1.0).max()
        # measured 0.0019 (stable, ±120°) and 8.6e2 (unstable, ±100°)
        assert (late < 0.006) if stable else (late > 100)


def test_tables_render_the_rows():
    table = published.comparison_table(
        [("systems.matignon_q_max", 2.0, "holds for 0 < q < 2"), ("bode.alpha_max", 2.0, "x")]
    )
    assert list(table.frame["published"]) == ["1", "0"]
    assert list(table.frame["ours"]) == ["2", "2"]
    assert all(status.startswith("differs") for status in table.frame["status"])
    claims = published.claims_table(
        [(key, "evidence", None) for key in thesis_systems.CLAIMS], label="tbl-x", caption="c"
    )
    assert len(claims) == len(thesis_systems.CLAIMS)
    consistency = published.consistency_table("§6", document=THESIS)
    assert "inconsistent" in consistency.frame["status"].iloc[-1]
