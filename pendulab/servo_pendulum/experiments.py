"""Experiments on the truth model: the recordings in ``data/`` and how they are synthesized.

Open-loop experiments (a free response, servo steps, full-plant steps) are
integrated on the sample grid; closed-loop experiments run the controller's
difference equations every sample against the nonlinear truth, with the
servo's dead time applied exactly. Every recording has its own seeded random
generator, so regenerating the files reproduces them byte for byte
(``python -m pendulab synthesize data/``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from ..controllers import PID
from ..data import write_csv
from .models import COMMAND_LIMIT
from .truth import REFERENCE_TRUTH, TruthModel, dynamics, free_swing

__all__ = [
    "Experiment",
    "REFERENCE_EXPERIMENTS",
    "simulate_experiment",
    "LoopExperiment",
    "REFERENCE_LOOP_EXPERIMENTS",
    "simulate_loop_experiment",
    "synthesize",
    "write_reference_data",
]

#: Seconds the IMU filter runs at rest before a recording starts, so that it has settled.
IMU_WARM_UP = 2.0


@dataclass(frozen=True)
class Experiment:
    """One open-loop recording to synthesize.

    Attributes
    ----------
    name : str
        File stem, e.g. ``"servo_step_plus_pi_6"``.
    kind : {"pendulum", "servo", "plant"}
        Which columns are written (see :data:`pendulab.data.COLUMNS`).
    duration : float
        Length of the recording (s).
    command : float
        Step size of ``u`` (rad); ignored for a free response.
    delay : float
        Servo dead time in this experiment (s).
    initial_angle : float
        Release angle of a free response (rad).
    step_time : float
        When the command steps (s).
    recording_start : float
        Time from the release to the first sample of a free response (s): a
        recording that starts mid-swing. 0 (the default) starts at the release;
        a negative value starts that long before it, the pendulum held still at
        ``initial_angle``.
    """

    name: str
    kind: str
    duration: float
    command: float = 0.0
    delay: float = 0.0
    initial_angle: float = 0.0
    step_time: float = 1.0
    recording_start: float = 0.0


def _step_experiments(kind: str, duration: float, delays: dict[str, float]) -> list[Experiment]:
    commands = {
        "plus_pi_6": np.pi / 6,
        "minus_pi_6": -np.pi / 6,
        "plus_pi_9": np.pi / 9,
        "minus_pi_9": -np.pi / 9,
    }
    return [
        Experiment(
            f"{kind}_step_{label}", kind, duration, command=commands[label], delay=delays[label]
        )
        for label in commands
    ]


#: The open-loop recordings in ``data/``. Dead times differ between steps (worst 0.06 s).
REFERENCE_EXPERIMENTS: list[Experiment] = [
    Experiment(
        "pendulum_free_response", "pendulum", duration=30.0, initial_angle=np.deg2rad(20.0)
    ),
    *_step_experiments(
        "servo",
        3.0,
        {"plus_pi_6": 0.043, "minus_pi_6": 0.060, "plus_pi_9": 0.034, "minus_pi_9": 0.051},
    ),
    *_step_experiments(
        "plant",
        8.0,
        {"plus_pi_6": 0.047, "minus_pi_6": 0.038, "plus_pi_9": 0.056, "minus_pi_9": 0.030},
    ),
]


def _integrate(truth: TruthModel, experiment: Experiment, t: np.ndarray, x0) -> np.ndarray:
    """Integrate the truth model on the sample grid ``t``; returns states (4, n)."""
    omega, dc_gain = truth.servo.parameters(experiment.command)
    if experiment.kind == "pendulum":
        rhs = dynamics(truth, omega, dc_gain, 0.0)
        solution = solve_ivp(
            rhs, (t[0], t[-1]), x0, t_eval=t, method="DOP853", rtol=1e-10, atol=1e-12
        )
        return solution.y
    onset = experiment.step_time + experiment.delay
    states = np.zeros((4, len(t)))
    before = t < onset
    # Before the (delayed) command reaches the servo the arm holds still.
    states[:, before] = np.asarray(x0, float)[:, None]
    rhs = dynamics(truth, omega, dc_gain, experiment.command)
    after = t[~before]
    solution = solve_ivp(
        rhs,
        (onset, after[-1]),
        x0,
        t_eval=after,
        method="DOP853",
        rtol=1e-10,
        atol=1e-12,
        max_step=0.01,
    )
    states[:, ~before] = solution.y
    return states


def simulate_experiment(
    truth: TruthModel, experiment: Experiment, seed: int | None = None
) -> pd.DataFrame:
    """Synthesize one open-loop recording.

    Parameters
    ----------
    truth : TruthModel
        The rig.
    experiment : Experiment
        What to record.
    seed : int, optional
        Seed of this recording's noise; defaults to ``truth.seed``.

    Returns
    -------
    pandas.DataFrame
        Columns as in :data:`pendulab.data.COLUMNS` for ``experiment.kind``
        (s, rad).
    """
    if experiment.kind not in ("pendulum", "servo", "plant"):
        raise ValueError(f"unknown experiment kind {experiment.kind!r}")
    rng = np.random.default_rng(truth.seed if seed is None else seed)
    dt = truth.sample_time
    n = int(round(experiment.duration / dt))
    t = np.arange(n) * dt
    warm_up = int(round(IMU_WARM_UP / dt))
    if experiment.kind == "pendulum" and _is_free_swing(truth, experiment):
        return _free_swing_recording(truth, experiment, t, warm_up, rng)
    if experiment.kind == "pendulum":
        states = _integrate(truth, experiment, t, [experiment.initial_angle, 0.0, 0.0, 0.0])
        # Held at the release angle while the IMU warms up.
        theta = np.concatenate([np.full(warm_up, states[0, 0]), states[0]])
        rate = np.concatenate([np.zeros(warm_up), states[1]])
        angle = truth.imu.measure(theta, rate, dt, rng)[warm_up:]
        return pd.DataFrame({"t": t, "theta": angle})
    states = _integrate(truth, experiment, t, [0.0, 0.0, 0.0, 0.0])
    u = np.where(t >= experiment.step_time - 1e-12, experiment.command, 0.0)
    if experiment.kind == "servo":
        return pd.DataFrame({"t": t, "u": u, "phi": truth.potentiometer.measure(states[2], rng)})
    theta = np.concatenate([np.zeros(warm_up), states[0]])
    rate = np.concatenate([np.zeros(warm_up), states[1]])
    angle = truth.imu.measure(theta, rate, dt, rng)[warm_up:]
    return pd.DataFrame({"t": t, "u": u, "theta": angle})


def _is_free_swing(truth: TruthModel, experiment: Experiment) -> bool:
    """True if a free response needs :func:`free_swing`: dry friction, an encoder, a late start."""
    return (
        truth.pendulum.coulomb_friction > 0
        or truth.encoder is not None
        or experiment.recording_start != 0.0
    )


def _free_swing_recording(
    truth: TruthModel, experiment: Experiment, t: np.ndarray, warm_up: int, rng
) -> pd.DataFrame:
    """A free response by :func:`free_swing`, read by the encoder or the IMU."""
    dt = truth.sample_time
    start = experiment.recording_start
    if truth.encoder is not None:
        # Before the release (start < 0) the pendulum is held at its release angle.
        since_release = np.maximum(start + t, 0.0)
        theta, _ = free_swing(truth.pendulum, experiment.initial_angle, since_release)
        return pd.DataFrame({"t": t, "theta": truth.encoder.measure(theta, rng)})
    # The IMU runs through the swing since the release, after warming up at the release angle.
    before = max(0, int(np.floor(start / dt + 1e-9)))
    since_release = np.maximum(start + np.arange(-before, len(t)) * dt, 0.0)
    theta, rate = free_swing(truth.pendulum, experiment.initial_angle, since_release)
    theta = np.concatenate([np.full(warm_up, float(experiment.initial_angle)), theta])
    rate = np.concatenate([np.zeros(warm_up), rate])
    angle = truth.imu.measure(theta, rate, dt, rng)[warm_up + before :]
    return pd.DataFrame({"t": t, "theta": angle})


@dataclass(frozen=True)
class LoopExperiment:
    """A closed-loop recording: the rig under a sampled controller, tapped once.

    Attributes
    ----------
    name : str
        File stem.
    controller : PID
        The continuous design, discretized by ``method`` on the rig.
    method : {"backward_diff", "tustin", "zoh"}
        The discretization.
    duration : float
        Length (s).
    delay : float
        Servo dead time in this experiment (s).
    kick_time : float
        When the pendulum is tapped (s).
    kick_rate : float
        Angular velocity the tap gives the pendulum (rad/s).
    reference : float
        Constant reference angle (rad).
    kind : str
        ``"loop"``: the columns written (see :data:`pendulab.data.COLUMNS`).
    """

    name: str
    controller: PID
    method: str
    duration: float = 6.0
    delay: float = 0.06
    kick_time: float = 1.0
    kick_rate: float = 1.0
    reference: float = 0.0
    kind: str = "loop"


#: The closed-loop recordings in ``data/``: the report's P tap (Fig. 12) and PD taps (Fig. 16).
REFERENCE_LOOP_EXPERIMENTS: list[LoopExperiment] = [
    LoopExperiment(
        "loop_p_tap", PID(kp=-0.4, output_limit=COMMAND_LIMIT), "backward_diff", delay=0.055
    ),
    LoopExperiment(
        "loop_pd_backward_tap",
        PID(kp=-0.4, kd=-0.01, output_limit=COMMAND_LIMIT),
        "backward_diff",
        delay=0.06,
    ),
    LoopExperiment(
        "loop_pd_tustin_tap",
        PID(kp=-0.4, kd=-0.01, output_limit=COMMAND_LIMIT),
        "tustin",
        delay=0.05,
    ),
]


def _split_delay(delay: float, sample_time: float) -> tuple[int, float]:
    """Whole samples and the remaining fraction of a dead time (s)."""
    whole, fraction = divmod(delay, sample_time)
    whole = int(round(whole)) if not np.isclose(fraction, sample_time) else int(round(whole)) + 1
    return whole, max(0.0, delay - whole * sample_time)


def simulate_loop_experiment(
    truth: TruthModel, experiment: LoopExperiment, seed: int | None = None
) -> pd.DataFrame:
    """Synthesize a closed-loop recording with the nonlinear truth model.

    Every sample the IMU measures the truth state, the controller's
    difference equations turn the measured error into a command, and the
    command reaches the servo ``experiment.delay`` seconds later (exactly, not
    rounded to samples). Between samples the truth model is integrated with
    the servo's command held constant.

    Parameters
    ----------
    truth : TruthModel
        The rig.
    experiment : LoopExperiment
        What to record.
    seed : int, optional
        Seed of this recording's noise; defaults to ``truth.seed``.

    Returns
    -------
    pandas.DataFrame
        Columns ``t, r, u, theta``: reference, the command as the controller
        logs it (before the dead time), and the measured angle (s, rad).
    """
    rng = np.random.default_rng(truth.seed if seed is None else seed)
    dt = truth.sample_time
    n = int(round(experiment.duration / dt))
    t = np.arange(n) * dt
    controller = experiment.controller.implementation(dt, experiment.method)
    whole, fraction = _split_delay(experiment.delay, dt)
    imu = truth.imu.stream(dt, rng, initial_estimate=0.0)
    # Settle the filter with the pendulum at rest.
    for _ in range(int(round(IMU_WARM_UP / dt)) if truth.imu.complementary_filter else 0):
        imu.update(0.0, 0.0)
    x = np.zeros(4)
    commands = np.zeros(n)
    measured = np.zeros(n)
    kick_index = int(round(experiment.kick_time / dt))

    def applied(j: int) -> float:
        return commands[j] if j >= 0 else 0.0

    def advance(state, start, stop, command):
        if stop <= start:
            return state
        # The elastic band acts by direction of motion: towards the commanded angle.
        direction = np.sign(command - state[2]) or 1.0
        omega, dc_gain = truth.servo.parameters(direction)
        rhs = dynamics(truth, omega, dc_gain, command)
        solution = solve_ivp(rhs, (start, stop), state, method="DOP853", rtol=1e-9, atol=1e-11)
        return solution.y[:, -1]

    for k in range(n):
        if k == kick_index:
            x = x + np.array([0.0, experiment.kick_rate, 0.0, 0.0])
        measured[k] = imu.update(x[0], x[1])
        commands[k] = controller.update(experiment.reference - measured[k])
        # During [k dt, (k+1) dt] the servo sees command k - whole - 1 until k dt + fraction,
        # then k - whole.
        switch = t[k] + fraction
        x = advance(x, t[k], switch, applied(k - whole - 1))
        x = advance(x, switch, t[k] + dt, applied(k - whole))
    return pd.DataFrame(
        {"t": t, "r": np.full(n, experiment.reference), "u": commands, "theta": measured}
    )


def synthesize(
    truth: TruthModel = REFERENCE_TRUTH, experiments: list | None = None
) -> dict[str, pd.DataFrame]:
    """Synthesize every experiment; recording ``i`` uses seed ``truth.seed + i``.

    Parameters
    ----------
    truth : TruthModel
        The rig.
    experiments : list of Experiment or LoopExperiment, optional
        Default: the open-loop then the closed-loop reference experiments.

    Returns
    -------
    dict
        ``name -> pandas.DataFrame``.
    """
    if experiments is None:
        experiments = REFERENCE_EXPERIMENTS + REFERENCE_LOOP_EXPERIMENTS
    recordings = {}
    for i, e in enumerate(experiments):
        simulate = (
            simulate_loop_experiment if isinstance(e, LoopExperiment) else simulate_experiment
        )
        recordings[e.name] = simulate(truth, e, truth.seed + i)
    return recordings


def write_reference_data(
    folder: str | Path, truth: TruthModel = REFERENCE_TRUTH, experiments: list | None = None
) -> list[Path]:
    """Write the recordings as ``folder/<name>.csv``.

    Parameters
    ----------
    folder : str or pathlib.Path
        Output folder; created if missing.
    truth : TruthModel
        The rig.
    experiments : list, optional
        As for :func:`synthesize`.

    Returns
    -------
    list of pathlib.Path
        The files written.

    Raises
    ------
    NotADirectoryError
        If ``folder`` exists and is not a folder.
    """
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise NotADirectoryError(f"{folder}: exists and is not a folder")
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, frame in synthesize(truth, experiments).items():
        path = folder / f"{name}.csv"
        write_csv(frame, path)
        paths.append(path)
    return paths
