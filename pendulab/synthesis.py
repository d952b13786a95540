"""The documented "truth" model that synthesizes the reference recordings in ``data/``.

The lab report's measurements are not public. The recordings shipped in
``data/`` are simulated from the nonlinear model below, with the effects the
report describes and its linear model leaves out:

* **amplitude-dependent damping** of the pendulum (aerodynamic drag
  ``c |theta_dot| theta_dot`` on top of a small viscous term), so small
  residual oscillations outlast the linear model's prediction (report §2.2.2);
* the **gravity nonlinearity** ``sin(theta)``;
* a **servo dead time that changes from step to step**, at most 0.06 s
  (report §2.4.3);
* **CW/CCW asymmetry** of the servo from the elastic band: moves towards
  positive ``phi`` (counter-clockwise) are faster and travel further
  (report §2.3.2);
* **sensor effects**: the IMU angle is a complementary filter of a noisy gyro
  and a noisy accelerometer angle, and the potentiometer is noisy and
  quantized by a 10-bit converter.

The constants were calibrated once so that the report's own methods, applied
to these recordings, give approximately the report's published numbers; the
book then shows what better methods find in the same data. Every recording
has its own seeded random generator, so regenerating the files reproduces
them byte for byte (``python -m pendulab synthesize data/``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from .controllers import PID
from .data import write_csv

__all__ = [
    "PendulumTruth",
    "ServoTruth",
    "ImuTruth",
    "PotentiometerTruth",
    "TruthModel",
    "Experiment",
    "REFERENCE_TRUTH",
    "REFERENCE_EXPERIMENTS",
    "noiseless",
    "simulate_experiment",
    "LoopExperiment",
    "REFERENCE_LOOP_EXPERIMENTS",
    "simulate_loop_experiment",
    "synthesize",
    "write_reference_data",
]


@dataclass(frozen=True)
class PendulumTruth:
    """Pendulum: ``theta_ddot = -wn^2 sin(theta) - 2 zeta wn theta_dot - c |theta_dot| theta_dot + K phi_ddot cos(theta)``.

    Attributes
    ----------
    natural_frequency : float
        ``omega_n = sqrt(g / l)`` of the linearized pendulum (rad/s).
    damping_ratio : float
        Viscous part of the damping (dimensionless).
    quadratic_drag : float
        Aerodynamic drag coefficient ``c`` (1/rad). Its equivalent damping
        ratio at swing amplitude ``A`` is ``4 c A / (3 pi)``, so large swings
        are damped more than small ones.
    """

    natural_frequency: float = 7.905
    damping_ratio: float = 0.0105
    quadratic_drag: float = 0.13

    def equivalent_damping_ratio(self, amplitude: float) -> float:
        """Damping ratio of the linear model with the same energy loss per cycle at ``amplitude`` (rad)."""
        return self.damping_ratio + 4.0 * self.quadratic_drag * amplitude / (3.0 * np.pi)


@dataclass(frozen=True)
class ServoTruth:
    """Servo arm: a second-order position loop, ``phi_ddot = wn^2 (g u(t - tau) - phi) - 2 zeta wn phi_dot``.

    The parameters depend on the direction of the move (the elastic band).

    Attributes
    ----------
    pole_ccw, pole_cw : float
        ``-omega_n`` for moves towards positive / negative ``phi`` (rad/s).
    dc_gain_ccw, dc_gain_cw : float
        Final ``phi / u`` for those moves.
    damping_ratio : float
        1 for a critically damped servo.
    """

    pole_ccw: float = -15.4
    pole_cw: float = -13.9
    dc_gain_ccw: float = 1.135
    dc_gain_cw: float = 1.10
    damping_ratio: float = 1.0

    def parameters(self, direction: float) -> tuple[float, float]:
        """``(omega_n, dc_gain)`` for a move of sign ``direction``."""
        if direction >= 0:
            return -self.pole_ccw, self.dc_gain_ccw
        return -self.pole_cw, self.dc_gain_cw


@dataclass(frozen=True)
class ImuTruth:
    """IMU angle estimate: complementary filter of gyro and accelerometer.

    ``estimate(k) = a (estimate(k-1) + gyro(k) Ts) + (1 - a) accel_angle(k)``.

    Attributes
    ----------
    accelerometer_noise : float
        Standard deviation of the accelerometer angle (rad).
    gyro_noise : float
        Standard deviation of the gyro rate (rad/s).
    gyro_bias : float
        Residual gyro bias after the start-up calibration (rad/s).
    filter_coefficient : float
        ``a`` of the complementary filter.
    white_noise : float
        Standard deviation of white noise added to the final angle (rad).
    complementary_filter : bool
        If False, the angle is the true angle plus ``white_noise`` only (an
        idealized sensor, used by the tests to check estimators).
    """

    accelerometer_noise: float = 0.004
    gyro_noise: float = 0.001
    gyro_bias: float = 0.0
    filter_coefficient: float = 0.98
    white_noise: float = 0.0
    complementary_filter: bool = True


@dataclass(frozen=True)
class PotentiometerTruth:
    """Potentiometer on the servo arm: white noise, then quantization.

    Attributes
    ----------
    noise : float
        Standard deviation (rad).
    resolution : float
        One step of the 10-bit converter over 300 degrees of travel (rad);
        0 for no quantization.
    """

    noise: float = 0.0015
    resolution: float = np.deg2rad(300.0) / 1024


@dataclass(frozen=True)
class TruthModel:
    """Everything needed to synthesize recordings.

    Attributes
    ----------
    plant_gain : float
        ``K``: pendulum angular acceleration per arm angular acceleration
        (minus the arm radius over the pendulum length, dimensionless).
    sample_time : float
        Ts (s).
    seed : int
        Base seed; each experiment adds its own index.
    """

    pendulum: PendulumTruth = field(default_factory=PendulumTruth)
    servo: ServoTruth = field(default_factory=ServoTruth)
    imu: ImuTruth = field(default_factory=ImuTruth)
    potentiometer: PotentiometerTruth = field(default_factory=PotentiometerTruth)
    plant_gain: float = -0.92
    sample_time: float = 0.01
    seed: int = 20240901


@dataclass(frozen=True)
class Experiment:
    """One recording to synthesize.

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
    """

    name: str
    kind: str
    duration: float
    command: float = 0.0
    delay: float = 0.0
    initial_angle: float = 0.0
    step_time: float = 1.0


def noiseless(truth: TruthModel, **changes) -> TruthModel:
    """The same truth with ideal sensors (no noise, no filter, no quantization).

    Keyword arguments replace fields of the result, e.g. ``sample_time=0.005``.
    """
    return replace(truth, imu=ImuTruth(complementary_filter=False, white_noise=0.0),
                   potentiometer=PotentiometerTruth(noise=0.0, resolution=0.0), **changes)


def _step_experiments(kind: str, duration: float, delays: dict[str, float]) -> list[Experiment]:
    commands = {"plus_pi_6": np.pi / 6, "minus_pi_6": -np.pi / 6,
                "plus_pi_9": np.pi / 9, "minus_pi_9": -np.pi / 9}
    return [Experiment(f"{kind}_step_{label}", kind, duration, command=commands[label], delay=delays[label])
            for label in commands]


#: The truth model behind ``data/``.
REFERENCE_TRUTH = TruthModel()

#: The recordings in ``data/``. Dead times differ between steps (worst 0.06 s).
REFERENCE_EXPERIMENTS: list[Experiment] = [
    Experiment("pendulum_free_response", "pendulum", duration=30.0, initial_angle=np.deg2rad(20.0)),
    *_step_experiments("servo", 3.0, {"plus_pi_6": 0.043, "minus_pi_6": 0.060,
                                       "plus_pi_9": 0.034, "minus_pi_9": 0.051}),
    *_step_experiments("plant", 8.0, {"plus_pi_6": 0.047, "minus_pi_6": 0.038,
                                       "plus_pi_9": 0.056, "minus_pi_9": 0.030}),
]


def _dynamics(truth: TruthModel, omega: float, dc_gain: float, command: float):
    p, s = truth.pendulum, truth.servo
    wn = p.natural_frequency

    def rhs(_t, x):
        theta, rate, phi, phi_rate = x
        arm_acceleration = omega**2 * (dc_gain * command - phi) - 2.0 * s.damping_ratio * omega * phi_rate
        acceleration = (-wn**2 * np.sin(theta) - 2.0 * p.damping_ratio * wn * rate
                        - p.quadratic_drag * abs(rate) * rate
                        + truth.plant_gain * arm_acceleration * np.cos(theta))
        return [rate, acceleration, phi_rate, arm_acceleration]

    return rhs


def _integrate(truth: TruthModel, experiment: Experiment, t: np.ndarray, x0) -> np.ndarray:
    """Integrate the truth model on the sample grid ``t``; returns states (4, n)."""
    omega, dc_gain = truth.servo.parameters(experiment.command)
    onset = experiment.step_time + experiment.delay if experiment.kind != "pendulum" else np.inf
    states = np.zeros((4, len(t)))
    before = t < onset
    # Before the (delayed) command reaches the servo the arm holds still.
    if experiment.kind == "pendulum":
        rhs = _dynamics(truth, omega, dc_gain, 0.0)
        solution = solve_ivp(rhs, (t[0], t[-1]), x0, t_eval=t, method="DOP853", rtol=1e-10, atol=1e-12)
        return solution.y
    states[:, before] = np.asarray(x0, float)[:, None]
    rhs = _dynamics(truth, omega, dc_gain, experiment.command)
    after = t[~before]
    solution = solve_ivp(rhs, (onset, after[-1]), x0, t_eval=after, method="DOP853",
                         rtol=1e-10, atol=1e-12, max_step=0.01)
    states[:, ~before] = solution.y
    return states


def _imu_angle(truth: TruthModel, theta: np.ndarray, rate: np.ndarray, rng: np.random.Generator,
               warm_up: int) -> np.ndarray:
    """Complementary-filter estimate of ``theta``; the first ``warm_up`` samples are dropped."""
    imu = truth.imu
    n = len(theta)
    if not imu.complementary_filter:
        return (theta + rng.normal(0.0, imu.white_noise, n))[warm_up:]
    accelerometer = theta + rng.normal(0.0, imu.accelerometer_noise, n)
    gyro = rate + imu.gyro_bias + rng.normal(0.0, imu.gyro_noise, n)
    a, dt = imu.filter_coefficient, truth.sample_time
    estimate = np.empty(n)
    value = accelerometer[0]
    for k in range(n):
        value = a * (value + gyro[k] * dt) + (1.0 - a) * accelerometer[k]
        estimate[k] = value
    if imu.white_noise > 0:
        estimate = estimate + rng.normal(0.0, imu.white_noise, n)
    return estimate[warm_up:]


def _potentiometer(truth: TruthModel, phi: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    pot = truth.potentiometer
    noisy = phi + rng.normal(0.0, pot.noise, len(phi))
    if pot.resolution <= 0:
        return noisy
    return np.round(noisy / pot.resolution) * pot.resolution


def simulate_experiment(truth: TruthModel, experiment: Experiment, seed: int | None = None) -> pd.DataFrame:
    """Synthesize one recording.

    Parameters
    ----------
    truth : TruthModel
    experiment : Experiment
    seed : int, optional
        Seed of this recording's noise; defaults to ``truth.seed``.

    Returns
    -------
    pandas.DataFrame
        Columns as in :data:`pendulab.data.COLUMNS` for ``experiment.kind``.
    """
    rng = np.random.default_rng(truth.seed if seed is None else seed)
    dt = truth.sample_time
    n = int(round(experiment.duration / dt))
    t = np.arange(n) * dt
    # The IMU filter runs for 2 s before the recording starts, so that it has settled.
    warm_up = int(round(2.0 / dt))
    if experiment.kind == "pendulum":
        states = _integrate(truth, experiment, t, [experiment.initial_angle, 0.0, 0.0, 0.0])
        theta = np.concatenate([np.full(warm_up, states[0, 0]), states[0]])
        rate = np.concatenate([np.zeros(warm_up), states[1]])
        return pd.DataFrame({"t": t, "theta": _imu_angle(truth, theta, rate, rng, warm_up)})
    if experiment.kind not in ("servo", "plant"):
        raise ValueError(f"unknown experiment kind {experiment.kind!r}")
    states = _integrate(truth, experiment, t, [0.0, 0.0, 0.0, 0.0])
    u = np.where(t >= experiment.step_time - 1e-12, experiment.command, 0.0)
    if experiment.kind == "servo":
        return pd.DataFrame({"t": t, "u": u, "phi": _potentiometer(truth, states[2], rng)})
    theta = np.concatenate([np.zeros(warm_up), states[0]])
    rate = np.concatenate([np.zeros(warm_up), states[1]])
    return pd.DataFrame({"t": t, "u": u, "theta": _imu_angle(truth, theta, rate, rng, warm_up)})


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
    LoopExperiment("loop_p_tap", PID(kp=-0.4), "backward_diff", delay=0.055),
    LoopExperiment("loop_pd_backward_tap", PID(kp=-0.4, kd=-0.01), "backward_diff", delay=0.06),
    LoopExperiment("loop_pd_tustin_tap", PID(kp=-0.4, kd=-0.01), "tustin", delay=0.05),
]


def simulate_loop_experiment(truth: TruthModel, experiment: LoopExperiment, seed: int | None = None) -> pd.DataFrame:
    """Synthesize a closed-loop recording with the nonlinear truth model.

    Every sample the IMU estimate is formed from the truth state, the
    controller's difference equations compute a command, and the command
    reaches the servo ``experiment.delay`` seconds later (exactly, not rounded
    to samples). Between samples the truth model is integrated with the
    servo's command held constant.

    Returns
    -------
    pandas.DataFrame
        Columns ``t, r, u, theta``: reference, the command as the controller
        logs it (before the dead time), and the IMU angle (rad).
    """
    rng = np.random.default_rng(truth.seed if seed is None else seed)
    dt = truth.sample_time
    n = int(round(experiment.duration / dt))
    t = np.arange(n) * dt
    controller = experiment.controller.implementation(dt, experiment.method)
    whole, fraction = divmod(experiment.delay, dt)
    whole = int(round(whole)) if not np.isclose(fraction, dt) else int(round(whole)) + 1
    fraction = max(0.0, experiment.delay - whole * dt)
    imu = truth.imu
    a = imu.filter_coefficient
    # Settle the filter with the pendulum at rest for 2 s.
    estimate = 0.0
    for _ in range(int(round(2.0 / dt)) if imu.complementary_filter else 0):
        accel = rng.normal(0.0, imu.accelerometer_noise)
        gyro = imu.gyro_bias + rng.normal(0.0, imu.gyro_noise)
        estimate = a * (estimate + gyro * dt) + (1 - a) * accel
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
        rhs = _dynamics(truth, omega, dc_gain, command)
        solution = solve_ivp(rhs, (start, stop), state, method="DOP853", rtol=1e-9, atol=1e-11)
        return solution.y[:, -1]

    for k in range(n):
        if k == kick_index:
            x = x + np.array([0.0, experiment.kick_rate, 0.0, 0.0])
        if imu.complementary_filter:
            accel = x[0] + rng.normal(0.0, imu.accelerometer_noise)
            gyro = x[1] + imu.gyro_bias + rng.normal(0.0, imu.gyro_noise)
            estimate = a * (estimate + gyro * dt) + (1 - a) * accel
            measured[k] = estimate + (rng.normal(0.0, imu.white_noise) if imu.white_noise else 0.0)
        else:
            measured[k] = x[0] + (rng.normal(0.0, imu.white_noise) if imu.white_noise else 0.0)
        commands[k] = controller.update(experiment.reference - estimate)
        # During [k dt, (k+1) dt] the servo sees command k - whole - 1 until k dt + fraction, then k - whole.
        switch = t[k] + fraction
        x = advance(x, t[k], switch, applied(k - whole - 1))
        x = advance(x, switch, t[k] + dt, applied(k - whole))
    return pd.DataFrame({"t": t, "r": np.full(n, experiment.reference), "u": commands, "theta": measured})


def synthesize(truth: TruthModel = REFERENCE_TRUTH,
               experiments: list | None = None) -> dict[str, pd.DataFrame]:
    """Synthesize every experiment (open-loop ones, then closed-loop ones); recording ``i`` uses seed ``truth.seed + i``."""
    experiments = REFERENCE_EXPERIMENTS + REFERENCE_LOOP_EXPERIMENTS if experiments is None else experiments
    recordings = {}
    for i, e in enumerate(experiments):
        simulate = simulate_loop_experiment if isinstance(e, LoopExperiment) else simulate_experiment
        recordings[e.name] = simulate(truth, e, truth.seed + i)
    return recordings


def write_reference_data(folder: str | Path, truth: TruthModel = REFERENCE_TRUTH,
                         experiments: list[Experiment] | None = None) -> list[Path]:
    """Write the recordings as ``folder/<name>.csv`` and return their paths."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, frame in synthesize(truth, experiments).items():
        path = folder / f"{name}.csv"
        write_csv(frame, path)
        paths.append(path)
    return paths
