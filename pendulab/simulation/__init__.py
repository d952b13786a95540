"""Generic simulation and loop analysis.

* :mod:`~pendulab.simulation.sampled_loop`: a continuous plant under a
  sampled controller, with dead time, saturation and sensors;
* :mod:`~pendulab.simulation.continuous_loop`: the continuous loop with a
  Padé delay;
* :mod:`~pendulab.simulation.loop_analysis`: the exact discrete loop, its
  stability, and every crossing and margin of a loop gain;
* :mod:`~pendulab.simulation.tables`: those analyses as tables.
"""

from .continuous_loop import continuous_loop_initial_response
from .loop_analysis import (
    MARGINAL_TOLERANCE,
    LoopCrossings,
    actuator_limit_sweep,
    discrete_loop,
    discrete_loop_poles,
    loop_crossings,
    loop_is_stable,
    loop_stability,
)
from .sampled_loop import simulate_sampled_loop, simulate_tap
from .tables import crossings_table, stability_table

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
    "actuator_limit_sweep",
    "crossings_table",
    "stability_table",
]
