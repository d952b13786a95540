"""Fractional-order transfer functions Σ b_i s^β_i / Σ a_i s^α_i.

:class:`FractionalTF` holds the numerator and denominator as lists of
``(coefficient, order)`` pairs, evaluates them exactly on the principal
branch (s^γ = |s|^γ e^{iγ arg s}, -π < arg s ≤ π), combines them with
``+``, ``-``, ``*``, ``/`` and :meth:`~FractionalTF.feedback`, decides
stability by Matignon's theorem and approximates them by Oustaloup filters.
"""

from __future__ import annotations

import math
from fractions import Fraction

import control as ct
import numpy as np

from .commensurate_response import commensurate_impulse, commensurate_step
from .expression import parse_terms
from .forced_response import zoh_forced_response
from .laplace_inversion import inverse_laplace, pole_region_stable, principal_poles
from .matignon import matignon_stable
from .oustaloup import oustaloup_zpk
from .oustaloup_realization import fractional_tf_ss

__all__ = ["FractionalTF"]

_ORDER_DECIMALS = 12  # orders equal to 12 decimals are merged into one term
_MAX_LAMBDA_DEGREE = 2000
_MATIGNON_DEGREE = 200  # largest degree in λ = s^q for Matignon's test
_ML_DEGREE = 40  # largest degree in λ for the Mittag-Leffler partial fractions


def _normalize(terms) -> tuple[tuple[float, float], ...]:
    """Merge equal orders, drop zero coefficients, sort by decreasing order."""
    merged: dict[float, float] = {}
    try:
        pairs = [(float(c), float(o)) for c, o in terms]
    except (TypeError, ValueError):
        raise ValueError(
            "FractionalTF: terms must be a list of (coefficient, order) pairs"
        ) from None
    for c, o in pairs:
        if not (math.isfinite(c) and math.isfinite(o)):
            raise ValueError(f"FractionalTF: non-finite term ({c!r}, {o!r})")
        if o < 0:
            raise ValueError(f"FractionalTF: orders must be >= 0, got {o!r}")
        key = round(o, _ORDER_DECIMALS)
        merged[key] = merged.get(key, 0.0) + c
    return tuple(sorted(((c, o) for o, c in merged.items() if c != 0), key=lambda t: -t[1]))


def _multiply(p, q):
    return _normalize([(a * c, b + d) for a, b in p for c, d in q])


def _power(s: np.ndarray, order: float) -> np.ndarray:
    """Principal-branch s^order for complex s (0^0 = 1)."""
    if order == 0:
        return np.ones_like(s)
    if float(order).is_integer():
        return s ** int(order)
    return np.power(s, order)


def _evaluate(terms, s: np.ndarray) -> np.ndarray:
    out = np.zeros_like(s)
    for c, o in terms:
        out = out + c * _power(s, o)
    return out


def _in_lambda(terms, q: float) -> np.ndarray:
    """Coefficients in λ = s^q (highest power first) of Σ c s^o, o multiples of q."""
    if not terms:
        return np.zeros(1)
    powers = [o / q for _, o in terms]
    ints = [round(p) for p in powers]
    if any(abs(p - k) > 1e-6 for p, k in zip(powers, ints, strict=True)):
        raise ValueError(f"FractionalTF: orders are not multiples of q = {q!r}")
    if max(ints) > _MAX_LAMBDA_DEGREE:
        raise ValueError(f"FractionalTF: degree {max(ints)} in s^q too high (q = {q!r})")
    coefficients = np.zeros(max(ints) + 1)
    for (c, _), k in zip(terms, ints, strict=True):
        coefficients[max(ints) - k] += c
    return coefficients


def _fmt(x: float) -> str:
    if float(x).is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(float(x))


def _poly_str(terms, latex: bool) -> str:
    if not terms:
        return "0"
    parts = []
    for i, (c, o) in enumerate(terms):
        sign = "-" if c < 0 else "+"
        mag = abs(c)
        if o == 0:
            body = _fmt(mag)
        else:
            power = "s" if o == 1 else (f"s^{{{_fmt(o)}}}" if latex else f"s^{_fmt(o)}")
            body = power if mag == 1 else f"{_fmt(mag)} {power}"
        if i == 0:
            parts.append(("-" if c < 0 else "") + body)
        else:
            parts.append(f" {sign} {body}")
    return "".join(parts)


class FractionalTF:
    r"""A SISO fractional-order transfer function.

    H(s) = Σ_i b_i s^{β_i} / Σ_k a_k s^{α_k}, orders β_i, α_k ≥ 0 real,
    evaluated on the principal branch of s^γ. Terms of equal order are
    merged; nothing is cancelled between numerator and denominator.

    Parameters
    ----------
    num, den : list of (float, float)
        ``(coefficient, order)`` pairs of numerator and denominator.

    Attributes
    ----------
    num, den : tuple of (float, float)
        Normalized terms, by decreasing order.

    Notes
    -----
    Products with python-control objects: a continuous SISO
    :class:`control.TransferFunction` or :class:`control.StateSpace` (either
    side) gives a :class:`FractionalTF` (the LTI becomes exact integer-order
    terms); a :class:`control.FrequencyResponseData` gives a
    :class:`control.FrequencyResponseData` at its frequencies (the product of
    the two exact frequency responses).
    """

    def __init__(self, num, den):
        self.num = _normalize(num)
        self.den = _normalize(den)
        if not self.den:
            raise ValueError("FractionalTF: the denominator is zero")

    # -- construction ---------------------------------------------------------
    @classmethod
    def parse(cls, text: str) -> FractionalTF:
        """Build from text such as ``"1/(0.8 s^2.2 + 0.5 s^0.9 + 1)"``.

        Grammar: ``side ['/' side]``, a side being one term or a
        parenthesized sum of terms; a term is ``c``, ``s``, ``s^p``,
        ``c s^p`` or ``c*s^p`` with decimal numbers ``c``, ``p``.

        Parameters
        ----------
        text : str
            The expression in ``s``.

        Returns
        -------
        FractionalTF
            The parsed transfer function.
        """
        if not isinstance(text, str) or not text.strip():
            raise ValueError(f"FractionalTF.parse: expected a non-empty string, got {text!r}")
        num, den = parse_terms(text)
        return cls(num, den)

    @classmethod
    def from_lti(cls, system) -> FractionalTF:
        """Convert a continuous SISO python-control LTI system exactly.

        Parameters
        ----------
        system : control.TransferFunction or control.StateSpace
            Continuous-time SISO system.

        Returns
        -------
        FractionalTF
            The same system with integer orders.
        """
        if not isinstance(system, (ct.TransferFunction, ct.StateSpace)):
            raise ValueError(f"FractionalTF: cannot convert {type(system).__name__}")
        if not system.issiso() or not system.isctime(strict=True):
            raise ValueError("FractionalTF: only continuous-time SISO systems can be converted")
        tf = ct.tf(system)
        b = np.atleast_1d(np.asarray(tf.num[0][0], dtype=float))
        a = np.atleast_1d(np.asarray(tf.den[0][0], dtype=float))
        return cls(
            [(c, len(b) - 1 - i) for i, c in enumerate(b)],
            [(c, len(a) - 1 - i) for i, c in enumerate(a)],
        )

    @staticmethod
    def _coerce(other) -> FractionalTF | None:
        if isinstance(other, FractionalTF):
            return other
        if isinstance(other, (int, float, np.integer, np.floating)) and not isinstance(
            other, bool
        ):
            if not math.isfinite(float(other)):
                raise ValueError(f"FractionalTF: non-finite scalar {other!r}")
            return FractionalTF([(float(other), 0.0)], [(1.0, 0.0)])
        if isinstance(other, (ct.TransferFunction, ct.StateSpace)):
            return FractionalTF.from_lti(other)
        return None

    # -- evaluation -------------------------------------------------------------
    def __call__(self, s):
        """Evaluate H(s) on the principal branch.

        Parameters
        ----------
        s : complex or array_like
            Laplace variable, in rad/s.

        Returns
        -------
        complex or numpy.ndarray
            H(s), of the shape of ``s``.
        """
        z = np.asarray(s, dtype=complex)
        out = _evaluate(self.num, z) / _evaluate(self.den, z)
        return out[()] if out.ndim == 0 else out

    def frequency_response(self, omega) -> ct.FrequencyResponseData:
        """Exact frequency response H(jω), with (jω)^γ = ω^γ e^{iγπ/2}.

        Parameters
        ----------
        omega : array_like
            Positive angular frequencies, in rad/s.

        Returns
        -------
        control.FrequencyResponseData
            H(jω) at ``omega``.
        """
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        if w.ndim != 1 or not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError("FractionalTF: omega must be a 1-D array of positive finite rad/s")

        def side(terms):
            out = np.zeros(w.shape, dtype=complex)
            for c, o in terms:
                out += c * w**o * np.exp(0.5j * np.pi * o)
            return out

        return ct.frd(side(self.num) / side(self.den), w)

    # -- algebra ----------------------------------------------------------------
    def __mul__(self, other):
        if isinstance(other, ct.FrequencyResponseData):
            return ct.frd(
                self.frequency_response(other.omega).frdata[0, 0] * other.frdata[0, 0], other.omega
            )
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return FractionalTF(_multiply(self.num, o.num), _multiply(self.den, o.den))

    __rmul__ = __mul__

    def __truediv__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        if not o.num:
            raise ValueError("FractionalTF: division by zero")
        return FractionalTF(_multiply(self.num, o.den), _multiply(self.den, o.num))

    def __rtruediv__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return o / self

    def __add__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        num = _multiply(self.num, o.den) + _multiply(o.num, self.den)
        return FractionalTF(num, _multiply(self.den, o.den))

    __radd__ = __add__

    def __neg__(self) -> FractionalTF:
        return FractionalTF([(-c, o) for c, o in self.num], self.den)

    def __sub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return self + (-o)

    def __rsub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return o + (-self)

    def __eq__(self, other) -> bool:
        if not isinstance(other, FractionalTF):
            return NotImplemented
        return self.num == other.num and self.den == other.den

    __hash__ = None

    def feedback(self, other=1, sign: int = -1) -> FractionalTF:
        """Closed loop H / (1 - sign·H·K) with K in the feedback path.

        Parameters
        ----------
        other : FractionalTF, scalar or control LTI, optional
            Feedback path K (default unity).
        sign : int, optional
            -1 for negative feedback (default), +1 for positive.

        Returns
        -------
        FractionalTF
            The closed loop, without cancellation.
        """
        if sign not in (-1, 1):
            raise ValueError(f"FractionalTF.feedback: sign must be -1 or 1, got {sign!r}")
        k = self._coerce(other)
        if k is None:
            raise ValueError(f"FractionalTF.feedback: cannot use {type(other).__name__}")
        num = _multiply(self.num, k.den)
        den = _multiply(self.den, k.den) + tuple(
            (-sign * c, o) for c, o in _multiply(self.num, k.num)
        )
        return FractionalTF(num, den)

    # -- structure ----------------------------------------------------------------
    @property
    def orders(self) -> tuple[float, ...]:
        """All orders of numerator and denominator."""
        return tuple(o for _, o in self.num + self.den)

    def commensurate_order(self, tol: float = 1e-9, max_denominator: int = 1000) -> float | None:
        """Largest q such that every order is an integer multiple of q.

        Each order is written as a fraction with
        ``Fraction(order).limit_denominator(max_denominator)``; it counts as
        rational when that fraction is within ``tol`` of it. q is then the
        gcd of the numerators over the lcm of the denominators.

        Parameters
        ----------
        tol : float, optional
            Absolute tolerance on each order.
        max_denominator : int, optional
            Largest denominator tried.

        Returns
        -------
        float or None
            q, 1.0 when every order is zero, None when an order is not
            rational within the tolerance.
        """
        fractions = []
        for o in self.orders:
            f = Fraction(o).limit_denominator(max_denominator)
            if abs(float(f) - o) > tol:
                return None
            if f != 0:
                fractions.append(f)
        if not fractions:
            return 1.0
        num = 0
        den = 1
        for f in fractions:
            den = den * f.denominator // math.gcd(den, f.denominator)
        for f in fractions:
            num = math.gcd(num, f.numerator * (den // f.denominator))
        return num / den

    def pseudo_polynomial(self, q: float | None = None) -> np.ndarray:
        """Denominator coefficients in λ = s^q, highest power first.

        Parameters
        ----------
        q : float, optional
            Commensurate order; by default :meth:`commensurate_order`.

        Returns
        -------
        numpy.ndarray
            Coefficients for :func:`numpy.roots`.
        """
        q = self._order_or_raise() if q is None else q
        return _in_lambda(self.den, q)

    def _order_or_raise(self) -> float:
        q = self.commensurate_order()
        if q is None:
            raise ValueError(
                f"FractionalTF: orders {self.orders} are not commensurate (tol 1e-9, "
                "denominators <= 1000); Matignon's test does not apply"
            )
        return q

    def _matignon_order(self) -> float | None:
        """The order q for Matignon's test, None when not commensurate or of too high degree."""
        q = self.commensurate_order()
        if q is None or max(o for _, o in self.den) / q > _MATIGNON_DEGREE:
            return None
        return q

    def stability_method(self) -> str:
        """Which test :meth:`is_stable` applies: ``"matignon"`` or ``"principal-sheet poles"``.

        Returns
        -------
        str
            ``"matignon"`` when the orders are commensurate (tolerance 1e-9,
            denominators up to 1000) with degree at most 200 in λ = s^q;
            otherwise ``"principal-sheet poles"``.
        """
        return "matignon" if self._matignon_order() is not None else "principal-sheet poles"

    def is_stable(self) -> bool:
        """BIBO stability of the denominator, by Matignon's theorem or by the poles in s.

        Commensurate orders (see :meth:`stability_method`): with P(λ) the
        denominator in λ = s^q, stable iff every root has |arg λ_i| > q π / 2
        (:func:`~pendulab.fractional.matignon.matignon_stable`), which is
        correct for negative coefficients and for q ≥ 1. Otherwise the zeros
        of the denominator on the principal sheet are found and counted by
        the argument principle
        (:func:`~pendulab.fractional.laplace_inversion.pole_region_stable`):
        stable iff all have Re s < 0 and there is a zero-order term. The two
        tests agree wherever both apply (tested). Numerator–denominator
        cancellations are not considered.

        Returns
        -------
        bool
            The verdict.
        """
        q = self._matignon_order()
        if q is None:
            return pole_region_stable(self.den)
        return matignon_stable(self.pseudo_polynomial(q), q)

    def poles(self) -> np.ndarray:
        """Poles on the principal sheet (−π < arg s < π): the zeros of the denominator, s ≠ 0.

        Returns
        -------
        numpy.ndarray
            Complex poles (rad/s), largest real part first; for integer
            orders, every root of the denominator polynomial.
        """
        if all(float(o).is_integer() for _, o in self.den):
            roots = np.roots(_in_lambda(self.den, 1.0)).astype(complex)
            return roots[np.argsort(-roots.real, kind="stable")]
        return principal_poles(self.den)

    # -- approximation --------------------------------------------------------------
    def to_oustaloup(
        self,
        omega_low: float,
        omega_high: float,
        order: int,
        refined: bool = False,
        form: str = "tf",
    ) -> ct.TransferFunction | ct.StateSpace:
        """Integer-order approximation by Oustaloup filters.

        Each s^γ becomes s^⌊γ⌋ times the Oustaloup filter of s^(γ-⌊γ⌋)
        (:func:`~pendulab.fractional.oustaloup.oustaloup_zpk`); integer
        orders stay exact. Terms sharing a fractional part share one filter,
        and the filters' common denominator is cleared exactly, so the
        result's degree is (number of distinct fractional parts) ×
        (2N + 1) plus the integer orders.

        ``form="tf"`` expands that into python-control's polynomial transfer
        function: fine for frequency responses, but its time responses fail
        on wide bands (NaN on 1e-4…1e6 rad/s with N = 10). ``form="ss"``
        realizes the same approximation as a state space from modal filters
        and integrators, with no polynomial
        (:func:`~pendulab.fractional.oustaloup_realization.fractional_tf_ss`):
        use it to simulate and for closed-loop poles.

        Parameters
        ----------
        omega_low, omega_high : float
            Band of the filters, in rad/s.
        order : int
            N of each filter.
        refined : bool, optional
            Use refined Oustaloup filters.
        form : {"tf", "ss"}, optional
            Transfer function (default) or state space.

        Returns
        -------
        control.TransferFunction or control.StateSpace
            The approximation.
        """
        if form not in ("tf", "ss"):
            raise ValueError(f"FractionalTF.to_oustaloup: form must be 'tf' or 'ss', got {form!r}")
        if form == "ss":
            return fractional_tf_ss(self.num, self.den, omega_low, omega_high, order, refined)
        groups: dict[float, tuple[np.ndarray, np.ndarray]] = {}
        for _, o in self.num + self.den:
            frac = round(o - math.floor(o), _ORDER_DECIMALS)
            if frac not in (0.0, 1.0) and frac not in groups:
                z, p, k = oustaloup_zpk(frac, omega_low, omega_high, order, refined)
                groups[frac] = (k * np.real(np.poly(z)), np.real(np.poly(p)))

        def side(terms) -> np.ndarray:
            total = np.zeros(1)
            for c, o in terms:
                frac = round(o - math.floor(o), _ORDER_DECIMALS)
                integer = math.floor(o) + (1 if frac == 1.0 else 0)
                poly = np.zeros(integer + 1)
                poly[0] = c
                for f, (zeros_poly, poles_poly) in groups.items():
                    poly = np.polymul(poly, zeros_poly if f == frac else poles_poly)
                total = np.polyadd(total, poly)
            return total

        return ct.tf(side(self.num), side(self.den))

    # -- time responses -------------------------------------------------------------
    def _response(self, T, kind: str) -> ct.TimeResponseData:
        t = np.asarray(T, dtype=float)
        if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)) or t[0] != 0:
            raise ValueError("FractionalTF: T must be a 1-D time grid starting at 0 s")
        steps = np.diff(t)
        if np.any(steps <= 0) or np.ptp(steps) > 1e-9 * t[-1]:
            raise ValueError("FractionalTF: T must be uniform and increasing")
        y = None
        q = self.commensurate_order()
        if q is not None and max(o for _, o in self.den) / q <= _ML_DEGREE:
            num, den = _in_lambda(self.num, q), _in_lambda(self.den, q)
            expand = commensurate_step if kind == "step" else commensurate_impulse
            try:
                y = expand(num, den, q, t)
            except ValueError as error:  # repeated roots: the Laplace route handles them
                if "repeated" not in str(error):
                    raise
        if y is None:
            shift = 1.0 if kind == "step" else 0.0
            y = inverse_laplace(self.num, [(c, o + shift) for c, o in self.den], t)
        u = np.ones_like(t) if kind == "step" else np.zeros_like(t)
        return ct.TimeResponseData(t, y, inputs=u, issiso=True, title=f"{kind} response")

    def step_response(self, T) -> ct.TimeResponseData:
        """Exact step response, any real orders (zero initial conditions).

        No time stepping. Commensurate orders with simple roots and degree
        at most 40 in λ = s^q: the Mittag-Leffler expansion of the partial
        fractions in λ
        (:func:`~pendulab.fractional.commensurate_response.commensurate_step`).
        Otherwise (incommensurate orders, repeated roots, high degree): the
        inverse Laplace transform of H(s)/s by its poles on the principal
        sheet and the Hankel integral along the cut
        (:func:`~pendulab.fractional.laplace_inversion.inverse_laplace`).
        Both are accurate to about 1e-12; unstable systems grow as they must.

        Parameters
        ----------
        T : array_like
            Uniform time grid starting at 0, in s.

        Returns
        -------
        control.TimeResponseData
            Output y(t) for the unit step input.
        """
        return self._response(T, "step")

    def impulse_response(self, T) -> ct.TimeResponseData:
        """Exact impulse response, any real orders (methods of :meth:`step_response`).

        Parameters
        ----------
        T : array_like
            Uniform time grid starting at 0, in s.

        Returns
        -------
        control.TimeResponseData
            Output h(t); at t = 0 its limit (inf for a t^(a-1) singularity, a < 1).
        """
        return self._response(T, "impulse")

    def forced_response(self, T, U, hold: str = "zoh", method: str = "fft") -> ct.TimeResponseData:
        """Exact response at the samples to a zero-order-hold input (zero initial conditions).

        The input holds ``U[k]`` on [T[k], T[k+1]); the output is
        y_n = Σ_k (U_k - U_{k-1}) s(t_n - t_k), s the exact
        :meth:`step_response`, by zero-padded FFT convolution in O(N log N)
        (:func:`~pendulab.fractional.forced_response.zoh_forced_response`).

        Parameters
        ----------
        T : array_like
            Uniform time grid starting at 0, in s.
        U : array_like
            Input samples at ``T`` (same length), held between samples.
        hold : {"zoh"}, optional
            Inter-sample behaviour of the input; only zero-order hold.
        method : {"fft", "direct"}, optional
            The convolution; ``"direct"`` (O(N²)) keeps the relative accuracy of
            a strongly growing (unstable) response, whose FFT rounding scales
            with its largest value.

        Returns
        -------
        control.TimeResponseData
            Output y(T) for the held input ``U``.
        """
        if hold != "zoh":
            raise ValueError(f"FractionalTF.forced_response: hold must be 'zoh', got {hold!r}")
        u = np.asarray(U, dtype=float)
        if u.shape != np.shape(T) or not np.all(np.isfinite(u)):
            raise ValueError("FractionalTF.forced_response: U must be finite, shaped like T")
        step = self._response(T, "step")
        y = zoh_forced_response(step.outputs, u, method=method)
        return ct.TimeResponseData(step.time, y, inputs=u, issiso=True, title="forced response")

    # -- display ------------------------------------------------------------------
    def __str__(self) -> str:
        num = _poly_str(self.num, latex=False)
        den = _poly_str(self.den, latex=False)
        if len(self.num) > 1:
            num = f"({num})"
        if self.den == ((1.0, 0.0),):
            return num
        return f"{num}/({den})" if len(self.den) > 1 else f"{num}/{den}"

    def __repr__(self) -> str:
        return f"FractionalTF: {self}"

    def _repr_latex_(self) -> str:
        return (
            rf"$\frac{{{_poly_str(self.num, latex=True)}}}"
            rf"{{{_poly_str(self.den, latex=True)}}}$"
        )
