"""One figure style for the whole book, and the plots the chapters share.

Plot functions take numbers (arrays, models) and return the matplotlib
``Figure`` so that a notebook cell can assign it and show it once.

* :mod:`~pendulab.plotting.style`: the style, the colours and :func:`figure`;
* :mod:`~pendulab.plotting.time_responses`: signals against time;
* :mod:`~pendulab.plotting.sweeps`: curves against a parameter;
* :mod:`~pendulab.plotting.friction`: the friction-law diagnostic;
* :mod:`~pendulab.plotting.frequency`: Bode diagrams and Nyquist plots;
* :mod:`~pendulab.plotting.root_locus`: root loci.
"""

from .frequency import plot_bode, plot_nyquist
from .friction import plot_friction_laws
from .root_locus import plot_root_locus
from .style import (
    CHECK_BOUNDS,
    COLORS,
    CURVE_COLORS,
    LEGEND_OUTSIDE,
    STYLE,
    check_figure_bounds,
    figure,
    use_style,
)
from .sweeps import plot_local_damping, plot_noise_sensitivity, plot_parameter_sweep, plot_xy
from .time_responses import plot_response_grid, plot_series, plot_step_detail

__all__ = [
    "STYLE",
    "COLORS",
    "CURVE_COLORS",
    "LEGEND_OUTSIDE",
    "use_style",
    "figure",
    "CHECK_BOUNDS",
    "check_figure_bounds",
    "plot_series",
    "plot_response_grid",
    "plot_step_detail",
    "plot_noise_sensitivity",
    "plot_local_damping",
    "plot_xy",
    "plot_parameter_sweep",
    "plot_friction_laws",
    "plot_bode",
    "plot_nyquist",
    "plot_root_locus",
]
