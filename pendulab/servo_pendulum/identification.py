"""Identification of the servo-pendulum rig: pendulum, servo and plant gain (report §2.2–2.4).

The plant gain is the gain ``K`` of the full plant.

Each ``identify_*`` function takes validated
:class:`~pendulab.data.Recording` objects and returns a result object
holding python-control models and the fitted numbers, built on the generic
estimators of :mod:`pendulab.identification`. :func:`identify_rig` runs the
whole chain of chapters 1–3 on a folder of recordings.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import control as ct
import numpy as np
import pandas as pd

from ..data import (
    Recording,
    StepEvent,
    find_step,
    load_recording,
    require_oscillation,
    require_samples,
)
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
    rule_pole_after_dead_time,
)
from ..second_order import CRITICAL_SETTLING_CONSTANT, natural_frequency_and_damping
from .models import critically_damped_servo_tf, pendulum_tf
from .plant_gain import PlantIdentification, PlantStepFit, identify_plant

__all__ = [
    "MIN_FREE_RESPONSE_SAMPLES",
    "PendulumIdentification",
    "identify_pendulum",
    "ServoStep",
    "ServoIdentification",
    "identify_servo",
    "settling_time_hypothesis",
    "PlantStepFit",
    "PlantIdentification",
    "identify_plant",
    "PENDULUM_MODELS",
    "identify_plant_from_parts",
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
        """``(a1, a0)`` of ``s^2 + a1 s + a0`` from the AR(2) poles, as the report writes it."""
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
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``source``, ``sample_time`` (s), ``continuous_poles`` (rad/s, as
            ``[real, imag]`` pairs), ``natural_frequency`` and its standard
            deviation (rad/s), ``damping_ratio`` and its standard deviation
            (dimensionless), the ``estimator`` in words, and the AR(2)
            ``ar_coefficients`` (dimensionless), ``ar_discrete_poles``
            (dimensionless) and ``ar_continuous_poles`` (rad/s).
        """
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
        The report's AR(2) coefficients, discrete poles and continuous poles
        (rad/s) beside the damped-sinusoid fit of ``omega_n`` (rad/s) and
        ``zeta`` (dimensionless).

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
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``source``, ``step_time`` (s), ``step_amplitude`` (rad), and the
            ``free``, ``critical`` and ``settling_rule`` fits, each as its own
            ``to_dict`` gives it.
        """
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
            Columns: recording, u (rad), free poles (rad/s), free overshoot
            (%), t_s (s), -4/t_s (rad/s), critical p (rad/s), gamma (1/s^2),
            DC gain (dimensionless) and dead time (s).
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
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``critical``: the averaged ``pole`` (rad/s), ``gain`` (1/s^2) and
            ``dc_gain`` (dimensionless); ``free``: per-step ``poles`` (rad/s,
            as ``[real, imag]`` pairs) and ``overshoot_percent`` (%);
            ``delay``: the worst dead time (s); ``settling_rule``: the average
            ``settling_time`` (s), ``pole`` and ``pole_exact`` (rad/s); and
            ``per_step``: :meth:`ServoStep.to_dict` of each step.
        """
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
        The three fits of every step, and their averages: pole (rad/s),
        ``gamma`` (1/s^2), worst dead time (s) and settling time (s).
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


def settling_time_hypothesis(
    servo: ServoIdentification, rule_constant: float = 4.0
) -> pd.DataFrame:
    """Test, step by step, how the report may have read its settling time (chapter 2).

    The hypothesis: the report's ``t_s`` was read from the start of the
    recording, and its pole is ``-4 / (t_s - t_step - tau)``. On each step this
    takes the 2 % settling time counted from ``t = 0``, subtracts the step time
    and that step's fitted dead time, and applies the rule with the report's
    constant and with the exact constant of a double pole.

    Parameters
    ----------
    servo : ServoIdentification
        The fitted servo steps.
    rule_constant : float
        The rule's constant (the report's 4).

    Returns
    -------
    pandas.DataFrame
        One row per step. Columns: ``recording``, ``u`` (rad),
        ``settling_from_start`` (s, counted from ``t = 0``), ``step_time`` (s),
        ``delay`` (s, the critically damped fit's), ``net_settling`` (s, after
        the step and the dead time), ``rule_pole`` (rad/s, with
        ``rule_constant``), ``exact_pole`` (rad/s, with the double pole's
        5.834) and ``fitted_pole`` (rad/s, the critically damped fit's).
    """
    rows = []
    for s in servo.steps:
        start = s.step.time + s.settling.settling_time
        delay = s.critical.delay
        rows.append(
            {
                "recording": Path(s.source).stem,
                "u": s.step.amplitude,
                "settling_from_start": start,
                "step_time": s.step.time,
                "delay": delay,
                "net_settling": start - s.step.time - delay,
                "rule_pole": rule_pole_after_dead_time(start, s.step.time, delay, rule_constant),
                "exact_pole": rule_pole_after_dead_time(
                    start, s.step.time, delay, CRITICAL_SETTLING_CONSTANT
                ),
                "fitted_pole": s.critical.pole,
            }
        )
    return pd.DataFrame.from_records(rows)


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
        The paths of the free response, the servo steps and the full-plant
        steps, each list sorted by name.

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
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``pendulum``, ``servo`` and ``plant``, each as its own
            ``to_dict`` gives it.
        """
        return {
            "pendulum": self.pendulum.to_dict(),
            "servo": self.servo.to_dict(),
            "plant": self.plant.to_dict(),
        }


#: How the plant fit may model the pendulum, by name (the command line's ``--pendulum-model``).
PENDULUM_MODELS = {
    "refit": "damped-sinusoid fit, damping refitted on the steps",
    "free-response": "damped-sinusoid fit",
    "ar": "AR(2)",
}


def identify_plant_from_parts(
    pendulum: PendulumIdentification,
    servo: ServoIdentification,
    recordings: list[Recording],
    pendulum_model: str = "refit",
) -> PlantIdentification:
    """The gain ``K`` from identified parts, with a choice of pendulum model (chapter 3).

    Parameters
    ----------
    pendulum : PendulumIdentification
        The pendulum (chapter 1).
    servo : ServoIdentification
        The servo (chapter 2).
    recordings : list of Recording
        Full-plant steps (columns ``t, u, theta``).
    pendulum_model : {"refit", "free-response", "ar"}
        ``"refit"`` (the book's choice): the damped-sinusoid pendulum with its
        damping refitted on the steps; ``"free-response"``: the damped-sinusoid
        pendulum as it is; ``"ar"``: the report's AR(2) poles.

    Returns
    -------
    PlantIdentification
    """
    if pendulum_model not in PENDULUM_MODELS:
        raise ValueError(
            f"unknown pendulum model {pendulum_model!r}; "
            f"expected one of {', '.join(PENDULUM_MODELS)}"
        )
    if pendulum_model == "ar":
        natural_frequency, damping_ratio = pendulum.ar_natural_frequency_and_damping
    else:
        natural_frequency, damping_ratio = pendulum.natural_frequency, pendulum.damping_ratio
    return identify_plant(
        recordings,
        servo.gain,
        servo.pole,
        natural_frequency,
        damping_ratio,
        fit_pendulum_damping=pendulum_model == "refit",
        pendulum_source=PENDULUM_MODELS[pendulum_model],
    )


def identify_rig(folder: str | Path, pendulum_model: str = "refit") -> RigIdentification:
    """Identify pendulum, servo and full plant from a folder laid out like ``data/``.

    Parameters
    ----------
    folder : str or pathlib.Path
        See :func:`find_rig_files`.
    pendulum_model : {"refit", "free-response", "ar"}
        The pendulum model of the plant fit (:func:`identify_plant_from_parts`);
        by default the book's, the damped-sinusoid pendulum with its damping
        refitted on the steps (chapter 3).

    Returns
    -------
    RigIdentification
    """
    files = find_rig_files(folder)
    pendulum = identify_pendulum(load_recording(files.pendulum, "pendulum"))
    servo = identify_servo([load_recording(p, "servo") for p in files.servo])
    recordings = [load_recording(p, "plant") for p in files.plant]
    plant = identify_plant_from_parts(pendulum, servo, recordings, pendulum_model)
    return RigIdentification(pendulum, servo, plant)
