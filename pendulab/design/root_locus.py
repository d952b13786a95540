"""Root-locus PID design: place the two controller zeros, then pick the gain.

A PID with an ideal derivative has one pole at the origin and two zeros,

    C(s) = K (s - z1)(s - z2) / s = kp + ki / s + kd s,

with ``kd = K``, ``kp = -K (z1 + z2)`` and ``ki = K z1 z2`` (``form="zpk"``,
the root-locus gain ``K``). MATLAB's Control System Designer displays the same
controller in time-constant form,

    C(s) = k (1 + T1 s)(1 + T2 s) / s,    T = -1/z,

whose gain ``k = K z1 z2`` is the integral gain ``ki`` (``form="time_constant"``).

With the zeros placed, the closed-loop poles are the roots of
``1 + K L0(s) = 0`` for the unit-gain loop ``L0(s) = P(s)(s - z1)(s - z2)/s``.
A point ``s0`` lies on the (positive-gain) locus when the angle condition
``arg L0(s0) = 180°`` holds; the gain that puts a pole there is then
``K = 1 / |L0(s0)|`` (the magnitude condition). For a target that is not on
the locus, :func:`closest_gain` finds the gain whose closed-loop poles come
nearest. The roots come from :func:`control.root_locus_map`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.optimize import minimize_scalar

__all__ = [
    "FORMS",
    "pid_gains",
    "pid_transfer_function",
    "pid_zeros",
    "zeros_from_time_constants",
    "locus_open_loop",
    "angle_deficit",
    "magnitude_gain",
    "closed_loop_poles",
    "ClosestGain",
    "closest_gain",
]

#: How the gain of a zero-placed PID is given: the root-locus gain ``K`` of
#: ``K (s - z1)(s - z2)/s``, or MATLAB's time-constant gain ``k`` of
#: ``k (1 + T1 s)(1 + T2 s)/s``.
FORMS = ("zpk", "time_constant")


def _zeros(zeros) -> np.ndarray:
    z = np.atleast_1d(np.asarray(zeros, dtype=complex))
    if z.shape != (2,):
        raise ValueError(f"a PID has exactly two zeros, got {z.size}")
    if not np.all(np.isfinite(z)):
        raise ValueError(f"the zeros must be finite, got {zeros!r}")
    if np.any(z == 0):
        raise ValueError("a zero at the origin would cancel the integrator; move it")
    if abs(z[0].imag + z[1].imag) > 1e-12 * max(1.0, abs(z[0])) or (
        z[0].imag != 0 and abs(z[0].real - z[1].real) > 1e-12 * max(1.0, abs(z[0]))
    ):
        raise ValueError(f"the zeros must be real or a complex-conjugate pair, got {zeros!r}")
    return z


def _finite(value, name: str) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def _root_locus_gain(zeros: np.ndarray, gain: float, form: str) -> float:
    if form not in FORMS:
        raise ValueError(f"unknown form {form!r}; expected one of {', '.join(FORMS)}")
    gain = _finite(gain, "gain")
    if form == "time_constant":
        return gain / float(np.real(zeros[0] * zeros[1]))
    return gain


def pid_gains(zeros, gain: float, form: str = "zpk") -> tuple[float, float, float]:
    """The parallel gains ``(kp, ki, kd)`` of the PID with these zeros and this gain.

    Parameters
    ----------
    zeros : sequence of two floats or complex
        The controller zeros ``z1, z2`` (rad/s): real, or a conjugate pair.
    gain : float
        The controller gain: the root-locus gain ``K`` of ``K (s - z1)(s - z2)/s``
        (``form="zpk"``) or the time-constant gain ``k`` of
        ``k (1 - s/z1)(1 - s/z2)/s`` (``form="time_constant"``); for the
        cart-pole, N/rad (times s for ``K``).
    form : {"zpk", "time_constant"}, default "zpk"
        Which gain ``gain`` is (see :data:`FORMS`).

    Returns
    -------
    kp : float
        Proportional gain (N/rad for the cart-pole).
    ki : float
        Integral gain (N/(rad·s)).
    kd : float
        Derivative gain (N·s/rad).

    Raises
    ------
    ValueError
        If there are not two finite zeros (real or a conjugate pair, none at
        the origin), the gain is not finite or the form is unknown.
    """
    z = _zeros(zeros)
    K = _root_locus_gain(z, gain, form)
    return (
        float(-K * np.real(z[0] + z[1])),
        float(K * np.real(z[0] * z[1])),
        float(K),
    )


def pid_transfer_function(zeros, gain: float, form: str = "zpk") -> ct.TransferFunction:
    """``C(s) = K (s - z1)(s - z2)/s``, improper (an ideal derivative).

    Parameters
    ----------
    zeros : sequence of two floats or complex
        The controller zeros (rad/s).
    gain : float
        The gain, as :func:`pid_gains` takes it.
    form : {"zpk", "time_constant"}, default "zpk"
        Which gain ``gain`` is.

    Returns
    -------
    control.TransferFunction
        ``(kd s^2 + kp s + ki)/s`` from the error (rad) to the command (N for
        the cart-pole).
    """
    kp, ki, kd = pid_gains(zeros, gain, form)
    return ct.tf([kd, kp, ki], [1.0, 0.0], inputs="e", outputs="u", name="PID")


def pid_zeros(kp: float, ki: float, kd: float) -> np.ndarray:
    """The zeros a set of parallel PID gains places: the roots of ``kd s^2 + kp s + ki``.

    Parameters
    ----------
    kp : float
        Proportional gain.
    ki : float
        Integral gain (per s).
    kd : float
        Derivative gain (s), not zero.

    Returns
    -------
    numpy.ndarray
        The two zeros (rad/s, complex), sorted by real part, then imaginary.

    Raises
    ------
    ValueError
        If a gain is not finite or ``kd`` is zero (a PI has one zero).
    """
    kp, ki, kd = (_finite(v, n) for v, n in ((kp, "kp"), (ki, "ki"), (kd, "kd")))
    if kd == 0:
        raise ValueError("kd must be non-zero: without a derivative the controller has one zero")
    return np.sort_complex(np.roots([kd, kp, ki]).astype(complex))


def zeros_from_time_constants(time_constants) -> tuple[float, ...]:
    """The zeros ``-1/T`` of the factors ``(1 + T s)``.

    Parameters
    ----------
    time_constants : sequence of float
        Time constants ``T`` (s), non-zero and finite.

    Returns
    -------
    tuple of float
        The zeros (rad/s), in the same order.

    Raises
    ------
    ValueError
        If a time constant is zero or not finite.
    """
    zeros = []
    for T in np.atleast_1d(np.asarray(time_constants, dtype=float)):
        if not math.isfinite(T) or T == 0:
            raise ValueError(f"time constants must be finite and non-zero, got {T!r}")
        zeros.append(-1.0 / float(T))
    return tuple(zeros)


def _check_plant(plant: ct.LTI) -> ct.TransferFunction:
    if not isinstance(plant, ct.LTI) or not plant.issiso():
        raise ValueError("the plant must be a single-input single-output LTI system")
    if not plant.isctime():
        raise ValueError("the plant must be continuous-time")
    return ct.tf(plant)


def locus_open_loop(plant: ct.LTI, zeros) -> ct.TransferFunction:
    """The unit-gain loop ``L0(s) = P(s) (s - z1)(s - z2) / s`` whose root locus is the design.

    Pole-zero pairs that cancel (such as a plant zero at the origin against the
    integrator) are removed with :func:`control.minreal`.

    Parameters
    ----------
    plant : control.LTI
        The continuous SISO plant ``P(s)`` (e.g. rad/N).
    zeros : sequence of two floats or complex
        The controller zeros (rad/s).

    Returns
    -------
    control.TransferFunction
        ``L0(s)``; the closed-loop poles for a gain ``K`` are the roots of
        ``1 + K L0(s)``.
    """
    P = _check_plant(plant)
    z = _zeros(zeros)
    shape = ct.tf(np.real(np.poly(z)), [1.0, 0.0])
    return ct.minreal(P * shape, verbose=False)


def _point(point) -> complex:
    point = complex(point)
    if not (math.isfinite(point.real) and math.isfinite(point.imag)):
        raise ValueError(f"the point must be finite, got {point!r}")
    return point


def angle_deficit(open_loop: ct.LTI, point) -> float:
    """How far a point is from the root locus in angle: ``180° - arg L0(s0)``, wrapped.

    Zero when the point satisfies the angle condition (lies on the
    positive-gain locus); otherwise the phase a compensator would have to add
    there.

    Parameters
    ----------
    open_loop : control.LTI
        The unit-gain loop ``L0(s)`` (see :func:`locus_open_loop`).
    point : complex
        The candidate closed-loop pole ``s0`` (rad/s).

    Returns
    -------
    float
        The deficit in degrees, in ``(-180, 180]``.
    """
    value = complex(ct.tf(open_loop)(_point(point)))
    deficit = (180.0 - math.degrees(math.atan2(value.imag, value.real)) + 180.0) % 360.0 - 180.0
    return 180.0 if deficit == -180.0 else float(deficit)


def magnitude_gain(open_loop: ct.LTI, point) -> float:
    """The magnitude condition: the gain ``K = 1 / |L0(s0)|`` that a pole at ``s0`` needs.

    Meaningful only where the angle condition holds (see :func:`angle_deficit`).

    Parameters
    ----------
    open_loop : control.LTI
        The unit-gain loop ``L0(s)``.
    point : complex
        The point ``s0`` (rad/s).

    Returns
    -------
    float
        ``1 / |L0(s0)|`` (the inverse unit of ``L0``); ``inf`` at a zero of ``L0``.
    """
    value = abs(complex(ct.tf(open_loop)(_point(point))))
    return float("inf") if value == 0 else 1.0 / value


def closed_loop_poles(open_loop: ct.LTI, gain: float) -> np.ndarray:
    """The roots of ``1 + K L0(s)``, by :func:`control.root_locus_map`.

    Parameters
    ----------
    open_loop : control.LTI
        The unit-gain loop ``L0(s)``.
    gain : float
        The root-locus gain ``K``.

    Returns
    -------
    numpy.ndarray
        The closed-loop poles (rad/s, complex), sorted by real part, then imaginary.
    """
    gain = _finite(gain, "gain")
    loci = ct.root_locus_map(ct.tf(open_loop), [gain]).loci
    return np.sort_complex(np.asarray(loci[0], dtype=complex))


@dataclass(frozen=True)
class ClosestGain:
    """The gain whose closed-loop poles come nearest a target, and where they are.

    Attributes
    ----------
    gain : float
        The root-locus gain ``K``.
    pole : complex
        The closed-loop pole nearest the target (rad/s), in the target's half-plane.
    distance : float
        ``|pole - target|`` (rad/s); zero if the target lies on the locus.
    poles : numpy.ndarray
        All closed-loop poles at ``gain`` (rad/s), sorted.
    """

    gain: float
    pole: complex
    distance: float
    poles: np.ndarray

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``gain``, ``pole`` as ``[re, im]`` (rad/s), ``distance`` (rad/s) and
            ``poles`` as ``[re, im]`` pairs.
        """
        return {
            "gain": self.gain,
            "pole": [float(self.pole.real), float(self.pole.imag)],
            "distance": self.distance,
            "poles": [[float(p.real), float(p.imag)] for p in self.poles],
        }


def closest_gain(open_loop: ct.LTI, target, gains=None) -> ClosestGain:
    """The gain that puts a closed-loop pole closest to ``target``.

    The distance from the target to the nearest closed-loop pole is evaluated
    on a grid of gains with :func:`control.root_locus_map`, then minimized by
    :func:`scipy.optimize.minimize_scalar` (bounded, in ``log K``) between the
    grid's neighbours of the best gain.

    Parameters
    ----------
    open_loop : control.LTI
        The unit-gain loop ``L0(s)``.
    target : complex
        The desired closed-loop pole (rad/s).
    gains : array_like, optional
        Positive, increasing gains to search; default 1201 gains spaced
        logarithmically over six decades around :func:`magnitude_gain` at the
        target.

    Returns
    -------
    ClosestGain
        The gain, the nearest pole, the distance and all the poles.

    Raises
    ------
    ValueError
        If the gains are not positive, finite and increasing.
    """
    target = _point(target)
    L0 = ct.tf(open_loop)
    if gains is None:
        centre = magnitude_gain(L0, target)
        if not math.isfinite(centre) or centre == 0:
            centre = 1.0
        gains = np.geomspace(centre * 1e-3, centre * 1e3, 1201)
    gains = np.asarray(gains, dtype=float)
    if gains.ndim != 1 or len(gains) < 2:
        raise ValueError("gains must be a 1-D array of at least two gains")
    if not np.all(np.isfinite(gains)) or np.any(gains <= 0) or np.any(np.diff(gains) <= 0):
        raise ValueError("gains must be positive, finite and increasing")

    def distances(K: np.ndarray) -> np.ndarray:
        loci = np.asarray(ct.root_locus_map(L0, K).loci, dtype=complex)
        return np.abs(loci - target).min(axis=1)

    grid = distances(gains)
    best = int(np.argmin(grid))
    low, high = gains[max(best - 1, 0)], gains[min(best + 1, len(gains) - 1)]
    found = minimize_scalar(
        lambda u: float(distances(np.array([math.exp(u)]))[0]),
        bounds=(math.log(low), math.log(high)),
        method="bounded",
        options={"xatol": 1e-10},
    )
    gain = float(math.exp(found.x)) if found.fun <= grid[best] else float(gains[best])
    poles = closed_loop_poles(L0, gain)
    nearest = poles[int(np.argmin(np.abs(poles - target)))]
    return ClosestGain(gain, complex(nearest), float(abs(nearest - target)), poles)
