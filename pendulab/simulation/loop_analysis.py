"""Linear analysis of a loop: the exact sampled closed loop, its stability, its Bode crossings.

The crossings are every gain and phase crossing of the loop's Bode plot.

:func:`discrete_loop` is the linear model of
:func:`pendulab.simulation.sampled_loop.simulate_sampled_loop`;
:func:`loop_crossings` finds *all* gain and phase crossovers of a loop gain
with a dead time, where :func:`control.stability_margins` reports only the
smallest margins and cannot include the delay.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.optimize import brentq

from ..delay import frequency_response
from ..signals import level_crossings

__all__ = [
    "MARGINAL_TOLERANCE",
    "DEFAULT_FREQUENCIES",
    "discrete_loop",
    "discrete_loop_poles",
    "loop_stability",
    "loop_is_stable",
    "LoopCrossings",
    "loop_crossings",
    "root_locus_asymptotes",
]

#: Poles within this distance of the unit circle count as on it (marginal).
MARGINAL_TOLERANCE = 1e-6

#: Default frequency grid of :func:`loop_crossings` (rad/s): it brackets the
#: crossings, which are then solved for exactly.
DEFAULT_FREQUENCIES = np.logspace(-2, 3, 20001)


def _discrete_parts(plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int):
    Ts = controller.dt
    if Ts is None or Ts is True or Ts == 0:
        raise ValueError(
            "the controller must be a discrete-time transfer function with a sample time"
        )
    plant_d = ct.sample_system(ct.ss(plant), Ts, method="zoh")
    delay = (
        ct.ss(ct.tf([1.0], [1.0] + [0.0] * dead_time_samples, Ts)) if dead_time_samples else None
    )
    return plant_d, delay


def discrete_loop(
    plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0
) -> ct.StateSpace:
    """Discrete closed loop ``T(z) = L / (1 + L)`` with ``L = G_zoh(z) z^-n C(z)``.

    ``G_zoh`` is the exact ZOH discretization of the plant at the
    controller's sample time; ``z^-n`` is the whole-sample dead time. This is
    the linear model of :func:`simulate_sampled_loop` (no saturation, no
    noise). It is built from state-space pieces, which stay accurate where
    the polynomials of a 4th-order plant sampled at 100 Hz would not.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``; its sample time ``Ts`` (s) is the
        loop's.
    dead_time_samples : int, default 0
        Dead time ``n`` between the controller and the plant (samples).

    Returns
    -------
    control.StateSpace
        The discrete closed loop from the reference to ``theta`` (rad per
        rad), with sample time ``Ts``.

    Raises
    ------
    ValueError
        If ``controller`` is not discrete-time with a sample time.
    """
    plant_d, delay = _discrete_parts(plant, controller, dead_time_samples)
    loop = plant_d * (delay * ct.ss(controller) if delay is not None else ct.ss(controller))
    return ct.feedback(loop, 1)


def discrete_loop_poles(
    plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0
) -> np.ndarray:
    """Every pole of the sampled closed loop, including cancelled ones, largest magnitude first.

    These are the eigenvalues of the closed loop's state matrix, so a
    controller pole cancelled by a plant zero (the PI integrator against the
    plant's zeros at ``z = 1``) still shows: it is a mode of the command ``u``.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``; its sample time ``Ts`` (s) is the
        loop's.
    dead_time_samples : int, default 0
        Dead time ``n`` between the controller and the plant (samples).

    Returns
    -------
    numpy.ndarray
        The closed-loop poles ``z`` (complex, dimensionless), sorted by
        decreasing magnitude.
    """
    poles = np.linalg.eigvals(np.asarray(discrete_loop(plant, controller, dead_time_samples).A))
    return poles[np.argsort(-np.abs(poles))]


def loop_stability(
    plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0
) -> str:
    """``"stable"``, ``"marginally stable"`` or ``"unstable"``, from :func:`discrete_loop_poles`.

    Marginal means the largest pole magnitude is 1 within
    :data:`MARGINAL_TOLERANCE`: a mode that neither grows nor decays, such as
    the PI integrator that the plant's zeros at the origin hide from ``theta``.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``; its sample time ``Ts`` (s) is the
        loop's.
    dead_time_samples : int, default 0
        Dead time ``n`` between the controller and the plant (samples).

    Returns
    -------
    str
        ``"stable"``, ``"marginally stable"`` or ``"unstable"``.
    """
    largest = float(np.max(np.abs(discrete_loop_poles(plant, controller, dead_time_samples))))
    if largest < 1.0 - MARGINAL_TOLERANCE:
        return "stable"
    if largest <= 1.0 + MARGINAL_TOLERANCE:
        return "marginally stable"
    return "unstable"


def loop_is_stable(
    plant: ct.LTI, controller: ct.TransferFunction, dead_time_samples: int = 0
) -> bool:
    """True if every closed-loop pole lies strictly inside the unit circle.

    See :func:`loop_stability`; a marginally stable loop is not stable.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``; its sample time ``Ts`` (s) is the
        loop's.
    dead_time_samples : int, default 0
        Dead time ``n`` between the controller and the plant (samples).

    Returns
    -------
    bool
        Whether :func:`loop_stability` says ``"stable"``.
    """
    return loop_stability(plant, controller, dead_time_samples) == "stable"


@dataclass(frozen=True)
class LoopCrossings:
    """Every crossing of a loop gain's Bode plot, with the margin at each.

    Attributes
    ----------
    gain_crossovers : numpy.ndarray
        Frequencies where ``|L| = 1`` (rad/s).
    phase_margins : numpy.ndarray
        ``180 + angle(L)`` at each gain crossover, wrapped to (-180, 180] (deg).
    phase_crossovers : numpy.ndarray
        Frequencies where ``angle(L) = -180 (mod 360)`` (rad/s).
    gain_margins : numpy.ndarray
        ``1 / |L|`` at each phase crossover (absolute, not dB).
    """

    gain_crossovers: np.ndarray
    phase_margins: np.ndarray
    phase_crossovers: np.ndarray
    gain_margins: np.ndarray

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``gain_crossovers`` (rad/s), ``phase_margins_deg`` (deg),
            ``phase_crossovers`` (rad/s) and ``gain_margins`` (absolute, not
            dB), each a list of floats.
        """
        return {
            "gain_crossovers": [float(w) for w in self.gain_crossovers],
            "phase_margins_deg": [float(m) for m in self.phase_margins],
            "phase_crossovers": [float(w) for w in self.phase_crossovers],
            "gain_margins": [float(m) for m in self.gain_margins],
        }


def _refine(function, brackets: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """Solve ``function(w) = 0`` exactly in the grid interval around each interpolated root."""
    roots = []
    for guess in brackets:
        i = int(np.clip(np.searchsorted(grid, guess), 1, len(grid) - 1))
        low, high = grid[i - 1], grid[i]
        f_low, f_high = function(low), function(high)
        if f_low == 0.0:
            roots.append(low)
        elif np.sign(f_low) != np.sign(f_high):
            roots.append(brentq(function, low, high, xtol=1e-12 * high, rtol=1e-14))
        else:  # not a sign change of the exact function (a wrap of the phase): keep the estimate
            roots.append(guess)
    return np.asarray(roots, dtype=float)


def loop_crossings(
    loop: ct.LTI, delay: float = 0.0, frequencies: np.ndarray | None = None
) -> LoopCrossings:
    """All gain and phase crossings of ``L(jw) e^{-jw delay}``.

    The crossings are bracketed on a frequency grid, then solved for by
    :func:`scipy.optimize.brentq` on the exact response
    (:func:`pendulab.delay.frequency_response`), so their accuracy does not
    depend on the grid's density; the grid only has to be fine enough not to
    step over a pair of crossings.

    Parameters
    ----------
    loop : control.LTI
        The loop gain ``L(s)`` without the dead time.
    delay : float
        Dead time (s).
    frequencies : array_like, optional
        Increasing grid (rad/s); default :data:`DEFAULT_FREQUENCIES`,
        0.01 to 1000 rad/s.

    Returns
    -------
    LoopCrossings
        The gain crossovers (rad/s) with their phase margins (deg), and the
        phase crossovers (rad/s) with their gain margins (absolute).
    """
    w = DEFAULT_FREQUENCIES if frequencies is None else np.asarray(frequencies, dtype=float)

    def response(f):
        return frequency_response(loop, np.atleast_1d(f), delay)

    values = response(w)
    magnitude = np.abs(values)
    phase = np.unwrap(np.angle(frequency_response(loop, w))) - w * delay
    gain_crossovers = _refine(
        lambda f: float(np.log(np.abs(response(f))[0])),
        level_crossings(w, np.log(magnitude), 0.0),
        w,
    )
    # Phase crossings of -180 deg, modulo 360: the angle of -L passes through zero.
    turns = (phase + np.pi) / (2 * np.pi)
    levels = range(int(np.floor(turns.min())), int(np.ceil(turns.max())) + 1) if len(w) else []
    guesses = np.sort(np.concatenate([level_crossings(w, turns, k) for k in levels] or [[]]))
    phase_crossovers = _refine(lambda f: float(np.angle(-response(f))[0]), guesses, w)
    pm = np.rad2deg(np.angle(-response(gain_crossovers))) if len(gain_crossovers) else np.zeros(0)
    gm = 1.0 / np.abs(response(phase_crossovers)) if len(phase_crossovers) else np.zeros(0)
    return LoopCrossings(gain_crossovers, pm, phase_crossovers, gm)


def root_locus_asymptotes(loop: ct.LTI) -> tuple[float, np.ndarray]:
    """Where the root-locus branches that leave for infinity go, for positive gains.

    With ``n`` poles and ``m`` zeros, ``n - m`` branches leave along straight
    lines through the centroid ``(sum(poles) - sum(zeros)) / (n - m)`` at the
    angles ``(2k + 1) pi / (n - m)``.

    Parameters
    ----------
    loop : control.LTI
        The open-loop transfer function ``L(s)`` of a SISO loop.

    Returns
    -------
    centroid : float
        Where the asymptotes meet the real axis (rad/s).
    angles : numpy.ndarray
        Their angles (rad), in ``[0, 2 pi)``.

    Raises
    ------
    ValueError
        If the loop is not strictly proper (no branch leaves for infinity).
    """
    poles, zeros = np.asarray(loop.poles()), np.asarray(loop.zeros())
    excess = len(poles) - len(zeros)
    if excess <= 0:
        raise ValueError("a loop with as many zeros as poles has no asymptotes")
    centroid = float(np.real(np.sum(poles) - np.sum(zeros)) / excess)
    angles = (2 * np.arange(excess) + 1) * np.pi / excess
    return centroid, angles
