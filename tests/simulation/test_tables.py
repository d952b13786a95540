"""Loop analyses as tables (:mod:`pendulab.simulation.tables`)."""

from __future__ import annotations

import control as ct
import numpy as np

from pendulab.controllers import PID
from pendulab.published import lab_report_transfer_function
from pendulab.simulation import crossings_table, loop_crossings, stability_table


def test_crossings_table_lists_every_crossing_below_the_limit():
    loop = -0.4 * lab_report_transfer_function()
    table = crossings_table(loop, 0.065, max_frequency=150.0)
    # Margins are written with a Unicode minus, as the book prints numbers.
    assert "phase margin −58.7°" in set(table.margin)
    delayed = table[table.delay != "no delay"]
    direct = loop_crossings(loop, 0.065, frequencies=np.logspace(-2, np.log10(150.0), 200001))
    assert (delayed.crossing == "phase crossover").sum() == len(direct.phase_crossovers)
    assert (
        table.crossing == "gain crossover"
    ).sum() == 4  # two crossovers, with and without delay
    assert table["frequency (rad/s)"].max() <= 150.0


def test_stability_table_skips_zoh_for_an_unfiltered_derivative():
    plant = ct.ss(lab_report_transfer_function())
    table = stability_table(
        PID(kp=-0.4, kd=-0.01),
        {"report": plant},
        0.01,
        6,
        methods=("backward_diff", "tustin", "zoh"),
    )
    assert list(table.discretization) == ["backward_diff", "tustin"]
    assert list(table["6 samples of dead time"]) == ["stable", "unstable"]
