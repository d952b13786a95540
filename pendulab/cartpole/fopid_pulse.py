"""The pulse response of the FOPID angle loop, exactly, and the figures of merit of a sweep.

:func:`angle_after_pulse` gives θ(t) on any grid from one inverse Laplace
transform (as :func:`~pendulab.cartpole.fopid_loop.pulse_angle` does, with
equal orders merged); :func:`force_after_pulse` does the same for the
controller's force, ``F = −C(s) θ``. Neither steps in time, so the grid can be
dense where the response is fast (the 1 ms pulse and the first swing) and
sparse where it is slow: :func:`pulse_grid` is such a grid, 0.5 ms apart for
the first 60 ms, then 10 ms apart. The cost of one inversion hardly depends on
the number of samples (about 12 ms for fractional orders, 2 ms for integer
ones), so the figures of merit are computed on that grid and not on a
shrunk one.

:func:`pulse_metrics` returns the chapter's figures of merit, defined once
here (and in :class:`PulseMetrics`):

* **peak**: the largest θ, the first swing away from the upright (rad);
* **undershoot**: the largest swing back past the upright, as a positive
  number (rad): what the thesis' table calls its "overshoot" (below);
* **rise time**: 10–90 % of |θ| up to its first peak
  (:func:`pendulab.metrics.rise_time`), how fast the disturbance acts;
* **settling time**: the last time |θ| leaves 2 % of its largest value,
  *within the simulated window*, whatever the loop's stability (the thesis'
  5 s Simulink runs measure it that way);
* IAE, ISE, ITAE of the error −θ (:func:`pendulab.metrics.integral_criteria`);
* **peak force**: the largest |F| of the controller, without the pulse (N);
* **stable**: the loop's verdict from
  :func:`~pendulab.cartpole.fopid_loop.angle_loop_transfer_function`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..fractional.fopid import FOPID
from ..fractional.oustaloup_realization import fractional_tf_ss
from ..fractional.transfer_function import FractionalTF
from ..metrics import integral_criteria, rise_time
from .angle_loop import PULSE_FORCE, PULSE_WIDTH, SETTLING_BAND, T_FINAL
from .fopid_loop import (
    angle_loop_transfer_function,
    cancel_origin,
    pulse_response,
    simulate_fopid_pulse,
)
from .model import THESIS_PARAMETERS, CartPoleParameters

#: The Oustaloup filter of the thesis' §9 (Fig. 49): band (rad/s) ...
OUSTALOUP_BAND = (1e-4, 1e4)
#: ... and order N.
OUSTALOUP_ORDER = 5
#: How :func:`pulse_metrics` computes the response.
ROUTES = ("exact", "oustaloup", "direct")
#: Step of the direct time solver when :func:`pulse_metrics` uses it (s).
DIRECT_STEP = 5e-4

__all__ = [
    "pulse_grid",
    "angle_after_pulse",
    "force_after_pulse",
    "OUSTALOUP_BAND",
    "OUSTALOUP_ORDER",
    "ROUTES",
    "DIRECT_STEP",
    "oustaloup_after_pulse",
    "window_settling_time",
    "PulseMetrics",
    "pulse_metrics",
]


def pulse_grid(
    t_final: float = T_FINAL,
    fast: float = 0.06,
    fast_step: float = 5e-4,
    slow_step: float = 1e-2,
) -> np.ndarray:
    """Sample times dense over the pulse and the first swing, sparse after.

    Parameters
    ----------
    t_final : float, default 5
        Last time (s).
    fast : float, default 0.06
        End of the dense part (s).
    fast_step : float, default 0.0005
        Spacing of the dense part (s); the 1 ms pulse ends on a sample if it
        divides 1 ms.
    slow_step : float, default 0.01
        Spacing after ``fast`` (s).

    Returns
    -------
    numpy.ndarray
        Increasing times from 0 to ``t_final`` (s).
    """
    for name, value in (
        ("t_final", t_final),
        ("fast", fast),
        ("fast_step", fast_step),
        ("slow_step", slow_step),
    ):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"pulse_grid: {name} must be a positive number of seconds")
    if not fast_step < fast < t_final:
        raise ValueError("pulse_grid: need fast_step < fast < t_final")
    dense = np.arange(int(round(fast / fast_step)) + 1) * fast_step
    sparse = np.arange(dense[-1] + slow_step, t_final + 1e-9 * t_final, slow_step)
    return np.concatenate([dense, sparse])


def _check_grid(t) -> np.ndarray:
    t = np.asarray(t, float)
    if t.ndim != 1 or t.size < 3 or t[0] != 0 or np.any(np.diff(t) <= 0):
        raise ValueError("t must be an increasing 1-D grid of at least 3 times from 0 s")
    return t


def _check_times(t) -> np.ndarray:
    t = np.asarray(t, float)
    if t.ndim != 1 or t.size < 1 or t[0] < 0 or np.any(np.diff(t) <= 0):
        raise ValueError("t must be an increasing 1-D array of times >= 0 s")
    if not np.all(np.isfinite(t)):
        raise ValueError("t must be finite")
    return t


def _check_controller(controller) -> None:
    if not isinstance(controller, FOPID):
        raise ValueError(f"controller must be a FOPID, got {type(controller).__name__}")


def _angle(controller: FOPID, t, params, height: float, width: float) -> np.ndarray:
    loop = angle_loop_transfer_function(controller, params)
    return pulse_response(loop, t, height, width)


def _force(controller: FOPID, t, params, height: float, width: float) -> np.ndarray:
    loop = angle_loop_transfer_function(controller, params)
    return pulse_response(-(controller.transfer_function() * loop), t, height, width)


def angle_after_pulse(
    controller: FOPID,
    t,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
) -> np.ndarray:
    """θ(t) after the pulse, exactly: θ/d of the loop inverted at ``t``.

    The response of :func:`~pendulab.cartpole.fopid_loop.pulse_angle`,
    assembled as a :class:`~pendulab.fractional.FractionalTF` (which merges
    equal orders), so that orders such as λ + μ + 1 and λ + 2 at μ = 1 do
    not become two terms one rounding apart.

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    t : array_like
        Increasing times ≥ 0 (s), any spacing (none is stepped through).
    params : CartPoleParameters
        The cart-pole's parameters.
    pulse_force : float, default 1000
        Height of the disturbance pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).

    Returns
    -------
    numpy.ndarray
        θ (rad) at ``t``.
    """
    _check_controller(controller)
    return _angle(controller, _check_times(t), params, pulse_force, pulse_width)


def force_after_pulse(
    controller: FOPID,
    t,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
) -> np.ndarray:
    """The controller's force after the pulse, exactly: F = −C(s) θ(s), inverted at ``t``.

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    t : array_like
        Increasing times ≥ 0 (s), any spacing.
    params : CartPoleParameters
        The cart-pole's parameters.
    pulse_force : float, default 1000
        Height of the disturbance pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).

    Returns
    -------
    numpy.ndarray
        F (N) at ``t``, the control force without the disturbance.
    """
    _check_controller(controller)
    return _force(controller, _check_times(t), params, pulse_force, pulse_width)


def _modal_pulse(system, t, height: float, width: float) -> np.ndarray:
    """The pulse response of a diagonalizable state space at any times, from its eigenvectors.

    With A = V Λ V⁻¹ the step response is C V diag((e^{λt} − 1)/λ) V⁻¹ B + D:
    exact at every sample, whatever the spacing (control.forced_response
    needs an even grid and steps through it).
    """
    a, b = np.asarray(system.A), np.asarray(system.B)[:, 0]
    c, d = np.asarray(system.C)[0], float(np.asarray(system.D)[0, 0])
    eigenvalues, vectors = np.linalg.eig(a)
    weights = (c @ vectors) * np.linalg.solve(vectors, b)

    zero = eigenvalues == 0
    safe = np.where(zero, 1.0, eigenvalues)

    def step(times):
        times = np.maximum(times, 0.0)
        with np.errstate(over="ignore", invalid="ignore"):
            ratio = np.where(zero, times[:, None], np.expm1(np.outer(times, eigenvalues)) / safe)
        return np.real(ratio @ weights) + d * (times > 0)

    return height * (step(t) - step(t - width))


def oustaloup_after_pulse(
    controller: FOPID,
    t,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    omega_low: float = OUSTALOUP_BAND[0],
    omega_high: float = OUSTALOUP_BAND[1],
    order: int = OUSTALOUP_ORDER,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
) -> tuple[np.ndarray, np.ndarray]:
    """θ and F after the pulse on the Oustaloup-approximated loop (the thesis' route, §9).

    θ/d and F/d are realized as state spaces with every s^γ replaced by its
    Oustaloup filter (:func:`~pendulab.fractional.fractional_tf_ss`, no
    polynomial expanded) and their pulse responses evaluated exactly from the
    eigenvectors: about 3 ms each, against 12–20 ms for the exact inversion.
    Integer orders need no filter, so a PID's response is exact.

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    t : array_like
        Increasing times from 0 (s), any spacing.
    params : CartPoleParameters
        The cart-pole's parameters.
    omega_low, omega_high : float, default 1e-4 and 1e4
        Band of the filters (rad/s).
    order : int, default 5
        N of each filter.
    pulse_force : float, default 1000
        Height of the disturbance pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).

    Returns
    -------
    theta, force : numpy.ndarray
        θ (rad) and the controller's force F (N) at ``t``.
    """
    _check_controller(controller)
    t = _check_grid(t)
    loop = angle_loop_transfer_function(controller, params)
    force = -(controller.transfer_function() * loop)
    band = (omega_low, omega_high, order)
    return tuple(_oustaloup(system, t, band, pulse_force, pulse_width) for system in (loop, force))


def _oustaloup(system: FractionalTF, t, band, height: float, width: float) -> np.ndarray:
    system = cancel_origin(system)
    realization = fractional_tf_ss(list(system.num), list(system.den), *band)
    return _modal_pulse(realization, t, height, width)


def _refined_extreme(t: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """The largest sample, refined by the parabola through it and its neighbours (any spacing)."""
    i = int(np.argmax(y))
    if 0 < i < y.size - 1:
        coefficients = np.polyfit(t[i - 1 : i + 2] - t[i], y[i - 1 : i + 2], 2)
        a, b, c = coefficients
        if a < 0:
            shift = -b / (2 * a)
            if t[i - 1] - t[i] <= shift <= t[i + 1] - t[i]:
                return float(c - b * b / (4 * a)), float(t[i] + shift)
    return float(y[i]), float(t[i])


def window_settling_time(t, theta, band: float = SETTLING_BAND) -> float | None:
    """The last time |θ| leaves ``band`` of its largest value in the window, interpolated.

    The definition of :attr:`~pendulab.cartpole.angle_loop.DisturbanceRejection.settling_time`
    without its stability gate: an unstable loop whose growth is too slow to
    show in the window gets a number, as it would in a finite simulation.

    Parameters
    ----------
    t : array_like
        Increasing times (s).
    theta : array_like
        The angle (rad) at ``t``.
    band : float, default 0.02
        The band, a fraction of max |θ|.

    Returns
    -------
    float or None
        The settling time (s); None if |θ| is outside the band at the end.
    """
    t, magnitude = np.asarray(t, float), np.abs(np.asarray(theta, float))
    if t.shape != magnitude.shape or t.ndim != 1 or t.size < 2:
        raise ValueError("window_settling_time: t and theta must be 1-D and of the same length")
    if not 0 < band < 1:
        raise ValueError(f"window_settling_time: band must be in (0, 1), got {band!r}")
    if not np.all(np.isfinite(magnitude)):
        return None
    threshold = band * magnitude.max()
    outside = np.flatnonzero(magnitude > threshold)
    if outside.size == 0:
        return 0.0
    i = int(outside[-1])
    if i == t.size - 1:
        return None
    fraction = (magnitude[i] - threshold) / (magnitude[i] - magnitude[i + 1])
    return float(t[i] + fraction * (t[i + 1] - t[i]))


@dataclass(frozen=True)
class PulseMetrics:
    """A controller's response to the 1 N·s pulse, in the figures of merit of the chapter.

    Attributes
    ----------
    controller : FOPID
        The controller.
    stable : bool
        The loop's verdict (Matignon where commensurate).
    peak : float
        The largest θ (rad).
    t_peak : float
        When it occurs (s).
    undershoot : float
        The largest swing of the opposite sign, positive (rad).
    rise_time : float or None
        10–90 % of |θ| to its first peak (s).
    settling_time : float or None
        Last exit from 2 % of max |θ| within the window (s); None if outside at the end.
    iae, ise, itae : float
        Integral criteria of −θ over the window (rad·s, rad²·s, rad·s²).
    peak_force : float or None
        The largest |F| (N); None if not computed.
    t_final : float
        The window (s).
    time : numpy.ndarray
        The samples (s).
    theta : numpy.ndarray
        θ at them (rad), for plotting.
    route : str
        How the response was computed.
    """

    controller: FOPID
    stable: bool
    peak: float
    t_peak: float
    undershoot: float
    rise_time: float | None
    settling_time: float | None
    iae: float
    ise: float
    itae: float
    peak_force: float | None
    t_final: float
    time: np.ndarray = field(repr=False, compare=False)
    theta: np.ndarray = field(repr=False, compare=False)
    route: str = "exact"

    @property
    def largest_angle(self) -> float:
        """The largest |θ| (rad): the larger of the peak and the undershoot."""
        return max(abs(self.peak), self.undershoot)


def pulse_metrics(
    controller: FOPID,
    params: CartPoleParameters = THESIS_PARAMETERS,
    t=None,
    *,
    force: bool = True,
    force_window: float | None = None,
    route: str = "exact",
    direct_step: float = DIRECT_STEP,
    pulse_force: float = PULSE_FORCE,
    pulse_width: float = PULSE_WIDTH,
) -> PulseMetrics:
    """The figures of merit of the exact pulse response (see the module docstring).

    Parameters
    ----------
    controller : FOPID
        The angle controller.
    params : CartPoleParameters
        The cart-pole's parameters.
    t : array_like, optional
        The grid (s); default :func:`pulse_grid` (0 to 5 s).
    force : bool, default True
        Also compute the force, for its peak (a second inversion).
    force_window : float, optional
        Compute the force only at the samples up to this time (s): its peak
        comes with the pulse and the first swing, and fewer samples are
        cheaper (exact and Oustaloup routes).
    route : {"exact", "oustaloup", "direct"}, default "exact"
        The exact inverse Laplace transforms; the thesis' Oustaloup filter
        (:func:`oustaloup_after_pulse`, N = 5, 1e-4 to 1e4 rad/s); or the
        direct time solver
        (:func:`~pendulab.cartpole.fopid_loop.simulate_fopid_pulse`, step
        ``direct_step``, on its own even grid up to ``t[-1]``).
    direct_step : float, default 0.0005
        The direct solver's step (s).
    pulse_force : float, default 1000
        Height of the disturbance pulse (N).
    pulse_width : float, default 0.001
        Its duration (s).

    Returns
    -------
    PulseMetrics
        The response's numbers.
    """
    _check_controller(controller)
    if route not in ROUTES:
        raise ValueError(f"route must be one of {ROUTES}, got {route!r}")
    t = pulse_grid() if t is None else _check_grid(t)
    pulse = {"pulse_force": pulse_force, "pulse_width": pulse_width}
    early = t if force_window is None else t[t <= force_window]
    if early.size < 3:
        raise ValueError(f"force_window ({force_window!r} s) must hold at least 3 samples")
    forces = None
    if route == "direct":
        run = simulate_fopid_pulse(
            controller, params, t_final=float(t[-1]), time_step=direct_step, **pulse
        )
        t, theta, forces = run.time, np.asarray(run.outputs[2]), np.asarray(run.outputs[4])
    elif route == "oustaloup":
        loop = angle_loop_transfer_function(controller, params)
        band = (*OUSTALOUP_BAND, OUSTALOUP_ORDER)
        theta = _oustaloup(loop, t, band, pulse_force, pulse_width)
        if force:
            system = -(controller.transfer_function() * loop)
            forces = _oustaloup(system, early, band, pulse_force, pulse_width)
    else:
        theta = _angle(controller, t, params, pulse_force, pulse_width)
        if force:
            forces = _force(controller, early, params, pulse_force, pulse_width)
    for name, signal in (("angle", theta), ("force", forces)):
        if signal is not None and not np.all(np.isfinite(signal)):
            raise ValueError(f"{controller.name}: the {name} is not finite on the grid")
    peak, t_peak = _refined_extreme(t, theta)
    low, _ = _refined_extreme(t, -theta)
    criteria = integral_criteria(t, -theta)
    peak_force = float(np.max(np.abs(forces))) if force else None
    return PulseMetrics(
        controller=controller,
        stable=angle_loop_transfer_function(controller, params).is_stable(),
        peak=peak,
        t_peak=t_peak,
        undershoot=max(0.0, low),
        rise_time=rise_time(t, theta),
        settling_time=window_settling_time(t, theta),
        iae=criteria["iae"],
        ise=criteria["ise"],
        itae=criteria["itae"],
        peak_force=peak_force,
        t_final=float(t[-1]),
        time=t,
        theta=theta,
        route=route,
    )
