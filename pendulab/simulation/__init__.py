"""Generic simulation and loop analysis.

* :mod:`~pendulab.simulation.sampled_loop`: a continuous plant under a
  sampled controller, with dead time, saturation and sensors;
* :mod:`~pendulab.simulation.continuous_loop`: the continuous loop with a
  Padé delay;
* :mod:`~pendulab.simulation.loop_analysis`: the exact discrete loop, its
  stability, and every crossing and margin of a loop gain;
* :mod:`~pendulab.simulation.delayed_loop`: the sampled loop with a dead time
  that is not a whole number of samples;
* :mod:`~pendulab.simulation.design_limits`: the critical gain and the
  actuator's limit;
* :mod:`~pendulab.simulation.tables`: those analyses as tables.
"""

from .continuous_loop import continuous_loop_initial_response
from .delayed_loop import (
    delayed_loop_poles,
    discrete_delayed_plant,
    dominant_pole_magnitudes,
    sampled_critical_gain,
    unstable_dead_times,
)
from .design_limits import actuator_limit_sweep, critical_gain, su_peak_gain
from .loop_analysis import (
    MARGINAL_TOLERANCE,
    LoopCrossings,
    discrete_loop,
    discrete_loop_poles,
    loop_crossings,
    loop_is_stable,
    loop_stability,
    root_locus_asymptotes,
)
from .sampled_loop import simulate_sampled_loop, simulate_tap
from .tables import METHOD_NAMES, crossings_table, stability_summary, stability_table

__all__ = [
    "simulate_sampled_loop",
    "simulate_tap",
    "continuous_loop_initial_response",
    "MARGINAL_TOLERANCE",
    "discrete_loop",
    "discrete_loop_poles",
    "loop_stability",
    "loop_is_stable",
    "LoopCrossings",
    "loop_crossings",
    "root_locus_asymptotes",
    "discrete_delayed_plant",
    "delayed_loop_poles",
    "dominant_pole_magnitudes",
    "unstable_dead_times",
    "sampled_critical_gain",
    "actuator_limit_sweep",
    "critical_gain",
    "su_peak_gain",
    "crossings_table",
    "stability_table",
    "stability_summary",
    "METHOD_NAMES",
]
