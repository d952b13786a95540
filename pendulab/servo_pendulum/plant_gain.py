"""The gain ``K`` of the full servo-pendulum plant, by regression on its steps (report §2.4.1)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import control as ct
import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from ..data import Recording, StepEvent
from ..delay import delayed_step_response
from ..identification.step_response import step_signals
from ..metrics import percent_error
from .models import full_plant_ss, full_plant_tf

__all__ = [
    "DEFAULT_MAX_DELAY",
    "PlantStepFit",
    "PlantIdentification",
    "identify_plant",
    "zeros_at_origin",
    "step_final_value",
    "step_oscillation_amplitude",
    "dead_time_errors",
]


@dataclass(frozen=True)
class PlantStepFit:
    """One full-plant step: the dead time that fits it best and its own gain.

    Attributes
    ----------
    source : str
        The recording's file.
    step : StepEvent
        The command step.
    delay : float
        Best dead time (s).
    gain : float
        This step's own least-squares ``K`` (dimensionless).
    t : numpy.ndarray
        Time (s).
    measured : numpy.ndarray
        The recorded angle, rest value removed (rad).
    unit_response : numpy.ndarray
        The model's response with ``K = 1`` (rad).
    """

    source: str
    step: StepEvent
    delay: float
    gain: float
    t: np.ndarray
    measured: np.ndarray
    unit_response: np.ndarray

    def simulated(self, plant_gain: float) -> np.ndarray:
        """Model response for a given ``K`` (rad).

        Parameters
        ----------
        plant_gain : float
            ``K`` (dimensionless).

        Returns
        -------
        numpy.ndarray
            The pendulum angle at each time in ``t``, rest value removed
            (rad).
        """
        return plant_gain * self.unit_response

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``source``, ``delay`` (s) and ``gain`` (this step's own ``K``,
            dimensionless).
        """
        return {"source": self.source, "delay": self.delay, "gain": self.gain}


@dataclass(frozen=True)
class PlantIdentification:
    """Result of :func:`identify_plant`: the gain ``K`` and the models built from it.

    Attributes
    ----------
    plant_gain : float
        ``K`` (dimensionless).
    servo_gain, servo_pole : float
        ``gamma`` (1/s^2) and ``p`` (rad/s) of the servo used.
    natural_frequency, damping_ratio : float
        The pendulum used (rad/s, dimensionless); ``damping_ratio`` is refitted
        if :func:`identify_plant` was asked to.
    steps : list of PlantStepFit
        One entry per recording.
    pendulum_source : str
        Which pendulum model was used, in words.
    """

    plant_gain: float
    servo_gain: float
    servo_pole: float
    natural_frequency: float
    damping_ratio: float
    steps: list[PlantStepFit]
    pendulum_source: str = ""

    @property
    def pendulum_a1(self) -> float:
        """``a1 = 2 zeta omega_n`` (1/s) of the pendulum used."""
        return 2.0 * self.damping_ratio * self.natural_frequency

    @property
    def pendulum_a0(self) -> float:
        """``a0 = omega_n^2`` (1/s^2) of the pendulum used."""
        return self.natural_frequency**2

    @property
    def transfer_function(self) -> ct.TransferFunction:
        """``G(s) = K gamma s^2 / ((s - p)^2 (s^2 + a1 s + a0))`` without the delay."""
        return full_plant_tf(*self._parameters())

    @property
    def state_space(self) -> ct.StateSpace:
        """The four-state model of §2.4.2 from the same numbers."""
        return full_plant_ss(*self._parameters())

    def _parameters(self) -> tuple[float, float, float, float, float]:
        return (
            self.plant_gain,
            self.servo_gain,
            self.servo_pole,
            self.natural_frequency,
            self.damping_ratio,
        )

    @property
    def numerator_gain(self) -> float:
        """``K gamma``, the report's -222.15."""
        return self.plant_gain * self.servo_gain

    @property
    def delay(self) -> float:
        """Worst dead time over the steps (s)."""
        return float(max(s.delay for s in self.steps))

    def table(self, window: float = 5.0) -> pd.DataFrame:
        """One row per step: best dead time, the step's own K, and the error of the common model.

        Parameters
        ----------
        window : float
            Seconds from the step over which the error is measured
            (:func:`pendulab.metrics.percent_error`, for the common ``K``).

        Returns
        -------
        pandas.DataFrame
            Columns: recording, u (rad), dead time (s), own K
            (dimensionless) and the error over ``window`` (%).
        """
        rows = []
        for s in self.steps:
            inside = (s.t >= s.step.time) & (s.t < s.step.time + window)
            error = percent_error(s.measured[inside], s.simulated(self.plant_gain)[inside])
            rows.append(
                {
                    "recording": Path(s.source).stem,
                    "u (rad)": round(s.step.amplitude, 4),
                    "dead time (s)": round(s.delay, 4),
                    "own K": round(s.gain, 4),
                    f"error over {window:g} s (%)": round(error, 2),
                }
            )
        return pd.DataFrame.from_records(rows)

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``plant_gain`` (``K``, dimensionless), ``numerator_gain``
            (``K gamma``, 1/s^2), ``servo`` (``pole`` in rad/s, ``gain`` in
            1/s^2), ``pendulum`` (``natural_frequency`` in rad/s,
            ``damping_ratio`` dimensionless, ``a1`` in 1/s, ``a0`` in 1/s^2
            and ``source`` in words), ``delay`` (worst dead time, s) and
            ``per_step`` (:meth:`PlantStepFit.to_dict` of each step).
        """
        return {
            "plant_gain": self.plant_gain,
            "numerator_gain": self.numerator_gain,
            "servo": {"pole": self.servo_pole, "gain": self.servo_gain},
            "pendulum": {
                "natural_frequency": self.natural_frequency,
                "damping_ratio": self.damping_ratio,
                "a1": self.pendulum_a1,
                "a0": self.pendulum_a0,
                "source": self.pendulum_source,
            },
            "delay": self.delay,
            "per_step": [s.to_dict() for s in self.steps],
        }


#: Dead times searched for each plant step (s): 0 to 0.15 s. The grid's step is set per recording.
DEFAULT_MAX_DELAY = 0.15


def _best_delays(recordings, unit_ss, max_delay: float, grid_step: float | None):
    """For each plant step: the dead time on a grid whose own best gain fits best."""
    fits = []
    for recording in recordings:
        step, t, theta = step_signals(recording, "theta")
        y = theta - float(np.mean(theta[: step.index]))
        spacing = recording.sample_time / 4 if grid_step is None else grid_step
        grid = np.arange(0.0, max_delay + 1e-12, spacing)
        best = None
        for delay in grid:
            y1 = delayed_step_response(unit_ss, t, step.time, step.amplitude, delay)
            gain = float(y @ y1) / float(y1 @ y1)
            cost = float(np.sum((y - gain * y1) ** 2))
            if best is None or cost < best[0]:
                best = (cost, delay, gain, y1)
        _, delay, gain, y1 = best
        fits.append(
            PlantStepFit(
                source=recording.source,
                step=step,
                delay=float(delay),
                gain=gain,
                t=t,
                measured=y,
                unit_response=y1,
            )
        )
    return fits


def _common_gain(fits) -> float:
    numerator = sum(float(f.measured @ f.unit_response) for f in fits)
    denominator = sum(float(f.unit_response @ f.unit_response) for f in fits)
    return numerator / denominator


def identify_plant(
    recordings: list[Recording],
    servo_gain: float,
    servo_pole: float,
    natural_frequency: float,
    damping_ratio: float,
    *,
    fit_pendulum_damping: bool = False,
    max_delay: float = DEFAULT_MAX_DELAY,
    delay_step: float | None = None,
    pendulum_source: str = "",
) -> PlantIdentification:
    """Estimate ``K`` by regression on all full-plant steps (report §2.4.1).

    For each step, the model with ``K = 1`` is simulated exactly
    (:func:`~pendulab.delay.delayed_step_response`, equivalent to ZOH
    discretization for the sampled step) for dead times on a grid; the dead
    time whose best per-step gain leaves the smallest residual is kept.
    ``K`` is then the least-squares gain over all steps at once,
    ``K = sum <y, y1> / sum <y1, y1>``.

    Parameters
    ----------
    recordings : list of Recording
        Full-plant steps (columns ``t, u, theta``).
    servo_gain, servo_pole : float
        ``gamma`` (1/s^2) and ``p`` (rad/s) of the critically damped servo.
    natural_frequency, damping_ratio : float
        The pendulum (rad/s, dimensionless).
    fit_pendulum_damping : bool
        Also re-estimate the pendulum's damping ratio from the step
        recordings. ``K`` trades off against the damping; when the damping
        depends on the amplitude (chapter 1), the free response's damping is
        not the one that applies to the steps.
    max_delay : float
        Largest dead time searched (s).
    delay_step : float, optional
        Spacing of the dead-time grid (s); default a quarter sample.
    pendulum_source : str
        Which pendulum model this is, in words (kept in the result).

    Returns
    -------
    PlantIdentification
        The common ``K`` (dimensionless), the servo and pendulum used (with
        the refitted damping ratio if asked) and the per-step fits.

    Raises
    ------
    ValueError
        If ``recordings`` is empty.
    """
    if not recordings:
        raise ValueError("identify_plant needs at least one recording")

    def unit_model(zeta):
        return ct.ss(full_plant_tf(1.0, servo_gain, servo_pole, natural_frequency, zeta))

    fits = _best_delays(recordings, unit_model(damping_ratio), max_delay, delay_step)
    if fit_pendulum_damping:

        def cost(log_zeta):
            system = unit_model(np.exp(log_zeta))
            trial = [
                replace(
                    f,
                    unit_response=delayed_step_response(
                        system, f.t, f.step.time, f.step.amplitude, f.delay
                    ),
                )
                for f in fits
            ]
            gain = _common_gain(trial)
            return sum(float(np.sum((f.measured - gain * f.unit_response) ** 2)) for f in trial)

        centre = np.log(damping_ratio)
        solution = minimize_scalar(
            cost,
            bounds=(centre - np.log(5.0), centre + np.log(5.0)),
            method="bounded",
            options={"xatol": 1e-4},
        )
        damping_ratio = float(np.exp(solution.x))
        fits = _best_delays(recordings, unit_model(damping_ratio), max_delay, delay_step)
    return PlantIdentification(
        plant_gain=_common_gain(fits),
        servo_gain=servo_gain,
        servo_pole=servo_pole,
        natural_frequency=natural_frequency,
        damping_ratio=damping_ratio,
        steps=fits,
        pendulum_source=pendulum_source,
    )


def zeros_at_origin(system, atol: float = 1e-6) -> int:
    """How many zeros a SISO system has at ``s = 0`` (numerator coefficients that vanish).

    Counts the trailing numerator coefficients of the transfer function that
    are zero relative to its largest one; a state-space model is converted
    first.

    Parameters
    ----------
    system : control.TransferFunction or control.StateSpace
        A single-input single-output system.
    atol : float
        Relative size below which a coefficient counts as zero.

    Returns
    -------
    int
        The multiplicity of the zero at the origin (0 if there is none).
    """
    numerator = np.atleast_1d(np.asarray(ct.tf(system).num[0][0], dtype=float))
    scale = float(np.max(np.abs(numerator))) if numerator.size else 0.0
    if scale == 0:
        return 0
    count = 0
    for value in numerator[::-1]:
        if abs(value) > atol * scale:
            break
        count += 1
    return count


def step_final_value(system, amplitude: float) -> float:
    """Where a stable system's output ends after a step: ``amplitude`` times the DC gain.

    Parameters
    ----------
    system : control.TransferFunction or control.StateSpace
        A stable single-input single-output system (e.g. rad of pendulum
        angle per rad of command).
    amplitude : float
        The step (input units, e.g. rad).

    Returns
    -------
    float
        The final output (output units, e.g. rad).

    Raises
    ------
    ValueError
        If the system has a pole with a non-negative real part.
    """
    poles = np.atleast_1d(ct.poles(system))
    if np.any(poles.real >= 0):
        raise ValueError("the system is not stable: its step response has no final value")
    return float(amplitude) * float(np.real(ct.dcgain(system)))


def step_oscillation_amplitude(system, amplitude: float, frequency: float) -> float:
    """Initial amplitude of the oscillation a step leaves at the resonance nearest ``frequency``.

    A stable system's step response is a sum of modes; the mode of the
    complex pole pair ``p, p*`` is ``2 |r| e^{Re(p) t} cos(Im(p) t + arg r)``,
    with ``r`` the residue of ``amplitude G(s)/s`` at ``p``. This returns
    ``2 |r|``: how large that oscillation starts, before it decays. Unlike the
    resonant peak ``|G(j omega_n)|``, it hardly depends on a lightly damped
    pair's damping.

    Parameters
    ----------
    system : control.TransferFunction or control.StateSpace
        A single-input single-output system with distinct poles.
    amplitude : float
        The step (input units, e.g. rad).
    frequency : float
        Approximate frequency of the resonance (rad/s); the pole of positive
        imaginary part nearest to ``j frequency`` is used.

    Returns
    -------
    float
        ``2 |r|`` (output units, e.g. rad).
    """
    tf = ct.tf(system)
    numerator = np.asarray(tf.num[0][0], dtype=float)
    denominator = np.asarray(tf.den[0][0], dtype=float)
    poles = np.roots(denominator)
    upper = poles[poles.imag > 0]
    if upper.size == 0:
        raise ValueError("the system has no complex pole pair")
    pole = upper[np.argmin(np.abs(upper - 1j * frequency))]
    # Residue of amplitude N(s) / (s D(s)) at a simple pole of D: N(p) / (p D'(p)).
    residue = (
        amplitude
        * np.polyval(numerator, pole)
        / (pole * np.polyval(np.polyder(denominator), pole))
    )
    return float(2.0 * abs(residue))


def dead_time_errors(plant: PlantIdentification, true_delays: dict[str, float]) -> pd.DataFrame:
    """Each plant step's fitted dead time against a known one (synthetic data).

    Parameters
    ----------
    plant : PlantIdentification
        The plant fit.
    true_delays : dict
        ``recording stem -> dead time`` (s), e.g. from
        :data:`pendulab.servo_pendulum.experiments.REFERENCE_EXPERIMENTS`.

    Returns
    -------
    pandas.DataFrame
        One row per step: ``recording``, ``u`` (rad), ``fitted`` and ``true``
        dead time (s) and ``error`` (s, fitted minus true).

    Raises
    ------
    KeyError
        If a step's recording has no known dead time.
    """
    rows = []
    for s in plant.steps:
        stem = Path(s.source).stem
        if stem not in true_delays:
            raise KeyError(f"{stem}: no known dead time")
        true = float(true_delays[stem])
        rows.append(
            {
                "recording": stem,
                "u": s.step.amplitude,
                "fitted": s.delay,
                "true": true,
                "error": s.delay - true,
            }
        )
    return pd.DataFrame.from_records(rows)
