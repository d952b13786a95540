"""Two-pole models fitted to a step response, with and without dead time.

Three estimators of ``gamma / (s^2 + beta s + alpha)`` from one recorded step
of a command ``u`` (lab report §2.3.1):

* :func:`fit_two_pole_step`: the free fit without dead time, the analogue of
  MATLAB's ``tfest`` with two poles, which the report rejects;
* :func:`fit_critically_damped_step`: ``gamma e^{-s tau} / (s - p)^2``, which
  also estimates the dead time ``tau``;
* :func:`fit_settling_time_rule`: the report's rule ``p = -4 / t_s``;
* :func:`rule_pole_after_dead_time`: the same rule applied to a settling time
  read from the start of the recording, minus the step time and the dead time
  (the hypothesis that explains the report's printed pole, chapter 2).
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.optimize import least_squares

from ..data import Recording, StepEvent, find_step, require_response, require_samples
from ..delay import delayed_step_response
from ..second_order import CRITICAL_SETTLING_CONSTANT, percent_overshoot
from ..signals import settling_time

__all__ = [
    "MIN_STEP_SAMPLES",
    "DEFAULT_DELAY_STARTS",
    "TwoPoleFit",
    "CriticallyDampedFit",
    "SettlingTimeFit",
    "step_signals",
    "fit_two_pole_step",
    "fit_critically_damped_step",
    "fit_settling_time_rule",
    "rule_pole_after_dead_time",
]

#: Minimum samples after the step for a step-response fit.
MIN_STEP_SAMPLES = 30

#: Starting dead times of the multi-start fit (s): the cost is not convex in the delay.
DEFAULT_DELAY_STARTS = tuple(np.linspace(0.0, 0.15, 7))


def _pairs(values) -> list[list[float]]:
    return [[float(np.real(v)), float(np.imag(v))] for v in values]


@dataclass(frozen=True)
class TwoPoleFit:
    """``gamma / (s^2 + beta s + alpha)`` fitted to a step without constraints.

    Attributes
    ----------
    gain : float
        ``gamma`` (output units per input unit, times 1/s^2).
    beta : float
        ``beta`` (1/s).
    alpha : float
        ``alpha`` (1/s^2).
    rms_error : float
        Root mean square of the residuals (output units).
    """

    gain: float
    beta: float
    alpha: float
    rms_error: float

    @property
    def model(self) -> ct.TransferFunction:
        """``gamma / (s^2 + beta s + alpha)``."""
        return ct.tf([self.gain], [1.0, self.beta, self.alpha])

    @property
    def poles(self) -> np.ndarray:
        """The two poles (rad/s), upper first."""
        p = np.roots([1.0, self.beta, self.alpha]).astype(complex)
        return p[np.argsort(-p.imag, kind="stable")]

    @property
    def dc_gain(self) -> float:
        """``gamma / alpha``."""
        return self.gain / self.alpha

    @property
    def damping_ratio(self) -> float:
        """``beta / (2 sqrt(alpha))``."""
        return self.beta / (2 * np.sqrt(self.alpha))

    @property
    def overshoot(self) -> float:
        """Percent overshoot of the model's step response (0 if not underdamped)."""
        return percent_overshoot(self.damping_ratio)

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``gain`` (output units per input unit, times 1/s^2), ``beta``
            (1/s), ``alpha`` (1/s^2), ``poles`` (rad/s, as ``[real, imag]``
            pairs), ``dc_gain`` (output units per input unit),
            ``overshoot_percent`` (%) and ``rms_error`` (output units).
        """
        return {
            "gain": self.gain,
            "beta": self.beta,
            "alpha": self.alpha,
            "poles": _pairs(self.poles),
            "dc_gain": self.dc_gain,
            "overshoot_percent": self.overshoot,
            "rms_error": self.rms_error,
        }


class _CriticallyDamped:
    """Shared by fits that end in ``gamma / (s - p)^2``; needs ``pole`` and ``dc_gain``."""

    pole: float
    dc_gain: float

    @property
    def gain(self) -> float:
        """``gamma = dc_gain p^2``."""
        return self.dc_gain * self.pole**2

    @property
    def model(self) -> ct.TransferFunction:
        """``gamma / (s - p)^2``."""
        return ct.tf([self.gain], [1.0, -2.0 * self.pole, self.pole**2])


@dataclass(frozen=True)
class CriticallyDampedFit(_CriticallyDamped):
    """``gamma e^{-s tau} / (s - p)^2`` fitted by least squares.

    Attributes
    ----------
    pole : float
        The double pole ``p`` (rad/s, negative).
    dc_gain : float
        Final output per unit input, ``gamma / p^2``.
    delay : float
        Dead time ``tau`` (s).
    rms_error : float
        Root mean square of the residuals (output units).
    """

    pole: float
    dc_gain: float
    delay: float
    rms_error: float

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``pole`` (rad/s), ``gain`` (output units per input unit, times
            1/s^2), ``dc_gain`` (output units per input unit), ``delay`` (s)
            and ``rms_error`` (output units).
        """
        return {
            "pole": self.pole,
            "gain": self.gain,
            "dc_gain": self.dc_gain,
            "delay": self.delay,
            "rms_error": self.rms_error,
        }


@dataclass(frozen=True)
class SettlingTimeFit(_CriticallyDamped):
    """The report's rule: a critically damped pole from the settling time.

    Attributes
    ----------
    settling_time : float
        2 % settling time, measured from the step (s).
    dc_gain : float
        Final output per unit input.
    pole : float
        ``-rule_constant / settling_time`` (rad/s), the report's rule with 4,
        which holds for the envelope of an underdamped pair.
    pole_exact : float
        ``-5.834 / settling_time`` (rad/s), the 2 % settling time of an exact
        double pole (:data:`~pendulab.second_order.CRITICAL_SETTLING_CONSTANT`).
    """

    settling_time: float
    dc_gain: float
    pole: float
    pole_exact: float

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``settling_time`` (s), ``pole`` and ``pole_exact`` (rad/s),
            ``gain`` (output units per input unit, times 1/s^2) and
            ``dc_gain`` (output units per input unit).
        """
        return {
            "settling_time": self.settling_time,
            "pole": self.pole,
            "pole_exact": self.pole_exact,
            "gain": self.gain,
            "dc_gain": self.dc_gain,
        }


def step_signals(recording: Recording, output: str) -> tuple[StepEvent, np.ndarray, np.ndarray]:
    """The step in ``u``, the time and the output column, checked for a fit.

    Parameters
    ----------
    recording : Recording
        A step recording with columns ``t``, ``u`` and ``output``.
    output : str
        Name of the output column.

    Returns
    -------
    step : StepEvent
        The step found in ``u``.
    t : numpy.ndarray
        Time (s).
    y : numpy.ndarray
        The output column.

    Raises
    ------
    NoStepError, TooFewSamplesError, NoResponseError
        If ``u`` has no step, fewer than :data:`MIN_STEP_SAMPLES` samples
        follow it, or the output does not respond.
    """
    step = find_step(recording, "u")
    require_samples(
        recording,
        step.index + MIN_STEP_SAMPLES,
        f"a step-response fit ({MIN_STEP_SAMPLES} samples after the step)",
    )
    require_response(recording, output, step)
    return step, recording.t, recording[output]


def _rest_level(y: np.ndarray, step: StepEvent) -> float:
    return float(np.mean(y[: step.index]))


def _final_level(y: np.ndarray, step: StepEvent) -> float:
    return float(np.mean(y[-max(3, (len(y) - step.index) // 5) :]))


def fit_two_pole_step(recording: Recording, output: str = "phi", delay: float = 0.0) -> TwoPoleFit:
    """Fit ``gamma / (s^2 + beta s + alpha)`` to a step by output-error least squares.

    With ``delay = 0`` (the default) this is the analogue of MATLAB's
    ``tfest`` with two poles, no zeros and no dead time: the fit the report
    rejects (§2.3.1) because its poles come out complex. Give the dead time
    found by :func:`fit_critically_damped_step` to see what the same free fit
    does once the delay is accounted for.

    Parameters
    ----------
    recording : Recording
        A step recording (columns ``t``, ``u`` and ``output``).
    output : str
        The output column.
    delay : float
        Dead time assumed by the model (s).

    Returns
    -------
    TwoPoleFit
        ``gamma`` (output units per input unit, times 1/s^2), ``beta``
        (1/s), ``alpha`` (1/s^2) and the RMS residual (output units).
    """
    step, t, y = step_signals(recording, output)
    target = y - _rest_level(y, step)
    critical = fit_critically_damped_step(recording, output, estimate_delay=False)
    omega0 = -critical.pole

    def model(p):
        gain, beta, alpha = p
        system = ct.tf([gain], [1.0, beta, alpha])
        return delayed_step_response(system, t, step.time, step.amplitude, delay)

    start = [critical.dc_gain * omega0**2, 2 * omega0, omega0**2]
    # The gain may be negative (a sensor wired the other way); beta and alpha may not.
    solution = least_squares(
        lambda p: model(p) - target,
        start,
        x_scale="jac",
        bounds=([-np.inf, 0, 0], [np.inf, np.inf, np.inf]),
    )
    gain, beta, alpha = solution.x
    return TwoPoleFit(
        gain=float(gain),
        beta=float(beta),
        alpha=float(alpha),
        rms_error=float(np.sqrt(np.mean(solution.fun**2))),
    )


def _critical_step(t, step_time, amplitude, dc_gain, omega, delay):
    elapsed = np.clip(t - step_time - delay, 0.0, None)
    return amplitude * dc_gain * (1.0 - (1.0 + omega * elapsed) * np.exp(-omega * elapsed))


def fit_critically_damped_step(
    recording: Recording,
    output: str = "phi",
    estimate_delay: bool = True,
    delay_starts=DEFAULT_DELAY_STARTS,
    max_delay: float = 0.5,
) -> CriticallyDampedFit:
    """Fit ``gamma e^{-s tau} / (s - p)^2`` to a step by least squares.

    The step response of a double pole is known in closed form,
    ``y = dc u (1 - (1 + omega t') e^{-omega t'})`` with
    ``t' = t - t_step - tau``, so the fit is exact for any dead time, not
    only whole samples. The cost is not convex in ``tau``, so the fit starts
    from each of ``delay_starts`` and keeps the best.

    Parameters
    ----------
    recording : Recording
        A step recording (columns ``t``, ``u`` and ``output``).
    output : str
        The output column.
    estimate_delay : bool
        If False, the dead time is fixed at zero.
    delay_starts : sequence of float
        Starting dead times of the multi-start (s).
    max_delay : float
        Upper bound of the dead time (s).

    Returns
    -------
    CriticallyDampedFit
        The double pole ``p`` (rad/s), the DC gain (output units per input
        unit), the dead time ``tau`` (s) and the RMS residual (output units).
    """
    step, t, y = step_signals(recording, output)
    target = y - _rest_level(y, step)
    dc0 = _final_level(target, step) / step.amplitude
    ts = settling_time(t, target, step.time)
    omega0 = CRITICAL_SETTLING_CONSTANT / max(ts, 5 * recording.sample_time)
    best = None
    for tau0 in delay_starts if estimate_delay else [0.0]:
        if estimate_delay:

            def residual(p):
                return _critical_step(t, step.time, step.amplitude, p[0], p[1], p[2]) - target

            x0 = [dc0, omega0, min(float(tau0), max_delay)]
            lower, upper = [-np.inf, 1e-3, 0.0], [np.inf, np.inf, max_delay]
        else:

            def residual(p):
                return _critical_step(t, step.time, step.amplitude, p[0], p[1], 0.0) - target

            x0, lower, upper = [dc0, omega0], [-np.inf, 1e-3], [np.inf, np.inf]
        solution = least_squares(residual, x0, bounds=(lower, upper), x_scale="jac")
        if best is None or solution.cost < best.cost:
            best = solution
    dc, omega = best.x[0], best.x[1]
    delay = float(best.x[2]) if estimate_delay else 0.0
    return CriticallyDampedFit(
        pole=-float(omega),
        dc_gain=float(dc),
        delay=delay,
        rms_error=float(np.sqrt(np.mean(best.fun**2))),
    )


def fit_settling_time_rule(
    recording: Recording, output: str = "phi", band: float = 0.02, rule_constant: float = 4.0
) -> SettlingTimeFit:
    """The report's rule: ``p = -4 / t_s`` from the 2 % settling time of the step (§2.3.1).

    Parameters
    ----------
    recording : Recording
        A step recording (columns ``t``, ``u`` and ``output``).
    output : str
        The output column.
    band : float
        Relative half-width of the settling band.
    rule_constant : float
        The constant of the rule (the report's 4).

    Returns
    -------
    SettlingTimeFit
        The 2 % settling time (s), the DC gain (output units per input unit)
        and the poles of the report's rule and of an exact double pole
        (rad/s).
    """
    step, t, y = step_signals(recording, output)
    target = y - _rest_level(y, step)
    # A response already inside the band at the first sample settles within one sample.
    ts = max(settling_time(t, target, step.time, band), recording.sample_time)
    final = _final_level(target, step)
    return SettlingTimeFit(
        settling_time=ts,
        dc_gain=final / step.amplitude,
        pole=-rule_constant / ts,
        pole_exact=-CRITICAL_SETTLING_CONSTANT / ts,
    )


def rule_pole_after_dead_time(
    settling_time_from_start: float,
    step_time: float,
    delay: float,
    rule_constant: float = 4.0,
) -> float:
    """The settling-time rule on a settling time read from the start of the recording.

    ``p = -c / (t_0 - t_step - tau)``: the time ``t_0`` at which the response
    settles, counted from the start of the recording, minus the time of the
    step and the dead time, through the rule with constant ``c``. With the
    lab report's printed ``t_0 = 1.3025`` s, a step at 1 s and ``tau = 0.03`` s
    this gives its printed pole, -14.6789 rad/s (chapter 2).

    Parameters
    ----------
    settling_time_from_start : float
        When the response settles, counted from the start of the recording (s).
    step_time : float
        When the command stepped (s).
    delay : float
        Dead time (s).
    rule_constant : float
        The rule's constant: the report's 4, or
        :data:`~pendulab.second_order.CRITICAL_SETTLING_CONSTANT` (5.834) for
        the 2 % settling time of an exact double pole.

    Returns
    -------
    float
        The pole (rad/s, negative).

    Raises
    ------
    ValueError
        If the response settles before the step plus the dead time.
    """
    remaining = float(settling_time_from_start) - float(step_time) - float(delay)
    if remaining <= 0:
        raise ValueError(
            f"settling at {settling_time_from_start} s is not after the step at {step_time} s "
            f"plus the dead time of {delay} s"
        )
    return -float(rule_constant) / remaining
