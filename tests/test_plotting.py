"""The book's plot helpers (:mod:`pendulab.plotting`): structure, not pixels.

Each function is checked for the figure it builds (axes, lines, labels, legend entries, the
data on the lines) and for drawing without any warning.
"""

from __future__ import annotations

import warnings

import matplotlib

matplotlib.use("Agg")

import matplotlib as mpl  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from pendulab import plotting  # noqa: E402


@pytest.fixture(autouse=True)
def _isolated_figures():
    """Keep the global style and open figures from leaking into other tests."""
    with mpl.rc_context():
        yield
    plt.close("all")


@pytest.fixture
def no_warnings():
    """Record every warning raised in the test and fail if there is any."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield caught
    assert [str(w.message) for w in caught] == []


def draw(fig):
    """Render the figure (layout engines and legends only run on draw)."""
    fig.canvas.draw()
    return fig


def legend_labels(legend):
    return [text.get_text() for text in legend.get_texts()]


def visible_axes(fig):
    return [ax for ax in fig.axes if ax.get_visible()]


def assert_legend_outside(fig, ax):
    """The legend of ``ax`` is drawn beside the axes, not on the data."""
    draw(fig)
    renderer = fig.canvas.get_renderer()
    legend = ax.get_legend().get_window_extent(renderer)
    axes = ax.get_window_extent(renderer)
    assert legend.x0 >= axes.x1
    # ... and inside the figure (constrained layout made room for it).
    assert legend.x1 <= fig.bbox.x1 + 1


def assert_no_grey_but_the_recording(fig):
    """Only the recording is grey; reference lines are black."""
    for ax in fig.axes:
        for line in ax.get_lines():
            r, g, b = mpl.colors.to_rgb(line.get_color())
            assert not (r == g == b and 0 < r < 1), line.get_label()


# =========================================================================== style and figure
def test_use_style_applies_the_style_and_is_idempotent(no_warnings):
    mpl.rcdefaults()
    plotting.use_style()
    first = {key: mpl.rcParams[key] for key in plotting.STYLE}
    plotting.use_style()
    second = {key: mpl.rcParams[key] for key in plotting.STYLE}
    assert first == second
    assert mpl.rcParams["axes.grid"] is True
    assert mpl.rcParams["axes.spines.top"] is False
    assert list(mpl.rcParams["figure.figsize"]) == [7.0, 3.6]
    assert mpl.rcParams["svg.hashsalt"] == "pendulab"
    # Sharp on high-resolution screens.
    assert mpl.rcParams["figure.dpi"] >= 150 and mpl.rcParams["savefig.dpi"] >= 150


def test_colours_have_one_meaning():
    # Grey is the recording only: no other named colour, and no curve colour, is grey.
    grey = mpl.colors.to_rgb(plotting.COLORS["measured"])
    assert grey[0] == grey[1] == grey[2]
    for name, color in plotting.COLORS.items():
        rgb = mpl.colors.to_rgb(color)
        if name not in ("measured", "reference"):
            assert not rgb[0] == rgb[1] == rgb[2], name
    assert mpl.colors.to_rgb(plotting.COLORS["reference"]) == (0.0, 0.0, 0.0)
    assert len(set(plotting.CURVE_COLORS)) == len(plotting.CURVE_COLORS)
    assert plotting.COLORS["measured"] not in plotting.CURVE_COLORS


def test_figures_fit_the_page(no_warnings):
    # At most 7 inches wide: 1050 px at the style's dpi, shown at the text column's width.
    t = np.linspace(0.0, 1.0, 11)
    figures = [
        plotting.figure()[0],
        plotting.plot_response_grid(_panels(3)),
        plotting.plot_bode(np.logspace(-1, 1, 5), {"a": np.ones(5)}),
        plotting.plot_root_locus(np.zeros((3, 1), complex), [0.0], []),
        plotting.plot_xy(t, {"a": t}, xlabel="x", ylabel="y"),
    ]
    for fig in figures:
        width, _ = fig.get_size_inches()
        assert width <= 7.0
        assert width * mpl.rcParams["savefig.dpi"] >= 1050


def test_figure_returns_figure_and_axes(no_warnings):
    fig, axes = plotting.figure(2, 3)
    assert isinstance(fig, Figure)
    assert np.shape(axes) == (2, 3)
    assert len(fig.axes) == 6
    assert fig.get_layout_engine() is not None  # constrained by default
    fig, ax = plotting.figure(figsize=(4.0, 2.0))
    assert tuple(fig.get_size_inches()) == (4.0, 2.0)
    assert len(fig.axes) == 1
    # The style is in force after figure().
    assert mpl.rcParams["lines.linewidth"] == plotting.STYLE["lines.linewidth"]


# =========================================================================== plot_series
def test_plot_series_lines_labels_and_degrees(no_warnings):
    fig, ax = plotting.figure()
    t = np.linspace(0.0, 2.0, 201)
    series = {"measured": 0.1 * np.sin(t), "model": 0.1 * np.cos(t), "report": 0.05 * t}
    returned = plotting.plot_series(ax, t, series)
    draw(fig)
    assert returned is ax
    lines = ax.get_lines()
    assert [line.get_label() for line in lines] == list(series)
    for line, values in zip(lines, series.values(), strict=False):
        np.testing.assert_allclose(line.get_xdata(), t)
        np.testing.assert_allclose(line.get_ydata(), np.rad2deg(values))
    assert ax.get_xlabel() == r"time $t$ (s)"
    assert ax.get_ylabel() == r"angle $\theta$ (°)"
    assert legend_labels(ax.get_legend()) == list(series)
    assert_legend_outside(fig, ax)
    # The first series is styled as the recording: thicker and translucent.
    assert lines[0].get_linewidth() > lines[1].get_linewidth()
    assert lines[0].get_alpha() is not None and lines[0].get_alpha() < 1
    assert lines[2].get_linestyle() == "--"


def test_plot_series_in_radians_without_legend(no_warnings):
    fig, ax = plotting.figure()
    t = np.arange(5.0)
    plotting.plot_series(
        ax,
        t,
        {"a": [0.0, 1.0, 2.0, 3.0, 4.0]},
        degrees=False,
        legend=False,
        ylabel="command (rad)",
    )
    draw(fig)
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), [0, 1, 2, 3, 4])
    assert ax.get_legend() is None
    assert ax.get_ylabel() == "command (rad)"


def test_plot_series_styles_cycle_after_five_series(no_warnings):
    fig, ax = plotting.figure()
    t = np.arange(3.0)
    plotting.plot_series(ax, t, {f"s{i}": np.full(3, float(i)) for i in range(7)}, degrees=False)
    lines = ax.get_lines()
    assert len(lines) == 7
    assert lines[5].get_color() == lines[0].get_color()
    assert lines[6].get_linestyle() == lines[1].get_linestyle()


def test_plot_series_xlim_sets_y_limits_from_visible_data(no_warnings):
    fig, ax = plotting.figure()
    t = np.linspace(0.0, 10.0, 1001)
    # Large values outside the window must not set the y-limits.
    a = np.where(t < 2.0, 100.0, np.sin(t))
    b = np.where(t > 8.0, -100.0, 0.5 * np.cos(t))
    plotting.plot_series(ax, t, {"a": a, "b": b}, degrees=False, xlim=(3.0, 6.0))
    draw(fig)
    assert ax.get_xlim() == pytest.approx((3.0, 6.0))
    inside = (t >= 3.0) & (t <= 6.0)
    low = min(a[inside].min(), b[inside].min())
    high = max(a[inside].max(), b[inside].max())
    span = high - low
    bottom, top = ax.get_ylim()
    # The visible data fit, with a small margin; the +/-100 outside the window are ignored.
    assert low - 0.2 * span < bottom < low
    assert high < top < high + 0.2 * span


def test_plot_series_xlim_of_a_flat_signal_still_gives_a_valid_range(no_warnings):
    fig, ax = plotting.figure()
    t = np.linspace(0.0, 1.0, 11)
    plotting.plot_series(ax, t, {"flat": np.full(11, 0.25)}, degrees=False, xlim=(0.2, 0.8))
    draw(fig)
    low, high = ax.get_ylim()
    assert low < 0.25 < high


# =========================================================================== plot_response_grid
def _panels(n):
    t = np.linspace(0.0, 3.0, 301)
    return [
        {
            "title": f"panel {i}",
            "t": t,
            "series": {"recording": 0.01 * i * np.sin(t), "model": 0.01 * i * np.cos(t)},
            **({"xlim": (1.0, 2.0)} if i == 1 else {}),
        }
        for i in range(n)
    ]


def test_plot_response_grid(no_warnings):
    fig = plotting.plot_response_grid(_panels(3), ncols=2)
    draw(fig)
    assert isinstance(fig, Figure)
    assert len(fig.axes) == 4
    shown = visible_axes(fig)
    assert len(shown) == 3
    assert [ax.get_title() for ax in shown] == ["panel 0", "panel 1", "panel 2"]
    assert all(len(ax.get_lines()) == 2 for ax in shown)
    assert all(ax.get_legend() is None for ax in shown)
    assert len(fig.legends) == 1 and legend_labels(fig.legends[0]) == ["recording", "model"]
    assert shown[1].get_xlim() == pytest.approx((1.0, 2.0))
    assert tuple(fig.get_size_inches()) == pytest.approx((7.0, 2.6 * 2))


def test_plot_response_grid_one_column(no_warnings):
    fig = plotting.plot_response_grid(_panels(2), ncols=1, height=2.0, degrees=False, ylabel="rad")
    draw(fig)
    assert len(fig.axes) == 2 and len(visible_axes(fig)) == 2
    assert all(ax.get_ylabel() == "rad" for ax in fig.axes)
    np.testing.assert_allclose(
        fig.axes[1].get_lines()[0].get_ydata(), 0.01 * np.sin(np.linspace(0, 3, 301))
    )
    assert tuple(fig.get_size_inches()) == pytest.approx((7.0, 4.0))


# ===========================================================================
# plot_noise_sensitivity
def _sensitivity_frame(sample_times=None):
    rows = []
    estimators = ["AR(2) least squares", "AR(2) instrumental variables", "damped-sinusoid fit"]
    for ts in sample_times or [None]:
        for level in (0.0, 1e-3, 2e-3):
            for e, name in enumerate(estimators):
                for repetition in range(2):
                    row = {
                        "noise_std": level,
                        "estimator": name,
                        "repetition": repetition,
                        "natural_frequency": 7.0 + e * level * 100 + repetition * 0.01,
                        "damping_ratio": 0.02 + e * level,
                    }
                    if ts is not None:
                        row["sample_time"] = ts
                    rows.append(row)
    return pd.DataFrame(rows)


def test_plot_noise_sensitivity_one_panel(no_warnings):
    frame = _sensitivity_frame()
    fig = plotting.plot_noise_sensitivity(frame, truth=7.0)
    draw(fig)
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    lines = ax.get_lines()
    assert len(lines) == 3 + 1  # one median line per estimator and the truth
    assert [line.get_label() for line in lines[:3]] == list(frame["estimator"].unique())
    # x in degrees; y the median over repetitions.
    np.testing.assert_allclose(lines[0].get_xdata(), np.rad2deg([0.0, 1e-3, 2e-3]))
    np.testing.assert_allclose(
        lines[2].get_ydata(), 7.0 + 2 * np.array([0.0, 1e-3, 2e-3]) * 100 + 0.005
    )
    assert len(ax.collections) == 3  # min-max bands
    assert ax.get_ylabel() == r"natural frequency $\omega_n$ (rad/s)"
    assert ax.get_xlabel() == r"sensor noise std $\sigma_n$ (°)"
    assert len(fig.legends) == 1
    assert legend_labels(fig.legends[0]) == list(frame["estimator"].unique()) + [
        "noise-free value"
    ]


def test_plot_noise_sensitivity_panels_by_sample_time(no_warnings):
    frame = _sensitivity_frame([0.01, 0.005])
    fig = plotting.plot_noise_sensitivity(frame, quantity="damping_ratio", ylabel="damping ratio")
    draw(fig)
    assert len(fig.axes) == 2
    assert sorted(ax.get_title() for ax in fig.axes) == ["$T_s$ = 10 ms", "$T_s$ = 5 ms"]
    assert all(len(ax.get_lines()) == 3 for ax in fig.axes)  # no truth line
    assert fig.axes[0].get_ylabel() == "damping ratio"
    assert legend_labels(fig.legends[0]) == list(frame["estimator"].unique())


# =========================================================================== plot_local_damping
def test_plot_local_damping(no_warnings):
    frame = pd.DataFrame(
        {
            "time": [1.0, 2.0, 3.0],
            "amplitude": [0.3, 0.2, 0.1],
            "damping_ratio": [0.03, 0.02, 0.012],
        }
    )
    fig = plotting.plot_local_damping(frame, {"free-response fit": 0.02, "report": 0.0228})
    draw(fig)
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    lines = ax.get_lines()
    assert len(lines) == 3
    np.testing.assert_allclose(lines[0].get_xdata(), np.rad2deg([0.3, 0.2, 0.1]))
    np.testing.assert_allclose(lines[0].get_ydata(), [0.03, 0.02, 0.012])
    np.testing.assert_allclose(lines[1].get_ydata(), [0.02, 0.02])
    assert ax.get_xscale() == "log"
    assert ax.get_xlabel() == r"swing amplitude $A$ (°)"
    assert ax.get_ylabel() == r"damping ratio $\zeta$"
    assert legend_labels(fig.legends[0]) == [
        "recording, peak to peak",
        "free-response fit",
        "report",
    ]


def test_plot_local_damping_with_curves(no_warnings):
    frame = pd.DataFrame(
        {"time": [1.0, 2.0], "amplitude": [0.3, 0.2], "damping_ratio": [0.03, 0.02]}
    )
    amplitudes = np.array([0.1, 0.2, 0.4])
    fig = plotting.plot_local_damping(
        frame, {"constant": 0.02}, curves={"truth": (amplitudes, 0.01 + 0.05 * amplitudes)}
    )
    draw(fig)
    lines = fig.axes[0].get_lines()
    assert len(lines) == 3
    np.testing.assert_allclose(lines[2].get_xdata(), np.rad2deg(amplitudes))
    np.testing.assert_allclose(lines[2].get_ydata(), 0.01 + 0.05 * amplitudes)
    assert legend_labels(fig.legends[0]) == ["recording, peak to peak", "constant", "truth"]


def test_plot_local_damping_without_lines(no_warnings):
    frame = pd.DataFrame(
        {"time": [1.0, 2.0], "amplitude": [0.3, 0.2], "damping_ratio": [0.03, 0.02]}
    )
    fig = plotting.plot_local_damping(frame)
    draw(fig)
    assert len(fig.axes[0].get_lines()) == 1
    assert legend_labels(fig.legends[0]) == ["recording, peak to peak"]


# =========================================================================== plot_bode
def test_plot_bode(no_warnings):
    w = np.logspace(-1, 2, 200)
    s = 1j * w
    responses = {"first order": 1 / (s + 1), "delayed": np.exp(-0.1 * s) / (s + 1)}
    fig = plotting.plot_bode(w, responses, marks={"crossover": [1.0, 10.0], "limit": 5.0})
    draw(fig)
    assert len(fig.axes) == 2
    top, bottom = fig.axes
    assert top.get_xscale() == "log" and bottom.get_xscale() == "log"
    assert top.get_ylabel() == r"magnitude $|G(j\omega)|$ (dB)"
    assert bottom.get_ylabel() == r"phase $\angle G(j\omega)$ (°)"
    assert bottom.get_xlabel() == r"frequency $\omega$ (rad/s)"
    # 2 responses + the 0 dB line + 3 marks on top; 2 responses + 3 marks below.
    assert len(top.get_lines()) == 2 + 1 + 3
    assert len(bottom.get_lines()) == 2 + 3
    np.testing.assert_allclose(
        top.get_lines()[0].get_ydata(), -10 * np.log10(1 + w**2), rtol=1e-12
    )
    # Unwrapped phase of the delayed response: -atan(w) - 0.1 w, in degrees (beyond -180 at the
    # top).
    np.testing.assert_allclose(
        bottom.get_lines()[1].get_ydata(), np.rad2deg(-np.arctan(w) - 0.1 * w), atol=1e-9
    )
    assert bottom.get_lines()[1].get_ydata().min() < -180
    # Each mark is labelled once in the legend.
    assert legend_labels(top.get_legend()) == ["first order", "delayed", "crossover", "limit"]
    assert_legend_outside(fig, top)
    assert_no_grey_but_the_recording(fig)


def test_plot_bode_wrapped_phase(no_warnings):
    w = np.logspace(-1, 2, 200)
    response = np.exp(-0.1j * w) / (1j * w + 1)
    fig = plotting.plot_bode(w, {"delayed": response}, phase_wrap=True)
    draw(fig)
    phase = fig.axes[1].get_lines()[0].get_ydata()
    assert phase.min() >= -180 and phase.max() < 180
    expected = (np.rad2deg(-np.arctan(w) - 0.1 * w) + 180) % 360 - 180
    np.testing.assert_allclose(phase, expected, atol=1e-9)


# =========================================================================== plot_root_locus
def test_plot_root_locus(no_warnings):
    gains = np.linspace(0, 10, 50)
    # s^2 + 2 s + k = 0: two branches, meeting at -1 then going vertical.
    loci = np.array([np.roots([1, 2, k]) for k in gains])
    fig = plotting.plot_root_locus(
        loci,
        poles=[0.0, -2.0],
        zeros=[],
        marked={"k = 5": np.roots([1, 2, 5])},
        xlim=(-3, 1),
        ylim=(-4, 4),
    )
    draw(fig)
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    # 2 branches, poles, zeros, one marked set, and the two axis lines.
    assert len(ax.get_lines()) == 2 + 1 + 1 + 1 + 2
    np.testing.assert_allclose(ax.get_lines()[2].get_xdata(), [0.0, -2.0])
    assert ax.get_lines()[2].get_marker() == "x"
    assert ax.get_xlim() == pytest.approx((-3, 1)) and ax.get_ylim() == pytest.approx((-4, 4))
    assert legend_labels(ax.get_legend()) == ["open-loop poles", "zeros", "k = 5"]
    assert ax.get_xlabel() == r"real part $\sigma$ (rad/s)"
    assert_legend_outside(fig, ax)
    assert_no_grey_but_the_recording(fig)


# =========================================================================== plot_xy
def test_plot_xy(no_warnings):
    x = np.array([1.0, 10.0, 100.0])
    fig = plotting.plot_xy(
        x,
        {"a": [1.0, 2.0, 3.0], "b": [3.0, 2.0, 1.0]},
        xlabel="kp",
        ylabel="peak",
        logx=True,
        logy=True,
        hlines={"limit": 2.5},
        vlines={"max": 50.0},
        markers=True,
    )
    draw(fig)
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    assert len(ax.get_lines()) == 4
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert ax.get_xlabel() == "kp" and ax.get_ylabel() == "peak"
    assert ax.get_lines()[0].get_marker() == "o"
    np.testing.assert_allclose(ax.get_lines()[2].get_ydata(), [2.5, 2.5])
    np.testing.assert_allclose(ax.get_lines()[3].get_xdata(), [50.0, 50.0])
    assert legend_labels(ax.get_legend()) == ["a", "b", "limit", "max"]
    assert_legend_outside(fig, ax)
    assert_no_grey_but_the_recording(fig)


def test_plot_xy_linear_without_markers(no_warnings):
    fig = plotting.plot_xy([0.0, 1.0], {"a": [0.0, 1.0]}, xlabel="x", ylabel="y")
    draw(fig)
    ax = fig.axes[0]
    assert ax.get_xscale() == "linear" and ax.get_yscale() == "linear"
    assert len(ax.get_lines()) == 1
    assert ax.get_lines()[0].get_marker() in ("None", "", None)


def test_plot_xy_draws_every_reference_line():
    """Three vertical lines used to be zipped with two colours, and the third was dropped."""
    fig = plotting.plot_xy(
        [0.0, 1.0],
        {"y": [0.0, 1.0]},
        xlabel="x",
        ylabel="y",
        vlines={"a": 0.2, "b": 0.4, "c": 0.6},
    )
    ax = fig.axes[0]
    positions = sorted(
        line.get_xdata()[0] for line in ax.lines if line.get_label() in ("a", "b", "c")
    )
    assert positions == [0.2, 0.4, 0.6]
    plt.close(fig)


def test_plot_bode_dashes_later_curves_and_limits_the_phase():
    w = np.logspace(-1, 2, 50)
    response = 1.0 / (1j * w + 1.0)
    fig = plotting.plot_bode(
        w, {"a": response, "b": response * np.exp(-0.1j * w)}, phase_limits=(-360, 200), name="L"
    )
    top, bottom = fig.axes[:2]
    assert [line.get_linestyle() for line in top.get_lines()[:2]] == ["-", "--"]
    assert bottom.get_ylim() == (-360, 200)
    assert "L(j" in top.get_ylabel()
    plt.close(fig)


def test_plot_root_locus_labels_repeated_roots_and_draws_the_inset():
    poles = np.array([-14.0, -14.0, -0.2 + 7.9j, -0.2 - 7.9j])
    zeros = np.array([0.0, 0.0])
    loci = np.column_stack([poles, poles])
    fig = plotting.plot_root_locus(
        loci,
        poles,
        zeros,
        xlim=(-40, 5),
        ylim=(-80, 80),
        asymptotes=(-14.2, np.array([np.pi / 2, 3 * np.pi / 2])),
        inset=((-2, 1), (-9, 9)),
    )
    ax = fig.axes[0]
    zoom = ax.child_axes[0]
    texts = {t.get_text() for t in ax.texts} | {t.get_text() for t in zoom.texts}
    assert {"double pole", "double zero"} <= texts
    assert "asymptotes" in [line.get_label() for line in ax.lines]
    assert zoom.get_xlim() == (-2, 1)
    plt.close(fig)


# ================================================================ plot_response_grid options
def test_plot_response_grid_spaced_on_top_and_one_ylabel_per_column(no_warnings):
    loose = plotting.plot_response_grid(_panels(4))  # the defaults
    fig = plotting.plot_response_grid(
        _panels(4), ylabel=["angle (°)", "residual (°)"], spaced=True, recording_on_top=True
    )
    draw(fig)
    draw(loose)
    assert [ax.get_ylabel() for ax in fig.axes] == ["angle (°)", "residual (°)"] * 2
    # The recording (first series) is drawn over the models, in every panel.
    for ax in fig.axes:
        assert ax.lines[0].get_zorder() > max(line.get_zorder() for line in ax.lines[1:])
    assert all(ax.lines[0].get_zorder() <= ax.lines[1].get_zorder() for ax in loose.axes)
    # Spaced: the rows are further apart than by default.
    gap = fig.axes[0].get_position().y0 - fig.axes[2].get_position().y1
    default_gap = loose.axes[0].get_position().y0 - loose.axes[2].get_position().y1
    assert gap > default_gap > 0


# =========================================================================== plot_step_detail
def test_plot_step_detail(no_warnings):
    t = np.arange(0.0, 2.0, 0.01)
    command = np.where(t >= 1.0, -np.pi / 6, 0.0)
    recording = np.where(t >= 1.06, -0.4 * (1 - np.exp(-(t - 1.06) / 0.1)), 0.0)
    fig = plotting.plot_step_detail(
        t,
        {"recording": recording, "fit": 0.98 * recording},
        command,
        marks={"step": 1.0, "end of dead time": 1.06},
        xlim=(0.95, 1.25),
        ylabel=r"arm angle $\phi$ (°)",
    )
    draw(fig)
    ax = fig.axes[0]
    lines = ax.get_lines()
    # Two series, the command, two marks.
    assert [line.get_label() for line in lines] == [
        "recording",
        "fit",
        "command $u$",
        "step",
        "end of dead time",
    ]
    np.testing.assert_allclose(lines[2].get_ydata(), np.rad2deg(command))
    assert lines[2].get_drawstyle() == "steps-post"
    assert lines[2].get_zorder() > lines[0].get_zorder()
    np.testing.assert_allclose(lines[3].get_xdata(), [1.0, 1.0])
    assert [line.get_linestyle() for line in lines[3:]] == ["-", ":"]
    # The whole command (-30°) is inside the vertical range, though the recording stops at -23°.
    assert ax.get_ylim()[0] <= -30.0 * 1.08 + 1e-9
    assert ax.get_xlim() == pytest.approx((0.95, 1.25))
    assert ax.get_ylabel() == r"arm angle $\phi$ (°)"
    assert legend_labels(ax.get_legend()) == [line.get_label() for line in lines]
    assert_legend_outside(fig, ax)
    # Grey is the recording's only; the marks are black.
    grey = [
        line.get_label() for line in lines if len(set(mpl.colors.to_rgb(line.get_color()))) == 1
    ]
    assert grey == ["recording", "step", "end of dead time"]
    assert all(mpl.colors.to_rgb(line.get_color()) == (0, 0, 0) for line in lines[3:])


# =========================================================================== plot_parameter_sweep
def test_plot_parameter_sweep(no_warnings):
    gains = np.geomspace(0.1, 2.0, 13)
    bandwidth = np.where(gains < 0.12, np.nan, 10 * gains)  # the first point has none
    peak = gains**2
    fig = plotting.plot_parameter_sweep(
        bandwidth,
        peak,
        gains,
        label="stable gains",
        parameter_name="$|k_p|$",
        highlight={"design": (4.0, 0.16)},
        every=4,
        xticks=(np.arange(0, 25, 5), np.arange(0, 25, 2.5)),
        xlabel="bandwidth (rad/s)",
        ylabel="peak",
        logy=True,
        hlines={"saturation": 2.0},
    )
    draw(fig)
    ax = fig.axes[0]
    # Points 0, 4, 8, 12 are labelled, except point 0, which has no bandwidth.
    texts = [text.get_text() for text in ax.texts]
    assert texts == [f"$|k_p|$ = {gains[4]:.2g}", f"{gains[8]:.2g}", f"{gains[12]:.2g}"]
    assert [text.xy for text in ax.texts] == [(bandwidth[k], peak[k]) for k in (4, 8, 12)]
    star = [line for line in ax.get_lines() if line.get_label() == "design"][0]
    assert star.get_marker() == "*"
    np.testing.assert_allclose(ax.get_xticks(), np.arange(0, 25, 5))
    # Minor ticks where no major one is (matplotlib drops the overlapping ones).
    np.testing.assert_allclose(ax.get_xticks(minor=True), np.arange(2.5, 25, 5))
    assert ax.get_yscale() == "log"
    assert ax.yaxis.get_major_formatter()(0.5) == "0.5"  # plain numbers, not 5 × 10⁻¹
    assert legend_labels(ax.get_legend()) == ["stable gains", "saturation", "design"]
    assert_legend_outside(fig, ax)
    assert_no_grey_but_the_recording(fig)


def test_plot_xy_shades_spans_behind_the_curves_and_takes_colours_by_meaning(no_warnings):
    fig = plotting.plot_xy(
        [0.0, 1.0, 2.0],
        {"ours": [1.0, 1.1, 0.9], "ours too": [0.9, 1.0, 1.0]},
        xlabel="dead time (s)",
        ylabel="$|z|$",
        colors=["model", "other"],
        spans={"unstable": [[0.2, 0.4], [1.2, 1.4]]},
        ylim=(0.8, 1.2),
    )
    draw(fig)
    ax = fig.axes[0]
    assert [line.get_color() for line in ax.lines] == [
        plotting.COLORS["model"],
        plotting.COLORS["other"],
    ]
    # Two shaded intervals, one legend entry, drawn below the curves.
    assert len(ax.patches) == 2
    assert legend_labels(ax.get_legend()) == ["unstable", "ours", "ours too"]
    assert all(patch.get_zorder() < ax.lines[0].get_zorder() for patch in ax.patches)
    assert ax.get_ylim() == (0.8, 1.2)
    assert_no_grey_but_the_recording(fig)


def test_series_take_their_colour_by_meaning(no_warnings):
    # Three curves of ours after the recording: none may be drawn in the report's red.
    fig, ax = plotting.figure()
    t = [0.0, 1.0]
    series = {"recording": [0, 1], "sampled": [0, 1], "continuous": [0, 1]}
    plotting.plot_series(ax, t, series, colors=["model", "other"])
    assert [line.get_color() for line in ax.lines] == [
        plotting.COLORS["measured"],
        plotting.COLORS["model"],
        plotting.COLORS["other"],
    ]
    with pytest.raises(ValueError, match="unknown colour"):
        plotting.plot_series(ax, t, series, colors=["blue", "other"])


def test_root_locus_open_loop_points_can_leave_red_to_the_document(no_warnings):
    loci = np.array([[-1.0 + 0j, -2.0 + 0j]]).T
    fig = plotting.plot_root_locus(loci, [-1.0], [-3.0], open_loop="reference")
    colors = {line.get_label(): line.get_color() for line in fig.axes[0].lines}
    assert colors["open-loop poles"] == colors["zeros"] == plotting.COLORS["reference"]
    with pytest.raises(ValueError, match="unknown colour"):
        plotting.plot_root_locus(loci, [-1.0], [-3.0], open_loop="pink")


def test_reference_lines_are_black_and_told_apart_by_their_dashes(no_warnings):
    fig = plotting.plot_xy(
        [0.0, 1.0],
        {"y": [0.0, 1.0]},
        xlabel="x",
        ylabel="y",
        hlines={"h1": 0.1, "h2": 0.2},
        vlines={"a": 0.2, "b": 0.4, "c": 0.6},
    )
    references = [line for line in fig.axes[0].lines if line.get_label() != "y"]
    assert {line.get_color() for line in references} == {plotting.COLORS["reference"]}
    vertical = [line for line in references if line.get_label() in ("a", "b", "c")]
    assert len({str(line.get_linestyle()) for line in vertical}) == 3


# ======================================================================== plot_nyquist
def test_plot_nyquist_draws_both_halves_and_the_critical_point(no_warnings):
    w = np.logspace(-2, 2, 300)
    loop = 2 / (1j * w + 1) ** 2
    fig = plotting.plot_nyquist({"L": loop})
    draw(fig)
    (ax,) = fig.axes
    lines = ax.get_lines()
    # ω ≥ 0, its mirror, the critical point, two axes.
    np.testing.assert_allclose(lines[0].get_xdata(), loop.real, rtol=1e-15)
    np.testing.assert_allclose(lines[1].get_ydata(), -loop.imag, rtol=1e-15)
    assert lines[1].get_linestyle() == ":"
    assert (lines[2].get_xdata()[0], lines[2].get_ydata()[0]) == (-1.0, 0.0)
    assert legend_labels(ax.get_legend()) == ["L", "−1"]
    assert_legend_outside(fig, ax)


def test_plot_nyquist_refuses_a_non_finite_response():
    with pytest.raises(ValueError, match="'bad'"):
        plotting.plot_nyquist({"bad": np.array([1.0, np.inf])})
