"""Generic controller design methods.

* :mod:`~pendulab.design.root_locus`: a PID designed on the root locus: place
  its two zeros, check the angle condition at a target pole, and pick the gain
  (the thesis' §3.4 method).
"""

from .root_locus import (
    FORMS,
    ClosestGain,
    angle_deficit,
    closed_loop_poles,
    closest_gain,
    locus_open_loop,
    magnitude_gain,
    pid_gains,
    pid_transfer_function,
    pid_zeros,
    zeros_from_time_constants,
)

__all__ = [
    "FORMS",
    "ClosestGain",
    "angle_deficit",
    "closed_loop_poles",
    "closest_gain",
    "locus_open_loop",
    "magnitude_gain",
    "pid_gains",
    "pid_transfer_function",
    "pid_zeros",
    "zeros_from_time_constants",
]
