"""A sampled loop with a dead time that is not a whole number of samples.

Under a zero-order hold, a dead time ``d = n Ts + f`` (``0 <= f < Ts``) splits
each held command across the sample: the plant sees the previous command for
``f`` and the current one for ``Ts - f``. That is exactly representable as a
discrete state space (the modified z-transform), so the closed-loop poles can
be followed continuously in ``d``, not only at whole samples.
"""

from __future__ import annotations

import control as ct
import numpy as np
from scipy.linalg import expm
from scipy.optimize import brentq

__all__ = [
    "discrete_delayed_plant",
    "delayed_loop_poles",
    "dominant_pole_magnitudes",
    "unstable_dead_times",
    "sampled_critical_gain",
]


def _ss_parts(plant: ct.LTI):
    system = ct.ss(plant)
    return tuple(
        np.atleast_2d(np.asarray(m, dtype=float)) for m in (system.A, system.B, system.C, system.D)
    )


def _sample_time(controller) -> float:
    Ts = controller.dt
    if Ts is None or Ts is True or Ts == 0:
        raise ValueError(
            "the controller must be a discrete-time transfer function with a sample time"
        )
    return float(Ts)


def discrete_delayed_plant(plant: ct.LTI, sample_time: float, dead_time: float) -> ct.StateSpace:
    """Exact ZOH discretization of ``G(s) e^{-s d}`` for any dead time ``d = n Ts + f``.

    Here ``n`` is whole and ``0 <= f < Ts``.

    The command ``u[k]`` computed at ``k Ts`` reaches the plant at
    ``k Ts + d``, so during ``[k Ts, (k + 1) Ts)`` the plant sees
    ``u[k - n - 1]`` for the first ``f`` seconds and ``u[k - n]`` for the
    remaining ``Ts - f``:

    ``x[k+1] = Ad x[k] + B0 u[k-n] + B1 u[k-n-1]``, with
    ``B0 = int_0^{Ts-f} e^{A s} ds B`` and
    ``B1 = e^{A (Ts-f)} int_0^f e^{A s} ds B``

    (the modified z-transform, as a state augmentation with the past
    commands). At ``f = 0`` it is the ZOH plant with ``z^-n``.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, one input (rad) and one output (rad).
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time : float
        Dead time ``d >= 0`` (s), not necessarily a whole number of samples.

    Returns
    -------
    control.StateSpace
        Discrete plant from ``u[k]`` to ``theta[k]`` (rad per rad), sample time
        ``Ts``; its state is the plant's followed by ``u[k-1], ..., u[k-m]``.
    """
    Ts = float(sample_time)
    if not Ts > 0 or dead_time < 0:
        raise ValueError(f"need Ts > 0 and dead_time >= 0, got {Ts:g} and {dead_time:g} s")
    A, B, C, D = _ss_parts(plant)
    if B.shape[1] != 1 or C.shape[0] != 1:
        raise ValueError("the plant must have one input and one output")
    return ct.ss(*_delayed_plant_matrices(A, B, C, D, Ts, dead_time), Ts)


def _delayed_plant_matrices(A, B, C, D, Ts: float, dead_time: float):
    """The matrices of :func:`discrete_delayed_plant` (validated plant, Ts > 0, d >= 0)."""
    whole = int(np.floor(dead_time / Ts + 1e-9))
    fraction = dead_time - whole * Ts
    if fraction <= 1e-9 * Ts:
        fraction = 0.0
    nx = A.shape[0]

    def phi_gamma(t):
        augmented = np.zeros((nx + 1, nx + 1))
        augmented[:nx, :nx], augmented[:nx, nx:] = A * t, B * t
        exponential = expm(augmented)
        return exponential[:nx, :nx], exponential[:nx, nx:]

    Ad, _ = phi_gamma(Ts)
    phi_late, B0 = phi_gamma(Ts - fraction)
    B1 = phi_late @ phi_gamma(fraction)[1] if fraction else np.zeros((nx, 1))
    m = whole + (1 if fraction else 0)  # past commands held in the state
    size = nx + m

    def column(lag):  # where u[k - lag] sits in [state, input]
        return size if lag == 0 else nx + lag - 1

    AB, CD = np.zeros((size, size + 1)), np.zeros((1, size + 1))
    AB[:nx, :nx], CD[0, :nx] = Ad, C[0]
    AB[:nx, column(whole)] += B0[:, 0]
    if fraction:
        AB[:nx, column(whole + 1)] += B1[:, 0]
    CD[0, column(m)] += D[0, 0]  # the command the plant sees at t = k Ts is u[k - m]
    for j in range(m):
        AB[nx + j, column(j)] = 1.0  # the next u[k-j-1] is the present u[k-j]
    return AB[:, :size], AB[:, size:], CD[:, :size], CD[:, size:]


def delayed_loop_poles(
    plant: ct.LTI, controller: ct.TransferFunction, dead_time: float
) -> np.ndarray:
    """Every pole of the sampled closed loop with a dead time in seconds, largest magnitude first.

    :func:`discrete_loop_poles` with :func:`discrete_delayed_plant`: the dead
    time need not be whole samples; at ``n Ts`` the two agree.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``; its sample time ``Ts`` (s) is the
        loop's.
    dead_time : float
        Dead time between the controller and the plant (s).

    Returns
    -------
    numpy.ndarray
        The closed-loop poles ``z`` (complex, dimensionless), sorted by
        decreasing magnitude.
    """
    Ts = _sample_time(controller)
    loop = discrete_delayed_plant(plant, Ts, dead_time) * ct.ss(controller)
    poles = np.linalg.eigvals(np.asarray(ct.feedback(loop, 1).A))
    return poles[np.argsort(-np.abs(poles))]


def dominant_pole_magnitudes(
    plant: ct.LTI, controller: ct.TransferFunction, dead_times
) -> np.ndarray:
    """Largest closed-loop pole magnitude ``|z|`` of the sampled loop, for each dead time.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``; its sample time ``Ts`` (s) is the
        loop's.
    dead_times : array_like
        Dead times (s), whole or fractional numbers of samples.

    Returns
    -------
    numpy.ndarray
        ``max |z|`` for each dead time (dimensionless; above 1: unstable).
    """
    Ts = _sample_time(controller)
    parts = _ss_parts(plant)  # converted once for the whole grid
    feedback_part = ct.ss(controller)
    magnitudes = []
    for d in np.atleast_1d(dead_times):
        if d < 0:
            raise ValueError(f"need dead_time >= 0, got {d:g} s")
        loop = ct.ss(*_delayed_plant_matrices(*parts, Ts, float(d)), Ts) * feedback_part
        magnitudes.append(float(np.max(np.abs(np.linalg.eigvals(ct.feedback(loop, 1).A)))))
    return np.array(magnitudes)


def unstable_dead_times(
    plant: ct.LTI, controller: ct.TransferFunction, dead_times, magnitudes=None
) -> np.ndarray:
    """The intervals of dead time over which the sampled loop is unstable.

    Each sign change of ``max |z| - 1`` on the grid is solved for by
    :func:`scipy.optimize.brentq`; an interval is cut at the grid's ends.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``; its sample time ``Ts`` (s) is the
        loop's.
    dead_times : array_like
        Increasing grid of dead times (s), fine enough not to step over a
        whole interval.
    magnitudes : array_like, optional
        :func:`dominant_pole_magnitudes` of this loop on this grid, if already
        computed (dimensionless); computed here otherwise.

    Returns
    -------
    numpy.ndarray
        Shape ``(k, 2)``: start and end of each unstable interval (s).
    """
    grid = np.asarray(dead_times, dtype=float)
    if magnitudes is None:
        magnitudes = dominant_pole_magnitudes(plant, controller, grid)
    excess = np.asarray(magnitudes, dtype=float) - 1.0
    if excess.shape != grid.shape:
        raise ValueError(f"magnitudes has shape {excess.shape}, the grid {grid.shape}")

    def f(d):
        return float(np.abs(delayed_loop_poles(plant, controller, d)[0])) - 1.0

    edges = []
    for i in np.flatnonzero(np.sign(excess[:-1]) != np.sign(excess[1:])):
        edges.append(brentq(f, grid[i], grid[i + 1], xtol=1e-12, rtol=1e-12))
    if excess[0] > 0:
        edges.insert(0, grid[0])
    if excess[-1] > 0:
        edges.append(grid[-1])
    return np.asarray(edges, dtype=float).reshape(-1, 2)


def sampled_critical_gain(
    plant: ct.LTI,
    controller: ct.TransferFunction,
    dead_time: float = 0.0,
    gains=None,
) -> float:
    """Smallest factor ``k`` at which the sampled loop with ``k C(z)`` loses stability.

    The first sign change of ``max |z| - 1`` over ``gains`` is solved for by
    :func:`scipy.optimize.brentq`.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to the
        measured angle ``theta`` (rad).
    controller : control.TransferFunction
        Discrete-time controller ``C(z)``, e.g. a proportional gain of the
        right sign; its sample time ``Ts`` (s) is the loop's.
    dead_time : float, default 0.0
        Dead time between the controller and the plant (s).
    gains : array_like, optional
        Increasing positive factors to scan (dimensionless); default 400
        points from 0.01 to 100, log-spaced.

    Returns
    -------
    float
        The critical factor (dimensionless), NaN if the loop is already
        unstable at the first factor, infinite if it stays stable up to the
        last.
    """
    grid = np.geomspace(1e-2, 1e2, 400) if gains is None else np.asarray(gains, dtype=float)

    def excess(k):
        return float(np.abs(delayed_loop_poles(plant, k * controller, dead_time)[0])) - 1.0

    if excess(grid[0]) > 0:
        return float("nan")
    for low, high in zip(grid[:-1], grid[1:], strict=True):
        if excess(high) > 0:
            return float(brentq(excess, low, high, xtol=1e-12, rtol=1e-12))
    return float("inf")
