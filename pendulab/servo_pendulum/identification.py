"""Identification of the servo-pendulum rig: pendulum, servo, and the gain ``K`` of the full plant (report §2.2–2.4).

Each ``identify_*`` function takes validated
:class:`~pendulab.data.Recording` objects and returns a result object
holding python-control models and the fitted numbers, built on the generic
estimators of :mod:`pendulab.identification`. :func:`identify_rig` runs the
whole chain of chapters 1–3 on a folder of recordings.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import control as ct
import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from ..data import (
    Recording,
    StepEvent,
    find_step,
    load_recording,
    require_oscillation,
    require_samples,
)
from ..delay import delayed_step_response
from ..identification.autoregressive import (
    ar2_least_squares,
    ar_discrete_poles,
    discrete_to_continuous_poles,
)
from ..identification.damped_sinusoid import DampedSinusoidFit, fit_damped_sinusoid
from ..identification.step_response import (
    CriticallyDampedFit,
    SettlingTimeFit,
    TwoPoleFit,
    fit_critically_damped_step,
    fit_settling_time_rule,
    fit_two_pole_step,
    step_signals,
)
from ..metrics import percent_error
from ..second_order import natural_frequency_and_damping
from .models import critically_damped_servo_tf, full_plant_ss, full_plant_tf, pendulum_tf

__all__ = [
    "MIN_FREE_RESPONSE_SAMPLES",
    "PendulumIdentification",
    "identify_pendulum",
    "ServoStep",
    "ServoIdentification",
    "identify_servo",
    "PlantStepFit",
    "PlantIdentification",
    "identify_plant",
    "RigFiles",
    "find_rig_files",
    "RigIdentification",
    "identify_rig",
]

#: Minimum samples for a free-response fit (two periods of a 1 Hz pendulum at 100 Hz).
MIN_FREE_RESPONSE_SAMPLES = 200


def _pairs(values) -> list[list[float]]:
    return [[float(np.real(v)), float(np.imag(v))] for v in values]


def _format_complex(p: complex) -> str:
    return f"{p.real:.3f} {'+' if p.imag >= 0 else '-'} {abs(p.imag):.3f}j"


# --------------------------------------------------------------------------- pendulum
@dataclass(frozen=True)
class PendulumIdentification:
    """Result of :func:`identify_pendulum`.

    Attributes
    ----------
    source : str
        The recording's file.
    sample_time : float
        Ts (s).
    ar_coefficients : numpy.ndarray
        ``[-a, -b]`` from the report's AR(2) least squares.
    ar_discrete_poles, ar_continuous_poles : numpy.ndarray
        Roots of ``z^2 + a z + b`` and their images ``ln(z)/Ts`` (rad/s).
    fit : DampedSinusoidFit
        The unbiased estimate; ``natural_frequency`` and ``damping_ratio``
        come from it.
    """

    source: str
    sample_time: float
    ar_coefficients: np.ndarray
    ar_discrete_poles: np.ndarray
    ar_continuous_poles: np.ndarray
    fit: DampedSinusoidFit

    @property
    def natural_frequency(self) -> float:
        """``omega_n`` (rad/s) from the damped-sinusoid fit."""
        return self.fit.natural_frequency

    @property
    def damping_ratio(self) -> float:
        """``zeta`` from the damped-sinusoid fit."""
        return self.fit.damping_ratio

    @property
    def continuous_poles(self) -> np.ndarray:
        """Continuous poles from the damped-sinusoid fit (rad/s)."""
        return self.fit.poles

    @property
    def ar_natural_frequency_and_damping(self) -> tuple[float, float]:
        """``(omega_n, zeta)`` of the AR(2) poles, as the report builds its model."""
        return natural_frequency_and_damping(self.ar_continuous_poles)

    @property
    def ar_denominator(self) -> tuple[float, float]:
        """``(a1, a0)`` of ``s^2 + a1 s + a0`` from the AR(2) poles, as the report writes its model."""
        p = self.ar_continuous_poles
        return float(-np.sum(p).real), float(np.prod(p).real)

    @property
    def model(self) -> ct.TransferFunction:
        """``1 / (s^2 + a1 s + a0)`` from the damped-sinusoid fit."""
        return pendulum_tf(self.natural_frequency, self.damping_ratio)

    @property
    def ar_model(self) -> ct.TransferFunction:
        """``1 / (s^2 + a1 s + a0)`` from the AR(2) poles."""
        return pendulum_tf(*self.ar_natural_frequency_and_damping)

    def to_dict(self) -> dict:
        """Plain numbers for JSON output."""
        return {
            "source": self.source,
            "sample_time": self.sample_time,
            "continuous_poles": _pairs(self.continuous_poles),
            "natural_frequency": self.natural_frequency,
            "natural_frequency_std": self.fit.natural_frequency_std,
            "damping_ratio": self.damping_ratio,
            "damping_ratio_std": self.fit.damping_ratio_std,
            "estimator": "damped-sinusoid nonlinear least squares",
            "ar_coefficients": [float(c) for c in self.ar_coefficients],
            "ar_discrete_poles": _pairs(self.ar_discrete_poles),
            "ar_continuous_poles": _pairs(self.ar_continuous_poles),
        }


def identify_pendulum(recording: Recording) -> PendulumIdentification:
    """Identify the pendulum from a free response (report §2.2.1).

    Parameters
    ----------
    recording : Recording
        A free response (columns ``t, theta``).

    Returns
    -------
    PendulumIdentification

    Raises
    ------
    TooFewSamplesError, NoOscillationError
        If the recording is too short or does not oscillate.
    """
    require_samples(recording, MIN_FREE_RESPONSE_SAMPLES, "pendulum identification")
    require_oscillation(recording, "theta")
    theta = recording["theta"]
    coefficients = ar2_least_squares(theta)
    z = ar_discrete_poles(coefficients)
    return PendulumIdentification(
        source=recording.source,
        sample_time=recording.sample_time,
        ar_coefficients=coefficients,
        ar_discrete_poles=z,
        ar_continuous_poles=discrete_to_continuous_poles(z, recording.sample_time),
        fit=fit_damped_sinusoid(recording.t, theta),
    )


# --------------------------------------------------------------------------- servo
@dataclass(frozen=True)
class ServoStep:
    """Everything fitted on one servo step recording.

    Attributes
    ----------
    source : str
        The recording's file.
    step : StepEvent
        The command step.
    free : TwoPoleFit
        The free two-pole fit without dead time (the report's ``tfest``).
    critical : CriticallyDampedFit
        The critically damped fit with dead time.
    settling : SettlingTimeFit
        The report's settling-time rule.
    """

    source: str
    step: StepEvent
    free: TwoPoleFit
    critical: CriticallyDampedFit
    settling: SettlingTimeFit

    def to_dict(self) -> dict:
        """Plain numbers for JSON output."""
        return {
            "source": self.source,
            "step_time": self.step.time,
            "step_amplitude": self.step.amplitude,
            "free": self.free.to_dict(),
            "critical": self.critical.to_dict(),
            "settling_rule": self.settling.to_dict(),
        }


@dataclass(frozen=True)
class ServoIdentification:
    """Per-step fits and their averages, as the report averages them (§2.3.1).

    Attributes
    ----------
    steps : list of ServoStep
        One entry per recording.
    """

    steps: list[ServoStep] = field(default_factory=list)

    @property
    def pole(self) -> float:
        """Average critically damped pole (rad/s)."""
        return float(np.mean([s.critical.pole for s in self.steps]))

    @property
    def gain(self) -> float:
        """Average ``gamma`` (1/s^2)."""
        return float(np.mean([s.critical.gain for s in self.steps]))

    @property
    def dc_gain(self) -> float:
        """DC gain of the averaged model, ``gamma / p^2``."""
        return self.gain / self.pole**2

    @property
    def delay(self) -> float:
        """Worst (largest) dead time over the steps (s)."""
        return float(max(s.critical.delay for s in self.steps))

    @property
    def model(self) -> ct.TransferFunction:
        """The averaged critically damped model ``gamma / (s - p)^2``."""
        return critically_damped_servo_tf(self.gain, self.pole)

    @property
    def settling_time(self) -> float:
        """Average 2 % settling time, measured from the step (s)."""
        return float(np.mean([s.settling.settling_time for s in self.steps]))

    def table(self) -> pd.DataFrame:
        """One row per step: command, the three fits, and the dead time.

        Returns
        -------
        pandas.DataFrame
        """
        rows = []
        for s in self.steps:
            rows.append(
                {
                    "recording": Path(s.source).stem,
                    "u (rad)": round(s.step.amplitude, 4),
                    "free poles (rad/s)": _format_complex(s.free.poles[0]),
                    "free overshoot (%)": round(s.free.overshoot, 2),
                    "t_s (s)": round(s.settling.settling_time, 3),
                    "-4/t_s (rad/s)": round(s.settling.pole, 3),
                    "critical p (rad/s)": round(s.critical.pole, 3),
                    "gamma": round(s.critical.gain, 2),
                    "DC gain": round(s.critical.dc_gain, 4),
                    "dead time (s)": round(s.critical.delay, 4),
                }
            )
        return pd.DataFrame.from_records(rows)

    def to_dict(self) -> dict:
        """Plain numbers for JSON output."""
        free = [s.free for s in self.steps]
        return {
            "critical": {"pole": self.pole, "gain": self.gain, "dc_gain": self.dc_gain},
            "free": {
                "poles": [_pairs(f.poles) for f in free],
                "overshoot_percent": [f.overshoot for f in free],
            },
            "delay": self.delay,
            "settling_rule": {
                "settling_time": self.settling_time,
                "pole": float(np.mean([s.settling.pole for s in self.steps])),
                "pole_exact": float(np.mean([s.settling.pole_exact for s in self.steps])),
            },
            "per_step": [s.to_dict() for s in self.steps],
        }


def identify_servo(recordings: list[Recording]) -> ServoIdentification:
    """Fit every servo step and average, as the report does (§2.3.1).

    Parameters
    ----------
    recordings : list of Recording
        Servo steps (columns ``t, u, phi``).

    Returns
    -------
    ServoIdentification
    """
    if not recordings:
        raise ValueError("identify_servo needs at least one recording")
    steps = []
    for recording in recordings:
        steps.append(
            ServoStep(
                source=recording.source,
                step=find_step(recording, "u"),
                free=fit_two_pole_step(recording, "phi"),
                critical=fit_critically_damped_step(recording, "phi"),
                settling=fit_settling_time_rule(recording, "phi"),
            )
        )
    return ServoIdentification(steps=steps)


# --------------------------------------------------------------------------- full plant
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
        This step's own least-squares ``K``.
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
            ``K``.

        Returns
        -------
        numpy.ndarray
        """
        return plant_gain * self.unit_response

    def to_dict(self) -> dict:
        """Plain numbers for JSON output."""
        return {"source": self.source, "delay": self.delay, "gain": self.gain}


@dataclass(frozen=True)
class PlantIdentification:
    """Result of :func:`identify_plant`: the gain ``K`` and the models built from it.

    Attributes
    ----------
    plant_gain : float
        ``K``.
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
        """Plain numbers for JSON output."""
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


# --------------------------------------------------------------------------- the whole rig
@dataclass(frozen=True)
class RigFiles:
    """The recordings of one rig, found in a folder and classified by kind.

    Attributes
    ----------
    pendulum : pathlib.Path
        The free response.
    servo : list of pathlib.Path
        Servo steps.
    plant : list of pathlib.Path
        Full-plant steps.
    """

    pendulum: Path
    servo: list[Path]
    plant: list[Path]


def find_rig_files(folder: str | Path) -> RigFiles:
    """Find and classify the recordings in a folder laid out like ``data/``.

    Expects ``pendulum_free_response.csv``, ``servo_step_*.csv`` and
    ``plant_step_*.csv``.

    Parameters
    ----------
    folder : str or pathlib.Path
        The folder.

    Returns
    -------
    RigFiles

    Raises
    ------
    MissingFileError
        If the folder does not exist or a kind of recording is missing.
    """
    from ..data import MissingFileError

    folder = Path(folder)
    if not folder.is_dir():
        raise MissingFileError(f"{folder}: not a folder")
    pendulum = folder / "pendulum_free_response.csv"
    servo_files = sorted(folder.glob("servo_step_*.csv"))
    plant_files = sorted(folder.glob("plant_step_*.csv"))
    if not pendulum.exists():
        raise MissingFileError(f"{folder}: no pendulum_free_response.csv")
    for pattern, files in (("servo_step_*.csv", servo_files), ("plant_step_*.csv", plant_files)):
        if not files:
            raise MissingFileError(f"{folder}: no files matching {pattern}")
    return RigFiles(pendulum, servo_files, plant_files)


@dataclass(frozen=True)
class RigIdentification:
    """The whole identification chain of chapters 1–3 on one folder of recordings.

    Attributes
    ----------
    pendulum : PendulumIdentification
        Chapter 1.
    servo : ServoIdentification
        Chapter 2.
    plant : PlantIdentification
        Chapter 3.
    """

    pendulum: PendulumIdentification
    servo: ServoIdentification
    plant: PlantIdentification

    def to_dict(self) -> dict:
        """Plain numbers for JSON output."""
        return {
            "pendulum": self.pendulum.to_dict(),
            "servo": self.servo.to_dict(),
            "plant": self.plant.to_dict(),
        }


def identify_rig(folder: str | Path, fit_pendulum_damping: bool = True) -> RigIdentification:
    """Identify pendulum, servo and full plant from a folder laid out like ``data/``.

    The plant uses the damped-sinusoid pendulum and, by default, refits its
    damping on the steps (chapter 3).

    Parameters
    ----------
    folder : str or pathlib.Path
        See :func:`find_rig_files`.
    fit_pendulum_damping : bool
        Passed to :func:`identify_plant`.

    Returns
    -------
    RigIdentification
    """
    files = find_rig_files(folder)
    pendulum = identify_pendulum(load_recording(files.pendulum, "pendulum"))
    servo = identify_servo([load_recording(p, "servo") for p in files.servo])
    plant = identify_plant(
        [load_recording(p, "plant") for p in files.plant],
        servo.gain,
        servo.pole,
        pendulum.natural_frequency,
        pendulum.damping_ratio,
        fit_pendulum_damping=fit_pendulum_damping,
        pendulum_source="damped-sinusoid fit"
        + (", damping refitted on the steps" if fit_pendulum_damping else ""),
    )
    return RigIdentification(pendulum, servo, plant)
