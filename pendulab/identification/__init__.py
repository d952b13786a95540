"""Generic identification methods, one module per method.

* :mod:`~pendulab.identification.autoregressive`: AR(2) least squares and
  instrumental variables on a free response;
* :mod:`~pendulab.identification.damped_sinusoid`: the damped-sinusoid fit;
* :mod:`~pendulab.identification.amplitude_damping`: damping against amplitude;
* :mod:`~pendulab.identification.step_response`: two-pole step fits, with and
  without dead time, and the settling-time rule;
* :mod:`~pendulab.identification.noise_study`: how sensor noise moves the
  free-response estimators;
* :mod:`~pendulab.identification.free_swing`: the nonlinear free-swing fit (any
  release, viscous, quadratic and dry friction), on the integrator of
  :mod:`~pendulab.identification.swing_model`;
* :mod:`~pendulab.identification.friction_law`: which friction law a free swing
  follows, from its half cycles;
* :mod:`~pendulab.identification.release`: a recording that starts before the release.

The last four are imported by name (``from pendulab.identification import free_swing``),
not re-exported here.

The identification chain of one rig (which recordings, which model, the gain
``K``) belongs to that rig's subpackage, e.g.
:mod:`pendulab.servo_pendulum.identification`.
"""

from .amplitude_damping import AmplitudeDamping, fit_amplitude_damping, local_damping
from .autoregressive import (
    ar2_instrumental_variables,
    ar2_least_squares,
    ar_discrete_poles,
    discrete_to_continuous_poles,
)
from .damped_sinusoid import DampedSinusoidFit, fit_damped_sinusoid
from .noise_study import noise_sensitivity
from .step_response import (
    CriticallyDampedFit,
    SettlingTimeFit,
    TwoPoleFit,
    fit_critically_damped_step,
    fit_settling_time_rule,
    fit_two_pole_step,
    rule_pole_after_dead_time,
)

__all__ = [
    "ar2_least_squares",
    "ar2_instrumental_variables",
    "ar_discrete_poles",
    "discrete_to_continuous_poles",
    "DampedSinusoidFit",
    "fit_damped_sinusoid",
    "local_damping",
    "AmplitudeDamping",
    "fit_amplitude_damping",
    "noise_sensitivity",
    "TwoPoleFit",
    "CriticallyDampedFit",
    "SettlingTimeFit",
    "fit_two_pole_step",
    "fit_critically_damped_step",
    "fit_settling_time_rule",
    "rule_pole_after_dead_time",
]
