"""Shared builders for the pendulab unit tests, imported as a module (``import helpers``).

``tests/`` has no ``__init__.py``: pytest (``prepend`` import mode) puts the
folder of ``tests/conftest.py`` on ``sys.path``, so ``import helpers`` works
from every test file, in any sub-folder, with or without pytest-xdist. Test
files therefore need unique base names across the sub-folders.

Everything random is seeded. Synthetic recordings come from
:mod:`pendulab.servo_pendulum.experiments` with *idealized* sensors (white
noise only, no complementary filter, no quantization) unless a test asks for
realistic ones, so the truth behind every recording is known exactly.
"""

from __future__ import annotations

import re

import numpy as np

from pendulab.data import Recording
from pendulab.sensors import Imu, Potentiometer
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.truth import PendulumTruth, ServoTruth, TruthModel

#: The noise level asked for by the identification requirements: 0.1 degree.
NOISE_SD = float(np.deg2rad(0.1))


def one_line(message: str) -> bool:
    """True if ``message`` is a single non-empty line."""
    return bool(message) and "\n" not in message and "\r" not in message


def mentions_line(message: str, number: int) -> bool:
    """True if ``message`` says ``line <number>`` (not ``line <number>0``...)."""
    return re.search(rf"\bline {number}\b", message) is not None


def csv_text(columns: dict[str, list], header: str | None = None) -> str:
    """A small CSV table as text: a header line then one line per row."""
    names = list(columns)
    rows = zip(*columns.values(), strict=False)
    lines = [header if header is not None else ",".join(names)]
    lines += [",".join(str(v) for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def white_noise_imu(noise: float = NOISE_SD) -> Imu:
    """An idealized angle sensor: the true angle plus white noise of s.d. ``noise`` (rad)."""
    return Imu(white_noise=noise, complementary_filter=False)


def pendulum_truth(
    natural_frequency, damping_ratio, sample_time, noise=NOISE_SD, seed=0, quadratic_drag=0.0
) -> TruthModel:
    """A truth model with the given pendulum and an idealized white-noise IMU."""
    return TruthModel(
        pendulum=PendulumTruth(natural_frequency, damping_ratio, quadratic_drag=quadratic_drag),
        imu=white_noise_imu(noise),
        sample_time=sample_time,
        seed=seed,
    )


def to_recording(frame, source: str, kind: str) -> Recording:
    """A synthesized frame as a validated :class:`~pendulab.data.Recording`."""
    return Recording.from_arrays(
        source, kind=kind, **{c: frame[c].to_numpy() for c in frame.columns}
    )


def pendulum_recording(
    natural_frequency,
    damping_ratio,
    sample_time,
    *,
    angle=0.2,
    duration=20.0,
    noise=NOISE_SD,
    seed=0,
    quadratic_drag=0.0,
) -> Recording:
    """A free response of a known pendulum, measured by an ideal sensor plus white noise."""
    truth = pendulum_truth(
        natural_frequency, damping_ratio, sample_time, noise, seed, quadratic_drag
    )
    frame = simulate_experiment(
        truth, Experiment("free", "pendulum", duration, initial_angle=angle)
    )
    return to_recording(frame, f"free-{natural_frequency}-{seed}", "pendulum")


def servo_truth(pole, dc_gain, sample_time, noise=NOISE_SD, seed=0) -> TruthModel:
    """A truth model with a symmetric critically damped servo and a noisy, unquantized
    potentiometer."""
    return TruthModel(
        servo=ServoTruth(pole_ccw=pole, pole_cw=pole, dc_gain_ccw=dc_gain, dc_gain_cw=dc_gain),
        potentiometer=Potentiometer(noise=noise, resolution=0.0),
        sample_time=sample_time,
        seed=seed,
    )


def servo_recording(
    pole, dc_gain, delay, sample_time, command, *, noise=NOISE_SD, seed=0, duration=3.0
) -> Recording:
    """A servo step of a known critically damped servo with dead time ``delay``."""
    truth = servo_truth(pole, dc_gain, sample_time, noise, seed)
    frame = simulate_experiment(
        truth, Experiment("servo", "servo", duration, command=command, delay=delay)
    )
    return to_recording(frame, f"servo-{command:+.3f}-{seed}", "servo")


def plant_recordings(truth: TruthModel, steps, *, seed=0, duration=8.0, folder="") -> list:
    """Full-plant steps ``[(command, delay), ...]`` synthesized on ``truth``, seed ``seed + i``."""
    recordings = []
    for i, (command, delay) in enumerate(steps):
        experiment = Experiment(f"plant{i}", "plant", duration, command=command, delay=delay)
        frame = simulate_experiment(truth, experiment, seed=seed + i)
        recordings.append(to_recording(frame, f"{folder}plant{i}", "plant"))
    return recordings
