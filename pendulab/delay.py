"""Dead time: exact delayed responses of linear models.

The servo starts moving some tens of milliseconds after the command changes
(report §2.4.3). A dead time ``tau`` is not rational, so python-control cannot
hold it inside a transfer function; for a *step* input, however, the delayed
response is simply the step response shifted by ``tau``, and it can be
sampled exactly at any ``tau``, not only at multiples of the sample time.
"""

from __future__ import annotations

import control as ct
import numpy as np
from scipy.linalg import expm

__all__ = ["delayed_step_response"]


def _step_increment(A: np.ndarray, B: np.ndarray, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(exp(A d), integral_0^d exp(A s) ds B)`` for a duration ``d`` (s)."""
    n = A.shape[0]
    augmented = np.zeros((n + 1, n + 1))
    augmented[:n, :n] = A * duration
    augmented[:n, n:] = B * duration
    exponential = expm(augmented)
    return exponential[:n, :n], exponential[:n, n]


def delayed_step_response(
    system: ct.LTI,
    t: np.ndarray,
    step_time: float,
    amplitude: float = 1.0,
    delay: float = 0.0,
) -> np.ndarray:
    """Sample the response of a SISO system, at rest, to a delayed step.

    The input is ``amplitude * h(t - step_time - delay)`` where ``h`` is the
    unit step. The result is exact at every sample (no Padé approximation,
    no rounding of the delay to whole samples).

    Parameters
    ----------
    system : control.TransferFunction or control.StateSpace
        Continuous-time, single input and output.
    t : array_like
        Uniformly spaced sample times (s).
    step_time : float
        When the command steps (s).
    amplitude : float
        Size of the step (input units, e.g. rad).
    delay : float
        Dead time between the command and the response (s), ``>= 0``.

    Returns
    -------
    numpy.ndarray
        The output at each time in ``t``; zero before the delayed step.
    """
    if delay < 0:
        raise ValueError(f"delay must be non-negative, got {delay:g} s")
    sys = ct.ss(system)
    if not sys.isctime():
        raise ValueError("delayed_step_response needs a continuous-time system")
    if sys.ninputs != 1 or sys.noutputs != 1:
        raise ValueError("delayed_step_response needs a single-input single-output system")
    A, B = np.asarray(sys.A, float), np.asarray(sys.B, float)
    C, D = np.asarray(sys.C, float)[0], float(np.asarray(sys.D)[0, 0])
    t = np.asarray(t, dtype=float)
    y = np.zeros(len(t))
    elapsed = t - (step_time + delay)
    # A tiny tolerance so that a step landing on a sample counts as applied there.
    started = np.flatnonzero(elapsed >= -1e-12 * max(1.0, abs(step_time)))
    if len(started) == 0:
        return y
    first = started[0]
    sample_time = float(t[1] - t[0]) if len(t) > 1 else 1.0
    transition, increment = _step_increment(A, B, sample_time)
    _, state = _step_increment(A, B, max(float(elapsed[first]), 0.0))
    n_after = len(t) - first
    outputs = np.empty(n_after)
    for k in range(n_after):
        outputs[k] = C @ state
        state = transition @ state + increment
    y[first:] = amplitude * (outputs + D)
    return y
