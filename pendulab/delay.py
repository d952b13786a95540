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

__all__ = [
    "delayed_step_response",
    "pade",
    "pade_phase_error",
    "pade_validity_frequency",
    "crossover_limit",
    "design_delay",
    "delay_samples",
    "frequency_response",
]


def _step_increment(
    A: np.ndarray, B: np.ndarray, duration: float
) -> tuple[np.ndarray, np.ndarray]:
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
    states = _propagate(transition, increment, state, len(t) - first)
    y[first:] = amplitude * (states @ C + D)
    return y


def _propagate(transition: np.ndarray, increment: np.ndarray, state: np.ndarray, n: int):
    """States x_0 … x_{n-1} of x_{k+1} = Φ x_k + Γ, by blocks of powers instead of n steps.

    With z = (x, 1) and M = [[Φ, Γ], [0, 1]], z_k = M^k z_0: the powers M^0 …
    M^{b-1} are formed once, then each block of b states is one matrix
    product, and z jumps by M^b between blocks (n/b + b small products).
    """
    m = len(state)
    M = np.eye(m + 1)
    M[:m, :m], M[:m, m] = transition, increment
    block = max(1, min(n, 32))
    powers = np.empty((block, m + 1, m + 1))
    powers[0] = np.eye(m + 1)
    for j in range(1, block):
        powers[j] = M @ powers[j - 1]
    jump = M @ powers[-1]
    z = np.append(state, 1.0)
    states = np.empty((n, m))
    for start in range(0, n, block):
        count = min(block, n - start)
        states[start : start + count] = (powers[:count] @ z)[:, :m]
        z = jump @ z
    return states


def pade(delay: float, order: int) -> ct.TransferFunction:
    """Padé approximation of ``e^{-s delay}`` of the given order, as a transfer function.

    Wraps :func:`control.pade`, which returns ``(num, den)``.

    Parameters
    ----------
    delay : float
        Dead time to approximate (s), ``>= 0``.
    order : int
        Order of the approximation (degree of numerator and denominator),
        ``>= 1``.

    Returns
    -------
    control.TransferFunction
        The rational approximation of ``e^{-s delay}`` (dimensionless, unit
        gain at every frequency).

    Raises
    ------
    ValueError
        If ``delay`` is negative or ``order`` is less than 1.
    """
    if delay < 0:
        raise ValueError(f"delay must be non-negative, got {delay:g} s")
    if order < 1:
        raise ValueError(f"order must be at least 1, got {order}")
    num, den = ct.pade(delay, order)
    return ct.tf(num, den, name=f"pade{order}")


def pade_phase_error(delay: float, order: int, frequencies: np.ndarray) -> np.ndarray:
    """Phase of the Padé approximation minus the exact phase ``-w delay`` (rad).

    The phase is summed from the angles of ``jw`` seen from each zero and
    pole, each continuous in ``w``, so it needs no unwrapping and is right at
    any single frequency.

    Parameters
    ----------
    delay : float
        Dead time (s), ``>= 0``.
    order : int
        Order of the Padé approximation, ``>= 1``.
    frequencies : array_like
        Frequencies ``w`` (rad/s).

    Returns
    -------
    numpy.ndarray
        Phase error at each frequency (rad); zero at ``w = 0``.
    """
    w = np.atleast_1d(np.asarray(frequencies, dtype=float))
    approximation = pade(delay, order)
    zeros, poles = approximation.zeros(), approximation.poles()

    def angles(s, roots):
        # angle(jw - r) up to a constant: seen from the side of the imaginary axis
        # away from r, the vector never crosses the branch cut of angle().
        roots = roots[None, :]
        return np.where(roots.real > 0, np.angle(roots - s), np.angle(s - roots))

    def phase(omega):
        s = 1j * np.asarray(omega, float)[:, None]
        return np.sum(angles(s, zeros), axis=1) - np.sum(angles(s, poles), axis=1)

    # Measured from w = 0, where the approximation's phase is zero (mod 2 pi).
    return phase(w) - phase(np.zeros(1))[0] + w * delay


def pade_validity_frequency(delay: float, order: int, tolerance_deg: float = 5.0) -> float:
    """Largest frequency (rad/s) below which the Padé phase is close to the exact phase.

    Close means within ``tolerance_deg`` of ``-w delay``. The phase error of a
    Padé approximation grows monotonically from zero, so the answer is the
    first crossing of the tolerance, found by bisection on a logarithmic grid.

    Parameters
    ----------
    delay : float
        Dead time (s).
    order : int
        Order of the Padé approximation, ``>= 1``.
    tolerance_deg : float, default 5.0
        Largest accepted phase error (degrees).

    Returns
    -------
    float
        The frequency at which the phase error reaches the tolerance
        (rad/s); ``inf`` if ``delay <= 0`` or the error never reaches it.
    """
    from scipy.optimize import brentq

    if delay <= 0:
        return float("inf")
    tolerance = np.deg2rad(tolerance_deg)
    w = np.logspace(-3, 4, 4000) / delay
    error = np.abs(pade_phase_error(delay, order, w))
    above = np.flatnonzero(error > tolerance)
    if len(above) == 0:
        return float("inf")
    i = above[0]
    if i == 0:
        return float(w[0])

    def excess(frequency):
        return float(np.abs(pade_phase_error(delay, order, [frequency]))[0] - tolerance)

    return float(brentq(excess, w[i - 1], w[i], xtol=1e-10 * w[i]))


def crossover_limit(delay: float, phase_budget_deg: float = 30.0) -> float:
    """Largest crossover frequency (rad/s) at which the delay costs at most the phase budget.

    The delay's phase is ``-w delay``, so ``w_max = budget / delay``; the
    report's rule (at most 30 degrees, for a 60-degree phase margin) with
    0.065 s gives 8.06 rad/s.

    Parameters
    ----------
    delay : float
        Dead time (s), ``> 0``.
    phase_budget_deg : float, default 30.0
        Phase lag the delay may cost at crossover (degrees).

    Returns
    -------
    float
        The largest crossover frequency ``w_max`` (rad/s).

    Raises
    ------
    ValueError
        If ``delay`` is not positive.
    """
    if delay <= 0:
        raise ValueError(f"delay must be positive, got {delay:g} s")
    return float(np.deg2rad(phase_budget_deg) / delay)


def design_delay(dead_time: float, sample_time: float) -> float:
    """Delay to design for: the dead time plus half a sample (s).

    A zero-order hold delays the signal it reconstructs by ``Ts/2`` on
    average, so a sampled controller adds half a sample to the plant's dead
    time (report §3.1: 0.06 + 0.005 = 0.065 s).

    Parameters
    ----------
    dead_time : float
        Dead time of the plant (s).
    sample_time : float
        Sample time ``Ts`` of the controller (s).

    Returns
    -------
    float
        ``dead_time + sample_time / 2`` (s).
    """
    return float(dead_time + sample_time / 2.0)


def delay_samples(delay: float, sample_time: float) -> int:
    """Whole samples of dead time, ``round(delay / Ts)``.

    Parameters
    ----------
    delay : float
        Dead time (s); must be a whole number of samples.
    sample_time : float
        Sample time ``Ts`` (s).

    Returns
    -------
    int
        Number of samples of dead time (dimensionless).

    Raises
    ------
    ValueError
        If ``delay`` is not a multiple of ``sample_time`` (to 1e-9 relative).
    """
    n = int(round(delay / sample_time))
    if abs(n * sample_time - delay) > 1e-9 * max(1.0, delay):
        raise ValueError(
            f"a dead time of {delay:g} s is not a whole number of {sample_time:g} s samples"
        )
    return n


def frequency_response(system: ct.LTI, frequencies: np.ndarray, delay: float = 0.0) -> np.ndarray:
    """``G(jw) e^{-jw delay}`` at each frequency (rad/s), as a complex array.

    python-control cannot hold a dead time inside a continuous transfer
    function; its frequency response is exact all the same.

    Parameters
    ----------
    system : control.TransferFunction or control.StateSpace
        Continuous-time, single input and output.
    frequencies : array_like
        Frequencies ``w`` (rad/s).
    delay : float, default 0.0
        Dead time (s).

    Returns
    -------
    numpy.ndarray
        Complex ``G(jw) e^{-jw delay}`` at each frequency, flattened (output
        units per input unit).
    """
    w = np.asarray(frequencies, dtype=float)
    return np.asarray(system(1j * w), dtype=complex).ravel() * np.exp(-1j * w * delay)
