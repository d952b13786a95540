"""How robust the angle loop is: iso-damping, loop-gain and pole-mass changes, sensor noise.

* :func:`gain_crossover` finds the highest frequency where |C P_pend| = 1;
* :func:`iso_damping` measures Bode's iso-damping property on the exact
  frequency response of the loop L = C P_pend: the phase at the gain
  crossover, its slope there (degrees per decade), and how far it wanders
  over a band around the crossover. A flat phase keeps the phase margin, and
  with it the damping, when the loop gain changes;
* :func:`gain_variation` tests that in the time domain: the pulse response
  with every gain of C multiplied by k (±50 %);
* :func:`mass_variation` changes the pole's mass by a factor, its moment of
  inertia with it (the thesis' I = m (2ℓ)²/12 is a uniform rod's);
* :func:`noise_sensitivity` runs the sampled Grünwald–Letnikov controller
  with white noise on the measured angle, and measures the force and angle
  the noise alone causes;
* :func:`memory_tradeoff` runs the same controller with a short memory of
  M samples (2M multiply–accumulates and M stored errors per update) and
  measures how far the response moves from the full-memory one.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ..fractional.fopid import FOPID
from .fopid_loop import simulate_fopid_pulse
from .fopid_pulse import PulseMetrics, pulse_metrics
from .model import THESIS_PARAMETERS, CartPoleParameters, pendulum_tf

_FREQUENCIES = np.logspace(-3, 5, 801)  # rad/s, where the crossover is searched

__all__ = [
    "loop_response",
    "gain_crossover",
    "IsoDamping",
    "iso_damping",
    "scaled",
    "gain_variation",
    "mass_variation",
    "NoiseSensitivity",
    "noise_sensitivity",
    "MemoryCost",
    "memory_tradeoff",
]


def loop_response(
    controller: FOPID, omega, params: CartPoleParameters = THESIS_PARAMETERS
) -> np.ndarray:
    """The exact loop frequency response L(jω) = C(jω) P_pend(jω).

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    omega : array_like
        Frequencies (rad/s), positive.
    params : CartPoleParameters
        The cart-pole's parameters.

    Returns
    -------
    numpy.ndarray
        Complex L (dimensionless: rad of error to rad of angle).
    """
    w = np.asarray(omega, float)
    if w.ndim != 1 or np.any(w <= 0) or not np.all(np.isfinite(w)):
        raise ValueError("loop_response: omega must be a 1-D array of positive frequencies")
    return controller.transfer_function()(1j * w) * pendulum_tf(params)(1j * w)


def gain_crossover(
    controller: FOPID, params: CartPoleParameters = THESIS_PARAMETERS, omega=None
) -> float:
    """The highest frequency where |C(jω) P_pend(jω)| = 1, from the exact frequency responses.

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    params : CartPoleParameters
        The cart-pole's parameters.
    omega : array_like, optional
        Increasing frequencies to search (rad/s); default 1e-3 to 1e5 rad/s,
        100 points per decade.

    Returns
    -------
    float
        The crossover (rad/s), log-interpolated; 0 if |L| < 1 everywhere, inf
        if |L| > 1 at the last frequency.
    """
    w = _FREQUENCIES if omega is None else np.asarray(omega, float)
    loop = np.abs(controller.transfer_function()(1j * w) * pendulum_tf(params)(1j * w))
    above = np.flatnonzero(loop > 1.0)
    if above.size == 0:
        return 0.0
    i = int(above[-1])
    if i == w.size - 1:
        return math.inf
    x = np.log(loop[i : i + 2])
    return float(np.exp(np.interp(0.0, -x, np.log(w[i : i + 2]))))


def _phase_deg(controller, w, params) -> np.ndarray:
    return np.rad2deg(np.unwrap(np.angle(loop_response(controller, w, params))))


@dataclass(frozen=True)
class IsoDamping:
    """The loop's phase around its gain crossover.

    Attributes
    ----------
    controller : FOPID
        The controller.
    crossover : float
        The highest frequency where |L| = 1 (rad/s).
    phase : float
        ∠L there, in (−360°, 0°] (deg).
    phase_margin : float
        180° + ∠L, wrapped to (−180°, 180°] (deg).
    slope : float
        d∠L / d log10 ω at the crossover (deg per decade): 0 is iso-damping.
    spread : float
        Largest minus smallest ∠L over [ω_c / span, ω_c · span] (deg).
    span : float
        The factor defining that band.
    """

    controller: FOPID
    crossover: float
    phase: float
    phase_margin: float
    slope: float
    spread: float
    span: float


def iso_damping(
    controller: FOPID,
    params: CartPoleParameters = THESIS_PARAMETERS,
    span: float = 2.0,
) -> IsoDamping:
    """Phase flatness of L = C P_pend around its gain crossover, from the exact response.

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    params : CartPoleParameters
        The cart-pole's parameters.
    span : float, default 2
        The band [ω_c / span, ω_c · span] of :attr:`IsoDamping.spread`:
        a loop gain changed by a factor k moves a −20 dB/dec crossover by k.

    Returns
    -------
    IsoDamping
        Crossover, phase, phase margin, slope and spread.
    """
    if not (math.isfinite(span) and span > 1):
        raise ValueError(f"iso_damping: span must be a number above 1, got {span!r}")
    wc = gain_crossover(controller, params)
    if not (math.isfinite(wc) and wc > 0):
        raise ValueError(f"iso_damping: {controller.name} has no finite gain crossover")
    w = wc * np.logspace(-1.0, 1.0, 401)  # ±1 decade, 200 points a decade
    phase = _phase_deg(controller, w, params)
    at = int(np.argmin(np.abs(w - wc)))
    slope = float(np.gradient(phase, np.log10(w))[at])
    band = (w >= wc / span * (1 - 1e-12)) & (w <= wc * span * (1 + 1e-12))
    phase_at = float(np.interp(math.log10(wc), np.log10(w), phase)) % 360.0 - 360.0
    margin = (180.0 + phase_at + 180.0) % 360.0 - 180.0
    spread = float(np.ptp(phase[band]))
    return IsoDamping(controller, wc, phase_at, float(margin), slope, spread, float(span))


def scaled(controller: FOPID, factor: float) -> FOPID:
    """The controller with every gain multiplied by ``factor`` (a change of loop gain).

    Parameters
    ----------
    controller : FOPID
        The controller.
    factor : float
        The factor, positive.

    Returns
    -------
    FOPID
        ``FOPID(k kp, k ki, k kd, λ, μ)``.
    """
    if not (math.isfinite(factor) and factor > 0):
        raise ValueError(f"scaled: factor must be positive, got {factor!r}")
    c = controller
    return FOPID(factor * c.kp, factor * c.ki, factor * c.kd, c.lam, c.mu)


def gain_variation(
    controller: FOPID,
    factors=(0.5, 1.0, 1.5),
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    route: str = "oustaloup",
    t=None,
) -> list[PulseMetrics]:
    """The pulse response with the loop gain multiplied by each factor.

    Parameters
    ----------
    controller : FOPID
        The controller.
    factors : sequence of float, default (0.5, 1, 1.5)
        Loop-gain factors (±50 %).
    params : CartPoleParameters
        The cart-pole's parameters.
    route : str, default "oustaloup"
        As :func:`~pendulab.cartpole.fopid_pulse.pulse_metrics`.
    t : array_like, optional
        The grid (s).

    Returns
    -------
    list of PulseMetrics
        One per factor.
    """
    return [
        pulse_metrics(scaled(controller, k), params, t, force=False, route=route) for k in factors
    ]


def mass_variation(
    controller: FOPID,
    factors=(0.8, 1.0, 1.2),
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    route: str = "oustaloup",
    t=None,
) -> list[PulseMetrics]:
    """The pulse response with the pole's mass (and moment of inertia) multiplied by each factor.

    Parameters
    ----------
    controller : FOPID
        The controller.
    factors : sequence of float, default (0.8, 1, 1.2)
        Factors on ``pole_mass`` and ``inertia`` (±20 %).
    params : CartPoleParameters
        The nominal parameters.
    route : str, default "oustaloup"
        As :func:`~pendulab.cartpole.fopid_pulse.pulse_metrics`.
    t : array_like, optional
        The grid (s).

    Returns
    -------
    list of PulseMetrics
        One per factor.
    """
    out = []
    for k in factors:
        if not (math.isfinite(k) and k > 0):
            raise ValueError(f"mass_variation: factors must be positive, got {k!r}")
        changed = dataclasses.replace(
            params, pole_mass=k * params.pole_mass, inertia=k * params.inertia
        )
        out.append(pulse_metrics(controller, changed, t, force=False, route=route))
    return out


@dataclass(frozen=True)
class NoiseSensitivity:
    """What white noise on the measured angle does, the sampled controller running.

    Attributes
    ----------
    controller : FOPID
        The controller.
    noise : float
        Standard deviation of the noise (rad).
    rms_force : float
        RMS of the force the noise alone causes (N): noisy run minus clean run.
    rms_angle : float
        RMS of the angle the noise alone causes (rad).
    peak_force : float
        The largest |F| of the noisy run (N).
    sample_time : float
        The controller's sample time (s).
    """

    controller: FOPID
    noise: float
    rms_force: float
    rms_angle: float
    peak_force: float
    sample_time: float


def noise_sensitivity(
    controller: FOPID,
    noise: float,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    seed: int = 0,
    t_final: float = 2.0,
    sample_time: float = 1e-3,
) -> NoiseSensitivity:
    """Run the Grünwald–Letnikov controller with and without sensor noise, and compare.

    Parameters
    ----------
    controller : FOPID
        The controller.
    noise : float
        Standard deviation of white noise on the measured θ (rad), positive.
    params : CartPoleParameters
        The cart-pole's parameters.
    seed : int, default 0
        Seed of the noise.
    t_final : float, default 2
        Simulated time (s).
    sample_time : float, default 0.001
        The controller's sample time (s).

    Returns
    -------
    NoiseSensitivity
        The RMS force and angle due to the noise.
    """
    if not (math.isfinite(noise) and noise > 0):
        raise ValueError(f"noise_sensitivity: noise must be positive (rad), got {noise!r}")
    options = {"method": "discrete", "t_final": t_final, "time_step": sample_time}
    clean = simulate_fopid_pulse(controller, params, **options)
    noisy = simulate_fopid_pulse(controller, params, noise=noise, seed=seed, **options)
    if noisy.time.size != clean.time.size:
        raise ValueError(f"noise_sensitivity: the noisy run of {controller.name} diverged")
    force = np.asarray(noisy.outputs[4]) - np.asarray(clean.outputs[4])
    angle = np.asarray(noisy.outputs[2]) - np.asarray(clean.outputs[2])
    return NoiseSensitivity(
        controller=controller,
        noise=float(noise),
        rms_force=float(np.sqrt(np.mean(force**2))),
        rms_angle=float(np.sqrt(np.mean(angle**2))),
        peak_force=float(np.max(np.abs(noisy.outputs[4]))),
        sample_time=float(sample_time),
    )


@dataclass(frozen=True)
class MemoryCost:
    """What a short memory costs the sampled controller, and what it saves.

    Attributes
    ----------
    samples : int
        Errors kept, M.
    memory : float
        M h (s).
    operations : int
        Multiply–accumulates per update, 2M (the integral's and the
        derivative's weights).
    deviation : float
        max |θ − θ_full| / max |θ_full| over the run, against the controller
        that keeps every sample (inf if the loop diverged).
    diverged : bool
        Whether the response left floating point before the end.
    """

    samples: int
    memory: float
    operations: int
    deviation: float
    diverged: bool


def memory_tradeoff(
    controller: FOPID,
    samples,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    t_final: float = 5.0,
    sample_time: float = 1e-3,
) -> list[MemoryCost]:
    """The pulse response of the Grünwald–Letnikov controller for several memory lengths.

    Parameters
    ----------
    controller : FOPID
        The controller.
    samples : sequence of int
        Memory lengths M (samples), each ≥ 1.
    params : CartPoleParameters
        The cart-pole's parameters.
    t_final : float, default 5
        Simulated time (s).
    sample_time : float, default 0.001
        The controller's sample time h (s).

    Returns
    -------
    list of MemoryCost
        One per memory length, in the order given.
    """
    options = {"method": "discrete", "t_final": t_final, "time_step": sample_time}
    full = np.asarray(simulate_fopid_pulse(controller, params, **options).outputs[2])
    scale = float(np.max(np.abs(full)))
    rows = []
    for m in samples:
        run = simulate_fopid_pulse(controller, params, memory=int(m), **options)
        theta = np.asarray(run.outputs[2])
        diverged = theta.size < full.size or not np.all(np.isfinite(theta))
        with np.errstate(over="ignore", invalid="ignore"):
            deviation = math.inf if diverged else float(np.max(np.abs(theta - full))) / scale
        rows.append(MemoryCost(int(m), int(m) * sample_time, 2 * int(m), deviation, diverged))
    return rows
