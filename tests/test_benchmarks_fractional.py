"""The pure pieces of benchmarks/fractional.py: exact solutions, errors, orders, formatting.

Timings are not tested; the peers are never imported here (the "not installed"
path is, since CI has no peers).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import mpmath
import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import fractional as bench  # noqa: E402  (benchmarks/fractional.py)
import fractional_common as common  # noqa: E402
import fractional_peers as peers  # noqa: E402


def test_relaxation_exact_is_the_mittag_leffler_series():
    # E_0.5(−√t) = Σ (−√t)^k / Γ(k/2 + 1), summed by mpmath at 30 digits
    t = np.array([0.0, 0.01, 0.25, 1.0])
    with mpmath.workdps(30):  # local precision: other tests keep mpmath's default
        series = [
            float(
                mpmath.nsum(
                    lambda k, x=x: (-mpmath.sqrt(x)) ** k / mpmath.gamma(k / 2 + 1),
                    [0, mpmath.inf],
                )
            )
            for x in t
        ]
    # measured 1.1e-16 (erfcx against the series)
    assert np.max(np.abs(common.relaxation_exact(t) - series)) < 4e-16


def test_power_exact_matches_integer_order_calculus():
    t = np.linspace(0.0, 2.0, 5)
    assert np.allclose(common.power_exact(t, 1.0, 1.0), 1.0)  # d/dt t
    assert np.allclose(common.power_exact(t, 1.0, -1.0), t**2 / 2)  # ∫ t
    assert np.allclose(common.power_exact(t, 2.0, 2.0), 2.0)  # d²/dt² t²


def test_grid_has_n_steps():
    t = common.grid(4, 2.0)
    assert t.tolist() == [0.0, 0.5, 1.0, 1.5, 2.0]
    with pytest.raises(ValueError, match="positive integer"):
        common.grid(0)


def test_max_error_never_returns_nan():
    assert common.max_error([1.0, 2.5], [1.0, 2.0]) == 0.5
    assert common.max_error([1.0, np.nan], [1.0, 2.0]) == math.inf
    with pytest.raises(ValueError, match="2 values against 3"):
        common.max_error([1.0, 2.0], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="exact solution"):
        common.max_error([1.0], [np.inf])


def test_observed_order_recovers_a_power_law():
    errors = [3e-3 * (1 / n) ** 1.5 for n in (1_000, 10_000)]
    assert common.observed_order(*errors, 10) == pytest.approx(1.5, abs=1e-12)
    assert common.observed_order(1e-16, 1e-16, 10) is None  # rounding level
    assert common.observed_order(math.inf, 1e-3, 10) is None
    with pytest.raises(ValueError, match="refinement"):
        common.observed_order(1e-3, 1e-4, 1)


def test_time_runs_warms_up_then_respects_repeat_and_budget():
    calls = []
    result, times = common.time_runs(lambda: calls.append("run") or len(calls), 3)
    assert len(calls) == 4 and len(times) == 3 and result == 4  # one warm-up, three timed
    calls.clear()
    _, times = common.time_runs(lambda: calls.append("run"), 5, budget=0.0)
    assert len(times) == 1  # the budget is spent after the first timed run
    calls.clear()
    common.time_runs(lambda: calls.append("run"), 2, warm_up=lambda: calls.append("small"))
    assert calls == ["small", "run", "run"]


def test_number_formats():
    assert common.seconds(0.00017) == "0.000170"
    assert common.seconds(26.84) == "26.8"
    assert common.seconds(123.4) == "123"
    assert common.error_text(1.3e-4) == "1.3×10⁻⁴"
    assert common.error_text(math.inf) == "not finite"
    assert common.error_text(None) == "–"


def test_markdown_table_is_a_captioned_myst_table():
    text = common.markdown_table("Caption", "label", ["a", "b"], [["1", "x|y"]])
    assert text.splitlines() == [
        ":::{table} Caption",
        ":name: label",
        "",
        "| a | b |",
        "| --- | --- |",
        "| 1 | x\\|y |",
        ":::",
    ]
    with pytest.raises(ValueError, match="one cell per column"):
        common.markdown_table("c", "n", ["a", "b"], [["1"]])


def test_missing_peer_gives_not_installed_rows_without_a_process(monkeypatch):
    monkeypatch.setattr(bench, "installed", lambda peer: False)
    monkeypatch.setattr(bench, "run_peer", lambda arguments: pytest.fail("process started"))
    rows = bench.peer_relaxation(repeat=1)
    assert [row[0] for row in rows] == list(peers.PEERS)
    for _, _, _, cells in rows:
        assert all(bench.cell_texts(cells[n], 1) == ("not installed", "–") for n in cells)
        assert bench.orders(cells) == ["–", "–", "–"]
    table = bench.relaxation_rows(rows, repeat=1)
    assert [row[3] for row in table] == ["not installed"] * len(peers.PEERS)  # one row per peer


def test_peer_runner_reports_a_module_it_cannot_find(monkeypatch):
    monkeypatch.setitem(peers.PEERS, "fotf", ("no_such_module_for_pendulab", "x", "call", ""))
    assert peers.run_relaxation("fotf", 10, 1, 1.0) == {"status": "not installed"}
