"""Shared helpers for the pendulab unit tests.

Everything random is seeded. Synthetic recordings come from
:mod:`pendulab.synthesis` with *idealized* sensors (white noise only, no
complementary filter, no quantization), so the truth behind every
recording is known exactly.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from pendulab.synthesis import (
    Experiment,
    ImuTruth,
    PendulumTruth,
    PotentiometerTruth,
    ServoTruth,
    TruthModel,
    simulate_experiment,
)

from pendulab.data import Recording

#: The noise level asked for by the identification requirements: 0.1 degree.
NOISE_SD = float(np.deg2rad(0.1))


def one_line(message: str) -> bool:
    """True if ``message`` is a single non-empty line."""
    return bool(message) and "\n" not in message and "\r" not in message


def mentions_line(message: str, number: int) -> bool:
    """True if ``message`` says ``line <number>`` (not ``line <number>0``...)."""
    return re.search(rf"\bline {number}\b", message) is not None


@pytest.fixture
def make_csv(tmp_path):
    """Write ``text`` to ``tmp_path/name`` exactly as given (bytes via UTF-8) and return the path."""

    def _make(name: str, text: str) -> Path:
        path = tmp_path / name
        path.write_bytes(text.encode("utf-8"))
        return path

    return _make


def csv_text(columns: dict[str, list], header: str | None = None) -> str:
    """A small CSV table as text: a header line then one line per row."""
    names = list(columns)
    rows = zip(*columns.values(), strict=False)
    lines = [header if header is not None else ",".join(names)]
    lines += [",".join(str(v) for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def pendulum_truth(
    natural_frequency, damping_ratio, sample_time, noise=NOISE_SD, seed=0, quadratic_drag=0.0
) -> TruthModel:
    return TruthModel(
        pendulum=PendulumTruth(natural_frequency, damping_ratio, quadratic_drag=quadratic_drag),
        imu=ImuTruth(white_noise=noise, complementary_filter=False),
        sample_time=sample_time,
        seed=seed,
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
    return Recording.from_arrays(
        f"free-{natural_frequency}-{seed}", kind="pendulum", t=frame["t"], theta=frame["theta"]
    )


def servo_truth(pole, dc_gain, sample_time, noise=NOISE_SD, seed=0) -> TruthModel:
    return TruthModel(
        servo=ServoTruth(pole_ccw=pole, pole_cw=pole, dc_gain_ccw=dc_gain, dc_gain_cw=dc_gain),
        potentiometer=PotentiometerTruth(noise=noise, resolution=0.0),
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
    return Recording.from_arrays(
        f"servo-{command:+.3f}-{seed}", kind="servo", t=frame["t"], u=frame["u"], phi=frame["phi"]
    )
