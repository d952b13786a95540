"""A second, synthetic rig for the book's exercises: the recordings in ``data/exercises/``.

The "your own rig" exercises of chapters 1 to 5 ask for recordings of the
reader's rig. Without one, these files stand in for it: they are synthesized
by the same machinery as ``data/``
(:func:`~pendulab.servo_pendulum.experiments.synthesize`) from another
documented truth, :data:`EXERCISE_TRUTH` ("rig B"), which differs from the
book's :data:`~pendulab.servo_pendulum.truth.REFERENCE_TRUTH` in every part:

* a **longer, less damped pendulum**: ``omega_n`` = 5.6 rad/s (an equivalent
  length ``g / omega_n^2`` of 0.31 m against 0.16 m), viscous ``zeta`` =
  0.006 and drag ``c`` = 0.08 /rad;
* a **noisier angle signal**: the IMU's complementary filter trusts its
  accelerometer more (``a`` = 0.95 against 0.98) and the accelerometer is
  noisier (0.01 rad against 0.004 rad), which leaves about 0.09° of noise on
  the angle (chapter 1: enough to bias the report's AR(2) least squares);
* a **slower servo with a longer dead time and a DC gain below one**: double
  pole at -11.5 rad/s (counter-clockwise moves) and -10.8 rad/s (clockwise),
  DC gain 0.97 and 0.95, dead times from 0.070 to 0.110 s;
* a **weaker coupling**, ``K`` = -0.6 (an arm radius of 0.19 m for that
  pendulum);
* a **closed-loop tap under another gain**: P control with ``k_p`` = -0.6
  (backward difference), dead time 0.092 s, a tap of 0.6 rad/s.

One more recording, ``pendulum_large_swing.csv``, has rig B's pendulum on an
encoder bench (:data:`EXERCISE_BENCH_TRUTH`) for chapter 1's large-swing
exercise: its bearing adds dry friction ``mu`` = 0.2 rad/s², a 0.09° encoder
(zero 0.03 rad off the rest) reads it at 1 kHz, and the 5 s recording starts
0.52 s after a release from 140°, mid-swing.

The files are laid out like ``data/`` (same names and columns), so
``python -m pendulab identify rig data/exercises`` runs the whole
identification chain on them. ``data/README.md`` lists each file, its truth
and the exercise that uses it.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from ..controllers import PID
from ..sensors import Encoder, Imu
from .experiments import (
    Experiment,
    LoopExperiment,
    synthesize,
    write_reference_data,
)
from .models import COMMAND_LIMIT
from .truth import PendulumTruth, ServoTruth, TruthModel

__all__ = [
    "EXERCISE_TRUTH",
    "EXERCISE_EXPERIMENTS",
    "EXERCISE_BENCH_TRUTH",
    "EXERCISE_BENCH_EXPERIMENTS",
    "exercise_files",
    "exercise_dead_times",
    "exercise_recordings",
    "write_exercise_data",
]

#: Rig B, the truth behind ``data/exercises/`` (see the module's docstring for each value).
EXERCISE_TRUTH = TruthModel(
    pendulum=PendulumTruth(natural_frequency=5.6, damping_ratio=0.006, quadratic_drag=0.08),
    servo=ServoTruth(pole_ccw=-11.5, pole_cw=-10.8, dc_gain_ccw=0.97, dc_gain_cw=0.95),
    imu=Imu(accelerometer_noise=0.01, gyro_noise=0.001, filter_coefficient=0.95),
    plant_gain=-0.6,
    seed=20250901,
)

_PI_6, _PI_9 = np.pi / 6, np.pi / 9

#: The recordings of ``data/exercises/``; recording ``i`` uses seed ``EXERCISE_TRUTH.seed + i``.
EXERCISE_EXPERIMENTS: list[Experiment | LoopExperiment] = [
    Experiment(
        "pendulum_free_response", "pendulum", duration=20.0, initial_angle=np.deg2rad(15.0)
    ),
    Experiment("servo_step_plus_pi_6", "servo", 3.0, command=_PI_6, delay=0.085),
    Experiment("servo_step_minus_pi_6", "servo", 3.0, command=-_PI_6, delay=0.110),
    Experiment("servo_step_plus_pi_9", "servo", 3.0, command=_PI_9, delay=0.070),
    Experiment("servo_step_minus_pi_9", "servo", 3.0, command=-_PI_9, delay=0.095),
    Experiment("plant_step_plus_pi_6", "plant", 8.0, command=_PI_6, delay=0.090),
    Experiment("plant_step_minus_pi_6", "plant", 8.0, command=-_PI_6, delay=0.075),
    LoopExperiment(
        "loop_p_tap",
        PID(kp=-0.6, output_limit=COMMAND_LIMIT),
        "backward_diff",
        duration=6.0,
        delay=0.092,
        kick_rate=0.6,
    ),
]


#: Rig B's pendulum on an encoder bench with a dry bearing: the truth of ``pendulum_large_swing``.
EXERCISE_BENCH_TRUTH = TruthModel(
    pendulum=replace(EXERCISE_TRUTH.pendulum, coulomb_friction=0.2),
    sample_time=1e-3,
    encoder=Encoder(resolution=float(np.deg2rad(0.09)), zero_angle=0.03),
    seed=EXERCISE_TRUTH.seed + 50,
)

#: The bench's recordings: one large release, recorded from mid-swing.
EXERCISE_BENCH_EXPERIMENTS: list[Experiment] = [
    Experiment(
        "pendulum_large_swing",
        "pendulum",
        duration=5.0,
        initial_angle=np.deg2rad(140.0),
        recording_start=0.52,
    ),
]


#: Each rig of ``data/exercises/`` with its recordings, in the order they are written.
_RIGS = (
    (EXERCISE_TRUTH, EXERCISE_EXPERIMENTS),
    (EXERCISE_BENCH_TRUTH, EXERCISE_BENCH_EXPERIMENTS),
)


def exercise_files() -> list[tuple[TruthModel, Experiment | LoopExperiment]]:
    """Every recording of ``data/exercises/`` with the rig it is recorded on.

    Returns
    -------
    list of (TruthModel, Experiment or LoopExperiment)
        Rig B's recordings (:data:`EXERCISE_EXPERIMENTS`), then the bench's, in the
        order they are written.
    """
    return [(truth, e) for truth, experiments in _RIGS for e in experiments]


def exercise_dead_times() -> dict[str, float]:
    """The dead time each exercise recording was synthesized with.

    Returns
    -------
    dict of str to float
        File stem (e.g. ``"servo_step_minus_pi_6"``) to the servo's dead time
        in that experiment (s); the free response has none (0 s).
    """
    return {e.name: e.delay for _, e in exercise_files()}


def exercise_recordings() -> dict[str, pd.DataFrame]:
    """Synthesize the exercise recordings in memory.

    Returns
    -------
    dict of str to pandas.DataFrame
        File stem to the recording, columns as in ``data/`` (``t`` in s,
        angles in rad): the free response ``t, theta``; the servo steps
        ``t, u, phi``; the plant steps ``t, u, theta``; the tap
        ``t, r, u, theta``.
    """
    recordings = {}
    for truth, experiments in _RIGS:
        recordings.update(synthesize(truth, experiments))
    return recordings


def write_exercise_data(folder: str | Path) -> list[Path]:
    """Write the exercise recordings as ``folder/<name>.csv``, byte for byte reproducibly.

    Parameters
    ----------
    folder : str or pathlib.Path
        Output folder (``data/exercises`` for the shipped files); created if
        missing.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order of :func:`exercise_files`.

    Raises
    ------
    NotADirectoryError
        If ``folder`` exists and is not a folder.
    """
    return [
        path
        for truth, experiments in _RIGS
        for path in write_reference_data(folder, truth, experiments)
    ]
