"""Sums of delayed power functions, and their exact fractional derivatives and integrals.

A :class:`PowerSum` is

    f(t) = Σ_j c_j (t − τ_j)₊^{ν_j} / Γ(ν_j + 1),   ν_j > −1, τ_j ≥ 0,

with (t − τ)₊^ν = 0 for t < τ. Its Laplace transform is Σ_j c_j e^{−τ_j s} s^{−ν_j − 1},
so the Riemann–Liouville differintegral of order q (lower terminal 0; q > 0 a
derivative, q < 0 an integral) only lowers every exponent by q:

    D^q [(t − τ)₊^ν / Γ(ν + 1)] = (t − τ)₊^{ν − q} / Γ(ν − q + 1).

Steps (ν = 0), ramps (ν = 1), the square and trapezoidal error signals of the
thesis' §6.1 and the monomials t^p of §4 are all power sums, which gives every
operator of the chapter in closed form: Riemann–Liouville, Caputo (the
Riemann–Liouville derivative less its initial-value terms), the conformable
derivative t^{1−α} f'(t), and the Laplace transform.

A term whose exponent becomes a negative integer at τ = 0 is zero for t > 0
(e.g. D^α t^{α−1} = 0) and is dropped; at τ > 0 it would be a Dirac impulse,
and an exponent below −1 that is not an integer is not locally integrable:
both raise ValueError.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.special import gamma, rgamma

__all__ = ["PowerSum"]

_INTEGER = 1e-12  # an exponent this close to an integer is that integer


def _is_integer(x: float) -> bool:
    return abs(x - round(x)) <= _INTEGER


@dataclass(frozen=True)
class PowerSum:
    """f(t) = Σ_j c_j (t − τ_j)₊^{ν_j} / Γ(ν_j + 1): a sum of delayed, normalized powers.

    Build it with :meth:`terms` or :meth:`monomial`; add two with ``+``, scale
    with ``*``.

    Attributes
    ----------
    coefficients : tuple of float
        c_j (units of f times s^{−ν_j}).
    delays : tuple of float
        τ_j ≥ 0 (s).
    exponents : tuple of float
        ν_j > −1.
    """

    coefficients: tuple[float, ...]
    delays: tuple[float, ...]
    exponents: tuple[float, ...]

    def __post_init__(self):
        c, d, e = (
            tuple(float(x) for x in v) for v in (self.coefficients, self.delays, self.exponents)
        )
        if not len(c) == len(d) == len(e):
            raise ValueError(
                f"PowerSum: {len(c)} coefficients, {len(d)} delays and {len(e)} exponents differ"
            )
        if not all(math.isfinite(x) for x in (*c, *d, *e)):
            raise ValueError("PowerSum: coefficients, delays and exponents must be finite")
        if any(x < 0 for x in d):
            raise ValueError(f"PowerSum: delays must be >= 0 (s), got {d}")
        if any(x <= -1 for x in e):
            raise ValueError(f"PowerSum: exponents must be > -1 (locally integrable), got {e}")
        object.__setattr__(self, "coefficients", c)
        object.__setattr__(self, "delays", d)
        object.__setattr__(self, "exponents", e)

    @classmethod
    def terms(cls, coefficients: ArrayLike, delays: ArrayLike, exponents: ArrayLike) -> PowerSum:
        """A power sum from its coefficients, delays and exponents (scalars broadcast).

        Parameters
        ----------
        coefficients : array_like
            c_j.
        delays : array_like
            τ_j ≥ 0 (s).
        exponents : array_like
            ν_j > −1.

        Returns
        -------
        PowerSum
        """
        c, d, e = np.broadcast_arrays(
            np.atleast_1d(np.asarray(coefficients, dtype=float)),
            np.atleast_1d(np.asarray(delays, dtype=float)),
            np.atleast_1d(np.asarray(exponents, dtype=float)),
        )
        return cls(tuple(c), tuple(d), tuple(e))

    @classmethod
    def monomial(cls, power: float, scale: float = 1.0, delay: float = 0.0) -> PowerSum:
        """``scale · (t − delay)₊^power``, i.e. the coefficient ``scale · Γ(power + 1)``.

        Parameters
        ----------
        power : float
            p > −1.
        scale : float, optional
            Factor in front (units of f times s^{−p}).
        delay : float, optional
            τ ≥ 0 (s).

        Returns
        -------
        PowerSum
        """
        if not power > -1:
            raise ValueError(f"PowerSum.monomial: power must be > -1, got {power}")
        return cls((scale * gamma(power + 1.0),), (delay,), (power,))

    def __add__(self, other: PowerSum) -> PowerSum:
        """The sum of two power sums, like terms merged."""
        if not isinstance(other, PowerSum):
            return NotImplemented
        return PowerSum(
            self.coefficients + other.coefficients,
            self.delays + other.delays,
            self.exponents + other.exponents,
        )._merged()

    def __mul__(self, factor: float) -> PowerSum:
        """The power sum times a real number."""
        if isinstance(factor, PowerSum) or not np.isscalar(factor):
            return NotImplemented
        return PowerSum(tuple(factor * c for c in self.coefficients), self.delays, self.exponents)

    __rmul__ = __mul__

    def _merged(self) -> PowerSum:
        """Like terms (same delay and exponent to 12 digits) added, zero coefficients dropped."""
        merged: dict[tuple[float, float], float] = {}
        for c, d, e in zip(self.coefficients, self.delays, self.exponents, strict=True):
            key = (round(d, 12), round(e, 12))
            merged[key] = merged.get(key, 0.0) + c
        kept = [(c, d, e) for (d, e), c in merged.items() if c != 0]
        if not kept:
            return PowerSum((), (), ())
        c, d, e = zip(*kept, strict=True)
        return PowerSum(c, d, e)

    def __call__(self, t: ArrayLike) -> np.ndarray:
        """The value f(t) at the times t.

        Parameters
        ----------
        t : array_like
            Times (s).

        Returns
        -------
        numpy.ndarray
            f(t), same shape as t. A step (ν = 0) is 1 at its delay (right-continuous);
            a term with ν < 0 is ±inf at its delay.

        Raises
        ------
        ValueError
            If two infinite terms of opposite signs meet at the same time.
        """
        t = np.asarray(t, dtype=float)
        out = np.zeros(t.shape)
        with np.errstate(divide="ignore", invalid="ignore"):
            for c, d, e in zip(self.coefficients, self.delays, self.exponents, strict=True):
                lag = t - d
                term = np.where(lag > 0, np.abs(lag) ** e, 0.0)
                if e == 0:
                    term = np.where(lag >= 0, 1.0, 0.0)
                elif e < 0:
                    term = np.where(lag == 0, np.inf, term)
                out = out + c * rgamma(e + 1) * term
        if np.any(np.isnan(out)):
            raise ValueError("PowerSum: infinite terms of opposite signs at the same time")
        return out

    def differintegral(self, order: float) -> PowerSum:
        """Riemann–Liouville derivative (order > 0) or integral (order < 0), lower terminal 0.

        Parameters
        ----------
        order : float
            q; q = 0 is the identity, a positive integer the ordinary derivative
            (away from the delays).

        Returns
        -------
        PowerSum
            D^q f, every exponent lowered by q; terms at τ = 0 that vanish for
            t > 0 (exponent a negative integer) dropped.

        Raises
        ------
        ValueError
            If a delayed term becomes an impulse (exponent a negative integer at
            τ > 0), or an exponent falls below −1 without being an integer (not
            locally integrable: the derivative does not exist as a function).
        """
        order = float(order)
        if not math.isfinite(order):
            raise ValueError(f"PowerSum.differintegral: order must be finite, got {order}")
        kept = []
        for c, d, e in zip(self.coefficients, self.delays, self.exponents, strict=True):
            new = e - order
            if new > -1:
                kept.append((c, d, new))
            elif _is_integer(new) and d == 0:
                continue  # t^{-1-k}/Γ(-k) = 0 for t > 0 (an impulse at the terminal)
            elif _is_integer(new):
                raise ValueError(
                    f"PowerSum.differintegral: order {order} makes an impulse at t = {d} s "
                    "(not a function)"
                )
            else:
                raise ValueError(
                    f"PowerSum.differintegral: order {order} gives exponent {new:.6g} < -1 at "
                    f"t = {d} s (not locally integrable)"
                )
        if not kept:
            return PowerSum((), (), ())
        c, d, e = zip(*kept, strict=True)
        return PowerSum(c, d, e)

    def value_at_zero(self) -> float:
        """The limit of f(t) as t → 0⁺.

        Returns
        -------
        float
            Σ c_j over the steps at τ = 0; ±inf if a term at τ = 0 has ν < 0.
        """
        total, infinite = 0.0, 0.0
        for c, d, e in zip(self.coefficients, self.delays, self.exponents, strict=True):
            if d == 0 and e == 0:
                total += c
            elif d == 0 and e < 0:
                infinite += c
        return math.copysign(math.inf, infinite) if infinite else total

    def caputo(self, order: float) -> PowerSum:
        """Caputo derivative ᶜD^α f = I^{m−α} f^{(m)}, m = ⌈α⌉, lower terminal 0.

        Terms at τ = 0 are differentiated m times, then integrated m − α times,
        so polynomial terms of degree < m drop out (ᶜD^α 1 = 0). Delayed terms
        vanish near t = 0, where the Caputo and Riemann–Liouville derivatives
        agree, and get :meth:`differintegral`. For 0 < α < 1 the result is
        D^α f − f(0⁺) t^{−α}/Γ(1 − α).

        Parameters
        ----------
        order : float
            α > 0.

        Returns
        -------
        PowerSum

        Raises
        ------
        ValueError
            If α ≤ 0, or f^{(m)} is not integrable at 0 (a term t^ν at τ = 0 with
            ν < m − 1 not an integer).
        """
        order = float(order)
        if not (math.isfinite(order) and order > 0):
            raise ValueError(f"PowerSum.caputo: order must be > 0, got {order}")
        m = math.ceil(order - _INTEGER)
        start = [i for i, d in enumerate(self.delays) if d == 0]
        later = [i for i, d in enumerate(self.delays) if d > 0]
        at_zero, delayed = (
            PowerSum(*(tuple(v[i] for i in idx) for v in self._columns()))
            for idx in (start, later)
        )
        try:
            head = at_zero.differintegral(m).differintegral(order - m)
        except ValueError:
            raise ValueError(
                f"PowerSum.caputo: f^({m}) is not integrable at t = 0 (order {order})"
            ) from None
        return (head + delayed.differintegral(order))._merged()

    def _columns(self) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]]:
        return self.coefficients, self.delays, self.exponents

    def conformable(self, order: float, t: ArrayLike) -> np.ndarray:
        """Conformable derivative T_α f(t) = t^{1−α} f'(t) (Khalil et al.), 0 < α ≤ 1.

        Parameters
        ----------
        order : float
            α in (0, 1].
        t : array_like
            Times (s), > 0.

        Returns
        -------
        numpy.ndarray
            T_α f(t) (units of f per s^α).
        """
        order = float(order)
        if not 0 < order <= 1:
            raise ValueError(f"PowerSum.conformable: order must be in (0, 1], got {order}")
        t = np.asarray(t, dtype=float)
        if np.any(t <= 0):
            raise ValueError("PowerSum.conformable: times must be > 0")
        return t ** (1 - order) * self.differintegral(1)(t)

    def laplace(self, s: ArrayLike) -> np.ndarray:
        """Laplace transform F(s) = Σ_j c_j e^{−τ_j s} s^{−ν_j−1} (principal branch).

        Parameters
        ----------
        s : array_like
            Complex frequencies with Re s > 0 (rad/s).

        Returns
        -------
        numpy.ndarray
            F(s), complex.
        """
        s = np.asarray(s, dtype=complex)
        if np.any(s.real <= 0):
            raise ValueError("PowerSum.laplace: need Re s > 0")
        out = np.zeros(s.shape, dtype=complex)
        for c, d, e in zip(self.coefficients, self.delays, self.exponents, strict=True):
            out = out + c * np.exp(-d * s) * np.exp(-(e + 1) * np.log(s))
        return out
