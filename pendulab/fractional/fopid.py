"""The fractional-order PID controller C(s) = Kp + Ki s^{−λ} + Kd s^{μ}.

:class:`FOPID` is used three ways:

* as a :class:`~pendulab.fractional.transfer_function.FractionalTF`, for
  exact frequency analysis (:meth:`FOPID.transfer_function`,
  :meth:`FOPID.frequency_response`);
* through the operators it applies, for the closed-loop time solver: the
  integral term is I^λ e and the derivative term, for a signal at rest at
  t = 0, is D^μ e = I^{n−μ} e^{(n)} with n = ⌈μ⌉, both fractional integrals
  that :class:`ProductTrapezoid` evaluates sample by sample;
* as a discrete-time implementation for a microcontroller,
  :class:`DiscreteFOPID`: Grünwald–Letnikov sums with an optional short
  memory, one multiply–accumulate per remembered sample.

With λ = μ = 1 it is the integer PID ``Kp + Ki/s + Kd s``
(:meth:`FOPID.to_pid`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.special import gamma as gamma_function

from ..controllers import PID
from .operators import grunwald_letnikov_weights
from .transfer_function import FractionalTF

__all__ = ["FOPID", "DiscreteFOPID", "ProductTrapezoid", "L1Derivative"]


def _finite(value, name: str) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"FOPID: {name} must be a number, got {value!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"FOPID: {name} must be finite, got {value!r}")
    return value


@dataclass(frozen=True)
class FOPID:
    """C(s) = kp + ki s^{−lam} + kd s^{mu}, on the error e (rad) to the force (N).

    Attributes
    ----------
    kp : float
        Proportional gain (N/rad).
    ki : float
        Integral gain (N/(rad·s^lam)).
    kd : float
        Derivative gain (N·s^mu/rad).
    lam : float, default 1
        Order of the integral, 0 ≤ λ ≤ 2 (λ = 1: the integer integral).
    mu : float, default 1
        Order of the derivative, 0 ≤ μ ≤ 2 (μ = 1: the integer derivative).
    """

    kp: float
    ki: float
    kd: float
    lam: float = 1.0
    mu: float = 1.0

    def __post_init__(self):
        for name in ("kp", "ki", "kd", "lam", "mu"):
            object.__setattr__(self, name, _finite(getattr(self, name), name))
        for name in ("lam", "mu"):
            if not 0 <= getattr(self, name) <= 2:
                raise ValueError(f"FOPID: {name} must be in [0, 2], got {getattr(self, name)!r}")

    @property
    def is_integer(self) -> bool:
        """Whether both orders are integers (an integer-order PID)."""
        return float(self.lam).is_integer() and float(self.mu).is_integer()

    @property
    def name(self) -> str:
        """A label: ``"PID 150/260/21"`` or ``"FOPID 150/260/21, λ = 0.35, μ = 1.1"``."""
        gains = "/".join(f"{g:g}" for g in (self.kp, self.ki, self.kd))
        if self.lam == 1 and self.mu == 1:
            return f"PID {gains}"
        return f"FOPID {gains}, λ = {self.lam:g}, μ = {self.mu:g}"

    def transfer_function(self) -> FractionalTF:
        """C(s) = (kp s^λ + ki + kd s^{λ+μ}) / s^λ, exactly.

        Returns
        -------
        FractionalTF
            The controller.
        """
        num = [(self.kp, self.lam), (self.ki, 0.0), (self.kd, self.lam + self.mu)]
        return FractionalTF(num, [(1.0, self.lam)])

    def frequency_response(self, omega) -> ct.FrequencyResponseData:
        """The exact C(jω).

        Parameters
        ----------
        omega : array_like
            Frequencies (rad/s), positive.

        Returns
        -------
        control.FrequencyResponseData
            C(jω) (N/rad).
        """
        return self.transfer_function().frequency_response(omega)

    def to_pid(self, filter_frequency: float | None = None) -> PID:
        """The integer-order PID this is when λ = μ = 1.

        Parameters
        ----------
        filter_frequency : float, optional
            Derivative filter N (rad/s): ``kd s N/(s + N)``, i.e. the time
            constant 1/N of :class:`pendulab.controllers.PID`.

        Returns
        -------
        PID
            ``PID(kp, ki, kd)``.

        Raises
        ------
        ValueError
            If λ or μ is not 1.
        """
        if self.lam != 1 or self.mu != 1:
            raise ValueError(f"FOPID: only λ = μ = 1 is a PID, got λ = {self.lam}, μ = {self.mu}")
        n = None if filter_frequency is None else _finite(filter_frequency, "filter_frequency")
        tf = 0.0 if n is None else 1.0 / n
        return PID(kp=self.kp, ki=self.ki, kd=self.kd, derivative_filter=tf)

    def implementation(self, sample_time: float, memory: float | None = None) -> DiscreteFOPID:
        """The controller as a microcontroller would run it (Grünwald–Letnikov sums).

        Parameters
        ----------
        sample_time : float
            Sample time h (s).
        memory : float, optional
            Short-memory length L (s): only the last L/h samples are kept.

        Returns
        -------
        DiscreteFOPID
            Call ``update(e)`` once per sample.
        """
        return DiscreteFOPID(self, sample_time, memory)


class DiscreteFOPID:
    """u_k = kp e_k + ki h^λ Σ w_j^{(−λ)} e_{k−j} + kd h^{−μ} Σ w_j^{(μ)} e_{k−j}.

    Grünwald–Letnikov weights (first order in h; λ = μ = 1 gives the
    rectangle rule and the backward difference). With a short memory of
    M = L/h samples each update costs 2M multiply–accumulates and the
    controller stores M past errors: the trade-off between memory and
    accuracy that a microcontroller faces.

    Parameters
    ----------
    controller : FOPID
        The controller.
    sample_time : float
        Sample time h (s), positive.
    memory : float, optional
        Short-memory length L (s), at least one sample; None keeps everything.
    """

    def __init__(self, controller: FOPID, sample_time: float, memory: float | None = None):
        h = _finite(sample_time, "sample_time")
        if h <= 0:
            raise ValueError(f"DiscreteFOPID: sample_time must be positive (s), got {h!r}")
        self.controller = controller
        self.sample_time = h
        self.memory_samples = None
        if memory is not None:
            memory = _finite(memory, "memory")
            if memory < h:
                raise ValueError(f"DiscreteFOPID: memory must be >= one sample ({h:g} s)")
            self.memory_samples = int(round(memory / h))
        self.reset()

    def reset(self) -> None:
        """Forget the past errors."""
        self._errors = np.zeros(1024)
        self._count = 0
        self._weights_i = np.zeros(0)
        self._weights_d = np.zeros(0)

    def _weights(self, n: int) -> None:
        if self._weights_i.size >= n:
            return
        size = max(n, 2 * self._weights_i.size, 1024)
        if self.memory_samples is not None:
            size = min(size, self.memory_samples)
        c, h = self.controller, self.sample_time
        self._weights_i = grunwald_letnikov_weights(-c.lam, size) * h**c.lam
        self._weights_d = grunwald_letnikov_weights(c.mu, size) * h ** (-c.mu)

    def update(self, error: float) -> float:
        """The command for this sample's error.

        Parameters
        ----------
        error : float
            e_k (rad).

        Returns
        -------
        float
            u_k (N).
        """
        if self._count == self._errors.size:
            self._errors = np.concatenate([self._errors, np.zeros(self._errors.size)])
        self._errors[self._count] = error
        self._count += 1
        n = self._count if self.memory_samples is None else min(self._count, self.memory_samples)
        self._weights(n)
        recent = self._errors[self._count - n : self._count][::-1]  # e_k, e_{k-1}, ...
        c = self.controller
        integral = float(self._weights_i[:n] @ recent)
        derivative = float(self._weights_d[:n] @ recent)
        return c.kp * error + c.ki * integral + c.kd * derivative


class ProductTrapezoid:
    """Sample-by-sample I^γ f(t_k) by the product trapezoidal rule (exact for piecewise-linear f).

    I^γ f(t_k) = h^γ/Γ(γ+2) [a_k f_0 + Σ_{j=1}^{k} c_{k−j} f_j], with c_0 = 1,
    c_m = (m+1)^{γ+1} − 2 m^{γ+1} + (m−1)^{γ+1} and the end weight
    a_k = (k−1)^{γ+1} − (k−γ−1) k^γ (Diethelm's weights): second order for
    smooth f. γ = 0 is the identity.

    Parameters
    ----------
    order : float
        γ ≥ 0.
    sample_time : float
        h (s).
    samples : int
        The largest k + 1 that will be asked for.
    """

    def __init__(self, order: float, sample_time: float, samples: int):
        self.order = float(order)
        self.sample_time = float(sample_time)
        g = self.order
        m = np.arange(samples, dtype=float)
        if g == 0:
            self.scale = 1.0
            self.weights = np.zeros(samples)
            self.weights[0] = 1.0
            self.end = np.zeros(samples)
            return
        a = g + 1
        self.scale = self.sample_time**g / gamma_function(g + 2)
        weights = np.empty(samples)
        weights[0] = 1.0
        weights[1:] = (m[1:] + 1) ** a - 2 * m[1:] ** a + (m[1:] - 1) ** a
        self.weights = weights
        end = np.zeros(samples)
        end[1:] = (m[1:] - 1) ** a - (m[1:] - a) * m[1:] ** g
        self.end = end

    @property
    def current_weight(self) -> float:
        """The factor of f_k in I^γ f(t_k) for k ≥ 1 (h^γ/Γ(γ+2); 1 for γ = 0)."""
        return float(self.scale * self.weights[0])

    def history(self, f: np.ndarray, k: int, memory: int | None = None) -> float:
        """I^γ f(t_k) without its f_k term, from the samples f_0 … f_{k−1}.

        Parameters
        ----------
        f : numpy.ndarray
            Samples, at least k of them (f_k itself is not read).
        k : int
            The time index, k ≥ 1.
        memory : int, optional
            Keep only the last ``memory`` samples (short memory).

        Returns
        -------
        float
            The history part.
        """
        if self.order == 0 or k == 0:
            return 0.0
        first = 1 if memory is None else max(1, k - memory + 1)
        total = float(self.weights[k - first : 0 : -1] @ f[first:k]) if k > first else 0.0
        if first == 1:
            total += self.end[k] * f[0]
        return self.scale * total


class L1Derivative:
    """Sample-by-sample Caputo derivative D^β f(t_k), 0 < β < 1, by the L1 scheme.

    D^β f(t_k) = h^{−β}/Γ(2−β) Σ_{j=0}^{k−1} b_j (f_{k−j} − f_{k−j−1}),
    b_j = (j+1)^{1−β} − j^{1−β}: exact for piecewise-linear f, of order 2 − β
    for smooth f (``tests/fractional/test_fopid.py`` measures it).

    Parameters
    ----------
    order : float
        β, 0 < β < 1.
    sample_time : float
        h (s).
    samples : int
        The largest k + 1 that will be asked for.
    """

    def __init__(self, order: float, sample_time: float, samples: int):
        beta = float(order)
        if not 0 < beta < 1:
            raise ValueError(f"L1Derivative: order must be in (0, 1), got {order!r}")
        self.order = beta
        self.sample_time = float(sample_time)
        j = np.arange(samples, dtype=float)
        self.b = (j + 1) ** (1 - beta) - j ** (1 - beta)
        self.e = np.zeros(samples)
        self.e[1:] = self.b[1:] - self.b[:-1]
        self.scale = self.sample_time ** (-beta) / gamma_function(2 - beta)

    @property
    def current_weight(self) -> float:
        """The factor of f_k in D^β f(t_k), k ≥ 1."""
        return float(self.scale * self.b[0])

    def history(self, f: np.ndarray, k: int, memory: int | None = None) -> float:
        """D^β f(t_k) without its f_k term, from f_0 … f_{k−1}.

        Parameters
        ----------
        f : numpy.ndarray
            Samples, at least k of them.
        k : int
            The time index, k ≥ 1.
        memory : int, optional
            Keep only the last ``memory`` samples (short memory).

        Returns
        -------
        float
            The history part.
        """
        if k == 0:
            return 0.0
        first = 1 if memory is None else max(1, k - memory + 1)
        total = float(self.e[k - first : 0 : -1] @ f[first:k]) if k > first else 0.0
        if first == 1:
            total -= self.b[k - 1] * f[0]
        return self.scale * total
