"""The pendulum from any free response: the estimator that is valid for the recording.

The report's range is a release within ±30°, recorded from the release, with viscous-like
friction; there the damped-sinusoid fit (:func:`~pendulab.servo_pendulum.identification.
identify_pendulum`, chapter 1) is the book's estimate. Beyond it (a larger swing, a
recording that starts mid-swing, dry friction) the nonlinear free-swing fit
(:func:`~pendulab.identification.free_swing.fit_free_swing`: sin θ, viscous, quadratic and
Coulomb friction, the initial state fitted) is. :func:`identify_free_response` chooses
between them by that rule (``model="auto"``), or uses the one asked for, and says in
one-line warnings what a user should know about the recording.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..data import Recording
from ..identification.free_swing import FreeSwingFit, fit_free_swing
from ..identification.friction_law import measure_half_cycles
from ..identification.release import held_samples
from . import identification
from .identification import PendulumIdentification

__all__ = ["LINEAR_RANGE", "MODELS", "FreeResponseIdentification", "identify_free_response"]

#: The report's linear range: releases within ±30° (rad).
LINEAR_RANGE = math.radians(30.0)

#: The ``model`` choices.
MODELS = ("auto", "linear", "nonlinear")

#: A recording starts mid-swing when its fitted initial rate exceeds this share of ωn·amplitude.
MID_SWING = 0.2


@dataclass(frozen=True)
class FreeResponseIdentification:
    """The pendulum from a free response, by the estimator valid for it.

    Attributes
    ----------
    linear : PendulumIdentification
        The damped-sinusoid fit and the report's AR(2) (chapter 1).
    swing : FreeSwingFit or None
        The nonlinear free-swing fit (None when ``model="linear"`` was asked for).
    model : str
        ``"linear"`` or ``"nonlinear"``: the estimator of :attr:`natural_frequency`.
    amplitude : float
        The largest swing from the offset (rad).
    warnings : list of str
        One line each: what a user should know about the recording.
    held : float
        How long the recording shows the pendulum held still before its release (s): those
        samples are left out of both fits (:mod:`~pendulab.identification.release`).
    """

    linear: PendulumIdentification
    swing: FreeSwingFit | None
    model: str
    amplitude: float
    warnings: list[str] = field(default_factory=list)
    held: float = 0.0

    @property
    def natural_frequency(self) -> float:
        """ωn of the chosen estimator (rad/s)."""
        source = self.swing if self.model == "nonlinear" else self.linear.fit
        return float(source.natural_frequency)

    def to_dict(self) -> dict:
        """The linear identification's keys, those of the chosen estimator, and the new ones.

        Returns
        -------
        dict
            :meth:`PendulumIdentification.to_dict`, with ``natural_frequency``,
            ``damping_ratio`` and their ``_std`` (rad/s, dimensionless) and ``estimator``
            from the chosen estimator; plus ``model``, ``amplitude`` (rad), ``friction``
            (``viscous_damping_ratio``, ``quadratic_drag`` (1/rad) and ``coulomb_friction``
            (rad/s²), each with its ``_std``; None where not estimated), ``held`` (s) and
            ``warnings``.
        """
        out = self.linear.to_dict()
        out["model"] = self.model
        out["amplitude"] = float(self.amplitude)
        out["held"] = float(self.held)
        if self.model == "nonlinear":
            s = self.swing
            out["natural_frequency"] = float(s.natural_frequency)
            out["natural_frequency_std"] = float(s.natural_frequency_std)
            out["damping_ratio"] = float(s.damping_ratio)
            out["damping_ratio_std"] = float(s.damping_ratio_std)
            out["estimator"] = (
                "nonlinear free-swing least squares ("
                + ("+".join(s.friction_terms) or "no friction")
                + ")"
            )
        if self.swing is not None:
            s = self.swing
            friction = {
                "viscous_damping_ratio": s.damping_ratio,
                "viscous_damping_ratio_std": s.damping_ratio_std,
                "quadratic_drag": s.quadratic_drag,
                "quadratic_drag_std": s.quadratic_drag_std,
                "coulomb_friction": s.coulomb_friction,
                "coulomb_friction_std": s.coulomb_friction_std,
            }
        else:
            fit = self.linear.fit
            friction = {
                "viscous_damping_ratio": fit.damping_ratio,
                "viscous_damping_ratio_std": fit.damping_ratio_std,
                "quadratic_drag": None,
                "quadratic_drag_std": None,
                "coulomb_friction": None,
                "coulomb_friction_std": None,
            }
        out["friction"] = {k: (None if v is None else float(v)) for k, v in friction.items()}
        out["warnings"] = list(self.warnings)
        return out


def identify_free_response(
    recording: Recording, model: str = "auto"
) -> FreeResponseIdentification:
    """Identify the pendulum from a free response, by the estimator valid for it.

    ``"auto"`` takes the nonlinear free-swing fit when the swing exceeds the report's ±30°,
    when the recording starts mid-swing (the fitted initial rate is above 0.2 ωn times the
    amplitude), or when that fit finds dry (Coulomb) friction; otherwise the damped-sinusoid
    fit, the book's estimate in the report's range.

    Parameters
    ----------
    recording : Recording
        A free response (columns ``t, theta``; s, rad).
    model : {"auto", "linear", "nonlinear"}
        The estimator: chosen by the rule above, or the one named.

    Returns
    -------
    FreeResponseIdentification
        Both fits (the nonlinear one unless ``"linear"`` was asked for), the chosen model,
        the amplitude (rad) and the warnings.

    Raises
    ------
    ValueError
        If ``model`` is not one of :data:`MODELS`.
    """
    if model not in MODELS:
        raise ValueError(f"model must be one of {', '.join(MODELS)}, got {model!r}")
    held, first_sample = _held_start(recording), float(recording.t[0])
    if held:  # before the release it is not a free response: left out of both fits
        recording = Recording.from_arrays(
            recording.source,
            "pendulum",
            t=recording.t[held:],
            theta=recording["theta"][held:],
        )
    linear = identification.identify_pendulum(recording)
    t, theta = recording.t, recording["theta"]
    fit = linear.fit
    usable = all(
        math.isfinite(v)
        for v in (fit.natural_frequency, fit.natural_frequency_std, fit.damping_ratio, fit.offset)
    )
    # A linear fit that is not finite (absurd units) is reported as such, not fitted again.
    swing = None if model == "linear" or not usable else fit_free_swing(t, theta)
    if swing is not None:
        amplitude = float(swing.amplitude)
    else:
        with np.errstate(over="ignore", invalid="ignore"):
            amplitude = float(np.max(np.abs(theta - fit.offset)))
    warnings = []
    if amplitude > LINEAR_RANGE:
        warnings.append(
            f"the swing reaches {math.degrees(amplitude):.0f} deg, beyond the report's ±30 deg "
            "linear range"
        )
    if np.all(np.abs(np.imag(linear.ar_discrete_poles)) == 0):
        warnings.append(
            f"the AR(2) poles are real at this sample rate (Ts = {linear.sample_time:g} s): "
            "the report's method sees no oscillation"
        )
    mid_swing = False
    if swing is not None:
        mid_swing = abs(swing.initial_rate) > MID_SWING * swing.natural_frequency * amplitude
        if mid_swing:
            warnings.append("the recording starts mid-swing, not at the release")
        warnings.extend(w for w in swing.warnings if w not in warnings)
    if swing is None:
        model = "linear"
    elif model == "auto":
        dry = "coulomb" in swing.friction_terms
        model = "nonlinear" if amplitude > LINEAR_RANGE or mid_swing or dry else "linear"
    held_time = float(recording.t[0]) - first_sample if held else 0.0
    return FreeResponseIdentification(linear, swing, model, amplitude, warnings, held_time)


def _held_start(recording: Recording) -> int:
    """Leading samples of the pendulum held before its release (0 if none can be told)."""
    t, theta = recording.t, recording["theta"]
    try:
        cycles = measure_half_cycles(t, theta)
    except ValueError:  # not a swing: identify_pendulum says why, in its own words
        return 0
    return held_samples(t, theta, cycles)
