"""The report's closed-loop studies (§3), recomputed on the rig's plant and recordings.

Each function runs one study of chapter 5 and returns what the chapter shows:
a tap recorded under P or PD control against its simulations, the PI's
reference step with and without the servo's limit, the gyro-bias drift, the
dominant pole of each recording's loop at its own dead time, and the
derivative filter's trade-off between command noise and phase margin.
The loops are simulated by :func:`pendulab.simulation.simulate_sampled_loop`
(exact ZOH, whole samples of dead time) and analysed by
:mod:`pendulab.simulation`; nothing here approximates a delay by Padé except
:func:`continuous_tap`, which is the continuous-controller comparison.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import control as ct
import numpy as np
import pandas as pd

from ..controllers import METHODS, PID, format_difference_equation
from ..data import Recording
from ..metrics import percent_error
from ..published import get as published_value
from ..sensors import Imu
from ..simulation import (
    continuous_loop_initial_response,
    discrete_loop_poles,
    dominant_pole_magnitudes,
    loop_crossings,
    loop_stability,
    simulate_sampled_loop,
    simulate_tap,
)
from ..simulation.tables import METHOD_NAMES
from .experiments import REFERENCE_LOOP_EXPERIMENTS
from .models import full_plant_ss

__all__ = [
    "report_plant",
    "nearest_samples",
    "recorded_dead_times",
    "TapComparison",
    "compare_tap",
    "continuous_tap",
    "ReferenceStep",
    "reference_step",
    "GyroBias",
    "gyro_bias_drift",
    "recording_pole_table",
    "command_noise",
    "derivative_filter_study",
    "difference_equation_table",
]


def report_plant() -> ct.StateSpace:
    """The report's ``G(s)`` (§2.4.1) as the four-state plant the loops are simulated on.

    Built from the published pendulum (``a0``, ``a1``), servo (``γ``, ``p``)
    and plant numerator, with :func:`~pendulab.servo_pendulum.models.full_plant_ss`,
    so that state 1 is the pendulum's angular velocity (a tap is a jump of it).

    Returns
    -------
    control.StateSpace
        Input the command ``u`` (rad), output ``theta`` (rad).
    """

    def v(key):
        return published_value(key).value

    wn = float(np.sqrt(v("pendulum.a0")))
    return full_plant_ss(
        v("plant.numerator") / v("servo.gain"),
        v("servo.gain"),
        v("servo.pole"),
        wn,
        v("pendulum.a1") / (2 * wn),
    )


def nearest_samples(dead_time: float, sample_time: float) -> int:
    """A dead time rounded to the nearest whole number of samples, halves up.

    Parameters
    ----------
    dead_time : float
        Dead time (s), non-negative.
    sample_time : float
        Sample time ``Ts`` (s), positive.

    Returns
    -------
    int
        ``round(dead_time / Ts)``, with exact halves rounded up (a recording
        made with 0.055 s at 0.01 s is simulated with 6 samples).
    """
    if not (np.isfinite(dead_time) and dead_time >= 0):
        raise ValueError(f"dead time must be a non-negative number of seconds, got {dead_time!r}")
    if not (np.isfinite(sample_time) and sample_time > 0):
        raise ValueError(f"sample time must be positive, got {sample_time!r}")
    return int(np.floor(dead_time / sample_time + 0.5 + 1e-9))


def recorded_dead_times() -> dict[str, float]:
    """The dead time each shipped closed-loop recording was synthesized with.

    Returns
    -------
    dict of str to float
        Recording name (file stem, e.g. ``"loop_p_tap"``) to its dead time (s),
        from the documented truth model (:mod:`pendulab.servo_pendulum.experiments`).
    """
    return {e.name: e.delay for e in REFERENCE_LOOP_EXPERIMENTS}


@dataclass(frozen=True)
class TapComparison:
    """A tap recorded under closed-loop control, and its sampled simulations.

    Attributes
    ----------
    t : numpy.ndarray
        Sample times of the recording (s).
    recorded : numpy.ndarray
        Recorded angle ``theta`` (rad).
    simulated : dict of str to numpy.ndarray
        Plant label to the simulated angle at ``t`` (rad), scaled by ``strength``.
    strength : float
        Tap strength (rad/s of pendulum angular velocity), the least-squares
        scale of the first plant's unit-tap response to the recording.
    dead_time_samples : int
        Whole samples of dead time the simulations used.
    errors : dict of str to float
        Plant label to :func:`pendulab.metrics.percent_error` over the window
        after the tap (%).
    """

    t: np.ndarray
    recorded: np.ndarray
    simulated: dict[str, np.ndarray]
    strength: float
    dead_time_samples: int
    errors: dict[str, float]


def compare_tap(
    recording: Recording,
    plants: dict[str, ct.LTI],
    pid: PID,
    method: str,
    sample_time: float,
    dead_time_samples: int,
    kick_time: float = 1.0,
    window: float = 3.0,
) -> TapComparison:
    """Simulate a recorded tap on several plants under the sampled controller.

    Parameters
    ----------
    recording : Recording
        A closed-loop recording with a ``theta`` column (rad).
    plants : dict of str to control.StateSpace
        Label to continuous plant (state 1 is the pendulum's angular velocity);
        the tap's strength is fitted on the first.
    pid : PID
        The continuous design, implemented by ``method``.
    method : str
        ``"backward_diff"``, ``"tustin"`` or ``"zoh"``.
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Whole samples of dead time.
    kick_time : float, default 1.0
        Time of the tap (s).
    window : float, default 3.0
        Length of the window after the tap over which errors are computed (s).

    Returns
    -------
    TapComparison
        The recording, the simulations and their errors.
    """
    t = recording.t
    duration = float(t[-1])
    measured = recording["theta"]
    inside = (t >= kick_time) & (t < kick_time + window)
    simulated, errors, strength = {}, {}, None
    for label, plant in plants.items():
        fit, response = simulate_tap(
            plant,
            pid.implementation(sample_time, method),
            duration,
            kick_time,
            measured=measured if strength is None else None,
            dead_time_samples=dead_time_samples,
        )
        strength = fit if strength is None else strength
        theta = strength * response.outputs[0][: len(t)]
        simulated[label] = theta
        errors[label] = percent_error(measured[inside], theta[inside])
    return TapComparison(t, measured, simulated, float(strength), dead_time_samples, errors)


def continuous_tap(
    plant: ct.LTI,
    pid: PID,
    t: np.ndarray,
    strength: float,
    kick_time: float,
    dead_time: float,
) -> np.ndarray:
    """The same tap under the continuous controller, the dead time as a Padé delay.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous plant (state 1 is the pendulum's angular velocity).
    pid : PID
        The continuous controller ``C(s)``.
    t : array_like
        Sample times (s); the tap is at ``kick_time``.
    strength : float
        Tap strength (rad/s).
    kick_time, dead_time : float
        Time of the tap and dead time of the loop (s).

    Returns
    -------
    numpy.ndarray
        ``theta`` at ``t`` (rad), zero before the tap.
    """
    t = np.asarray(t, dtype=float)
    after = t >= kick_time - 1e-9
    kick = np.zeros(ct.ss(plant).nstates)
    kick[1] = strength
    response = continuous_loop_initial_response(
        plant, pid, t[after] - t[after][0], kick, delay=dead_time
    )
    theta = np.zeros(len(t))
    theta[after] = response.outputs[0]
    return theta


@dataclass(frozen=True)
class ReferenceStep:
    """A reference step under sampled control, with and without the servo's limit.

    Attributes
    ----------
    unlimited, limited : control.TimeResponseData
        The loop without and with the output limit and clamping; outputs
        ``theta`` (rad), inputs the command ``u`` (rad).
    command_slope : float
        Slope of the unlimited command once the angle has settled (rad/s),
        fitted by least squares after ``settle_time``.
    saturation_time : float
        First time the limited command reaches the limit (s); NaN if never.
    """

    unlimited: ct.TimeResponseData
    limited: ct.TimeResponseData
    command_slope: float
    saturation_time: float


def reference_step(
    plant: ct.LTI,
    pid: PID,
    sample_time: float,
    dead_time_samples: int,
    reference: float,
    duration: float = 6.0,
    settle_time: float = 3.0,
    method: str = "backward_diff",
) -> ReferenceStep:
    """A step of the reference at t = 0, without and with the controller's output limit.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous plant, command ``u`` (rad) to ``theta`` (rad).
    pid : PID
        The design, with its ``output_limit`` (rad); the unlimited run drops it.
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Whole samples of dead time.
    reference : float
        Step of the reference ``theta_r`` (rad).
    duration : float, default 6.0
        Simulated time (s).
    settle_time : float, default 3.0
        Time after which the command's slope is fitted (s).
    method : str, default "backward_diff"
        Discretization method.

    Returns
    -------
    ReferenceStep
        Both responses, the command's slope and the time it saturates.
    """
    if pid.output_limit is None:
        raise ValueError("reference_step compares a limited controller with its unlimited twin")
    unlimited_pid = replace(pid, output_limit=None)
    runs = [
        simulate_sampled_loop(
            plant,
            p.implementation(sample_time, method),
            duration,
            reference=reference,
            dead_time_samples=dead_time_samples,
        )
        for p in (unlimited_pid, pid)
    ]
    t = runs[0].time
    late = t > settle_time
    slope = float(np.polyfit(t[late], runs[0].inputs[0][late], 1)[0])
    saturated = np.flatnonzero(np.abs(runs[1].inputs[0]) >= pid.output_limit - 1e-12)
    saturation = float(t[saturated[0]]) if saturated.size else float("nan")
    return ReferenceStep(runs[0], runs[1], slope, saturation)


@dataclass(frozen=True)
class GyroBias:
    """The loop at rest, measured by an IMU whose gyro is biased.

    Attributes
    ----------
    responses : dict of int to control.TimeResponseData
        Calibration samples (0: no compensation) to the response; inputs are
        the command ``u`` (rad).
    angle_offset : float
        Steady error of the complementary filter's angle caused by an
        uncompensated bias, ``a b Ts / (1 - a)`` (rad).
    """

    responses: dict[int, ct.TimeResponseData]
    angle_offset: float


def gyro_bias_drift(
    plant: ct.LTI,
    pid: PID,
    sample_time: float,
    dead_time_samples: int,
    bias: float,
    calibration_samples: int,
    duration: float = 60.0,
    seed: int = 5,
    gyro_noise: float = 0.001,
    accelerometer_noise: float = 0.004,
) -> GyroBias:
    """The pendulum at rest under control, its gyro biased, without and with calibration.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous plant, command ``u`` (rad) to ``theta`` (rad).
    pid : PID
        The controller, implemented by backward difference.
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Whole samples of dead time.
    bias : float
        Gyro bias (rad/s).
    calibration_samples : int
        Samples averaged at start-up to estimate the bias (the report's 100).
    duration : float, default 60.0
        Simulated time (s).
    seed : int, default 5
        Seed of the sensor noise.
    gyro_noise, accelerometer_noise : float
        Standard deviations of the gyro (rad/s) and accelerometer angle (rad) noise.

    Returns
    -------
    GyroBias
        One response per calibration length (0 and ``calibration_samples``).
    """
    options = dict(gyro_bias=bias, gyro_noise=gyro_noise, accelerometer_noise=accelerometer_noise)
    responses = {
        n: simulate_sampled_loop(
            plant,
            pid.implementation(sample_time, "backward_diff"),
            duration,
            dead_time_samples=dead_time_samples,
            seed=seed,
            imu=Imu(calibration_samples=n, **options),
        )
        for n in (0, calibration_samples)
    }
    a = Imu().filter_coefficient
    return GyroBias(responses, float(a * bias * sample_time / (1 - a)))


def recording_pole_table(
    plant: ct.LTI, loops: dict[str, tuple[ct.TransferFunction, float]]
) -> pd.DataFrame:
    """Each recording's loop at its own dead time: exact and rounded to whole samples.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous plant, command ``u`` (rad) to ``theta`` (rad).
    loops : dict of str to (control.TransferFunction, float)
        Row label to the discrete controller ``C(z)`` and the recording's dead
        time (s).

    Returns
    -------
    pandas.DataFrame
        Indexed by the labels: the dead time (s), the whole samples it rounds
        to, and the largest closed-loop ``|z|`` with the exact (fractional) and
        the rounded dead time.
    """
    rows = {}
    for label, (controller, dead_time) in loops.items():
        n = nearest_samples(dead_time, controller.dt)
        exact = float(dominant_pole_magnitudes(plant, controller, [dead_time])[0])
        rounded = float(np.abs(discrete_loop_poles(plant, controller, n)[0]))
        rows[label] = {
            "dead time (s)": dead_time,
            "simulated with (samples)": n,
            "largest |z|, exact dead time": exact,
            "largest |z|, rounded": rounded,
        }
    return pd.DataFrame.from_dict(rows, orient="index")


def command_noise(
    plant: ct.LTI,
    pid: PID,
    sample_time: float,
    dead_time_samples: int,
    noise: float,
    duration: float = 20.0,
    seed: int = 2,
) -> float:
    """Standard deviation of the command when white noise is added to the measured angle.

    Parameters
    ----------
    plant : control.StateSpace
        Continuous plant, command ``u`` (rad) to ``theta`` (rad).
    pid : PID
        The controller, implemented by backward difference.
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Whole samples of dead time.
    noise : float
        Standard deviation of the angle noise (rad).
    duration : float, default 20.0
        Simulated time (s).
    seed : int, default 2
        Seed of the noise.

    Returns
    -------
    float
        Sample standard deviation of ``u`` (rad).
    """
    response = simulate_sampled_loop(
        plant,
        pid.implementation(sample_time, "backward_diff"),
        duration,
        dead_time_samples=dead_time_samples,
        measurement_noise=noise,
        seed=seed,
    )
    return float(response.inputs[0].std())


def derivative_filter_study(
    plant: ct.LTI,
    design_plant: ct.TransferFunction,
    pid: PID,
    filters,
    sample_time: float,
    dead_time_samples: int,
    delay: float,
    noise: float,
    frequencies: np.ndarray | None = None,
) -> pd.DataFrame:
    """The PD's derivative filter: command noise, stability, phase margin and tap peak.

    Parameters
    ----------
    plant : control.StateSpace
        The plant simulated (command ``u`` to ``theta``, rad; state 1 the
        pendulum's angular velocity).
    design_plant : control.TransferFunction
        The plant the margins are computed on (the report's ``G``).
    pid : PID
        The PD design; its ``derivative_filter`` is replaced by each of ``filters``.
    filters : sequence of float
        Filter time constants ``Tf`` (s); 0 is the unfiltered derivative.
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Whole samples of dead time in the simulations.
    delay : float
        Loop delay for the phase margin (s).
    noise : float
        Standard deviation of the angle noise (rad).
    frequencies : array_like, optional
        Grid for the crossings (rad/s); default ``logspace(-2, 2.5, 20001)``.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``Tf`` (s): the command's noise std (°), the sampled loop's
        stability with the dead time, the upper phase margin (°) and the peak
        of a unit tap (° per rad/s).
    """
    grid = np.logspace(-2, 2.5, 20001) if frequencies is None else frequencies
    rows = {}
    for Tf in filters:
        filtered = replace(pid, derivative_filter=float(Tf))
        _, tapped = simulate_tap(
            plant,
            filtered.implementation(sample_time, "backward_diff"),
            5.0,
            1.0,
            dead_time_samples=dead_time_samples,
        )
        crossing = loop_crossings(filtered.transfer_function() * design_plant, delay, grid)
        controller = filtered.discretize(sample_time, "backward_diff")
        rows[float(Tf)] = {
            "u noise std (°)": np.rad2deg(
                command_noise(plant, filtered, sample_time, dead_time_samples, noise)
            ),
            "stable with dead time": loop_stability(plant, controller, dead_time_samples),
            "upper phase margin (°)": float(crossing.phase_margins[-1]),
            "tap peak (° per rad/s)": float(np.rad2deg(np.max(np.abs(tapped.outputs[0])))),
        }
    table = pd.DataFrame.from_dict(rows, orient="index")
    table.index.name = "Tf (s)"
    return table


def difference_equation_table(
    controllers: dict[str, PID], plant: ct.LTI, sample_time: float, dead_time_samples: int
) -> pd.DataFrame:
    """Every controller by every discretization: its difference equation and the loop's stability.

    Parameters
    ----------
    controllers : dict of str to PID
        Label to continuous design. A static gain is listed once ("every
        method"); ZOH is skipped for an improper controller.
    plant : control.LTI
        Continuous plant the stability is checked on.
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Whole samples of dead time.

    Returns
    -------
    pandas.DataFrame
        One row per controller and method: the difference equation (as inline
        code) and the loop's stability with the dead time.
    """
    rows = []
    for label, pid in controllers.items():
        static = pid.ki == 0 and pid.kd == 0
        for method in ["backward_diff"] if static else METHODS:
            if method == "zoh" and not pid.is_proper:
                continue
            controller = pid.discretize(sample_time, method)
            equation = format_difference_equation(controller, digits=5)
            rows.append(
                {
                    "controller": label,
                    "discretization": "every method" if static else METHOD_NAMES[method],
                    "difference equation": f"`{equation}`",
                    f"with {dead_time_samples} samples of dead time": loop_stability(
                        plant, controller, dead_time_samples
                    ),
                }
            )
    return pd.DataFrame(rows)
