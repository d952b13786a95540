"""Loop analyses as tables (:mod:`pendulab.simulation.tables`)."""

from __future__ import annotations

import control as ct
import numpy as np

from pendulab.controllers import PID
from pendulab.published import lab_report_transfer_function
from pendulab.simulation import (
    crossings_table,
    loop_crossings,
    stability_summary,
    stability_table,
)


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
    # Methods are named for reading; the index the chapters set still works.
    assert list(table.discretization) == ["backward difference", "Tustin"]
    assert list(table["6 samples of dead time"]) == ["stable", "unstable"]
    indexed = table.set_index(["controller", "discretization", "plant"])
    assert indexed.index.names == ["controller", "discretization", "plant"]


def test_stability_table_names_zoh_and_says_the_pole_magnitude_is_with_the_dead_time():
    plant = ct.ss(lab_report_transfer_function())
    pid = PID(kp=-0.4, kd=-0.01, derivative_filter=0.02)
    table = stability_table(pid, {"report": plant}, 0.01, 6, methods=("zoh",))
    assert list(table.discretization) == ["ZOH"]
    assert list(table.columns) == [
        "controller",
        "discretization",
        "plant",
        "no dead time",
        "6 samples of dead time",
        "largest |z| with the dead time",
    ]
    # The magnitude is that of the loop with the dead time: above 1 exactly when it is unstable.
    magnitude = table["largest |z| with the dead time"].iloc[0]
    assert (magnitude < 1) == (table["6 samples of dead time"].iloc[0] == "stable")


def test_stability_summary_indexes_by_what_varies():
    report = ct.ss(lab_report_transfer_function())
    plants = {"report": report, "slower servo": report * ct.tf([10.0], [1.0, 10.0])}
    pid = PID(kp=-0.4, kd=-0.01)
    both = stability_summary(pid, plants, 0.01, 6)
    # Two methods by two plants: both levels index the rows, and the controller column goes.
    assert both.index.nlevels == 2
    assert "controller" not in both.columns
    one = stability_summary(pid, {"report": report}, 0.01, 6, methods=("tustin",))
    # Nothing varies: the plant indexes the single row; |z| printed to 4 decimals.
    assert list(one.index) == ["report"]
    assert one.iloc[0, -1] == "1.0011"
