"""The friction-law figure (:func:`pendulab.plotting.plot_friction_laws`): structure, not pixels.

Its panels come from :func:`pendulab.identification.friction_law.friction_law_figure_data` on
the bench's three single-law recordings (:data:`pendulab.servo_pendulum.large_swings.
FRICTION_CASES`, released at 90 degrees, 5 s), each named right by the diagnostic. Whole file:
~1 s.
"""

from __future__ import annotations

import warnings
from dataclasses import replace

import matplotlib

matplotlib.use("Agg")

import matplotlib as mpl  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from pendulab.identification.friction_law import (  # noqa: E402
    friction_law_figure_data,
    identify_friction_law,
)
from pendulab.plotting import plot_friction_laws  # noqa: E402
from pendulab.servo_pendulum.large_swings import (  # noqa: E402
    BENCH_TRUTH,
    FRICTION_CASES,
    bench_recording,
)

LAWS = ("viscous", "quadratic", "coulomb")


@pytest.fixture(autouse=True)
def _isolated_figures():
    with mpl.rc_context():
        yield
    plt.close("all")


@pytest.fixture(scope="module")
def diagnosed():
    """Panel title -> (figure data, the law the diagnostic chose)."""
    out = {}
    for name, pendulum in FRICTION_CASES.items():
        recording = bench_recording(
            np.deg2rad(90.0), truth=replace(BENCH_TRUTH, pendulum=pendulum)
        )
        law = identify_friction_law(recording.t, recording["theta"])
        out[f"{name} truth"] = friction_law_figure_data(law), law.law
    return out


def law_lines(ax):
    """The three law curves of a panel, by law (the first line is the half cycles)."""
    lines = ax.get_lines()
    assert len(lines) == 1 + len(LAWS)
    return dict(zip(LAWS, lines[1:], strict=True))


def test_one_panel_per_recording_with_the_chosen_law_thicker(diagnosed):
    panels = {title: data for title, (data, _) in diagnosed.items()}
    chosen = {title: law for title, (_, law) in diagnosed.items()}
    assert list(chosen.values()) == list(LAWS)  # each truth named right
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fig = plot_friction_laws(panels, chosen)
        fig.canvas.draw()
    assert isinstance(fig, Figure)
    assert len(fig.axes) == len(panels)
    for ax, (title, data) in zip(fig.axes, panels.items(), strict=True):
        assert ax.get_title() == f"{title}\nchosen: {chosen[title]}"
        lines = law_lines(ax)
        picked = lines[chosen[title]].get_linewidth()
        assert all(
            picked > line.get_linewidth() for law, line in lines.items() if law != chosen[title]
        )
        # Amplitudes in degrees: the half cycles' points and each law's curve.
        points = ax.get_lines()[0]
        half_cycles = data["half_cycles"]
        np.testing.assert_allclose(points.get_xdata(), np.rad2deg(half_cycles["amplitude"]))
        np.testing.assert_allclose(points.get_ydata(), half_cycles["equivalent_damping_ratio"])
        for law, line in lines.items():
            np.testing.assert_allclose(line.get_xdata(), np.rad2deg(data["laws"]["amplitude"]))
            np.testing.assert_allclose(line.get_ydata(), data["laws"][law])
    # One legend for the figure: the points and the three laws.
    assert len(fig.legends) == 1
    assert len(fig.legends[0].get_texts()) == 1 + len(LAWS)


def test_without_a_choice_no_law_is_thicker(diagnosed):
    title, (data, _) = next(iter(diagnosed.items()))
    fig = plot_friction_laws({title: data})
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    assert ax.get_title() == title
    widths = {line.get_linewidth() for line in law_lines(ax).values()}
    assert len(widths) == 1
