"""Commensurate fractional-order state space: ᶜD^q x = A x + B u, y = C x + D u.

With λ = s^q the Laplace transform of the Caputo system is the rational
``C (λ I - A)^{-1} B + D`` in λ, so python-control's ``ss2tf`` gives the
transfer function in λ, and ``λ^k`` becomes ``s^{kq}``
(:meth:`FractionalStateSpace.to_transfer_function`). The eigenvalues of
``A`` are the roots of the pseudo-polynomial in λ, and Matignon's test reads
them directly (stable iff every |arg λ_i| > qπ/2).

Time responses are exact, in modal form: with ``A = V diag(λ_i) V^{-1}``,
the Caputo initial conditions x(0) = x0 (and x'(0) = x1 when 1 < q < 2) give

    x(t) = Σ_i v_i w_i^T (E_{q,1}(λ_i t^q) x0 + t E_{q,2}(λ_i t^q) x1),

and the unit step on input j from rest gives
x(t) = Σ_i v_i w_i^T b_j t^q E_{q,q+1}(λ_i t^q), with ``w_i^T`` the rows of
``V^{-1}`` and :func:`~pendulab.fractional.mittag_leffler.mittag_leffler`
the only approximation. A defective (non-diagonalizable) ``A`` is refused.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import scipy.signal

from .matignon import MATIGNON_MARGIN
from .mittag_leffler import mittag_leffler
from .transfer_function import FractionalTF

__all__ = ["FractionalStateSpace", "EIGENVECTOR_CONDITION_LIMIT"]

#: Condition number of the eigenvector matrix above which ``A`` counts as defective.
EIGENVECTOR_CONDITION_LIMIT = 1e10

#: Coefficients of ``ss2tf`` below this fraction of the largest one are rounding, set to 0
#: (its rounding is ~1e-11 of the largest coefficient for 22 states, eigenvalues of modulus ~1).
_COEFFICIENT_NOISE = 1e-9


def _real_matrix(value, name: str) -> np.ndarray:
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"FractionalStateSpace: {name} must be a real numeric array") from None
    if array.ndim > 2:
        raise ValueError(f"FractionalStateSpace: {name} must be at most 2-D, got {array.ndim}-D")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"FractionalStateSpace: {name} has non-finite entries")
    return array


def _times(T) -> np.ndarray:
    t = np.atleast_1d(np.asarray(T, dtype=float))
    if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ValueError("FractionalStateSpace: T must be a 1-D array of finite times >= 0 s")
    return t


def _cleaned(coefficients) -> np.ndarray:
    c = np.atleast_1d(np.asarray(coefficients, dtype=float)).copy()
    scale = float(np.max(np.abs(c))) if c.size else 0.0
    c[np.abs(c) <= _COEFFICIENT_NOISE * scale] = 0.0
    return c


def _terms(coefficients, q: float) -> list[tuple[float, float]]:
    """Coefficients in λ (highest first) as (coefficient, order in s) pairs."""
    degree = len(coefficients) - 1
    return [(float(c), (degree - i) * q) for i, c in enumerate(coefficients) if c != 0]


class FractionalStateSpace:
    r"""A commensurate fractional-order state-space system (Caputo derivatives).

    ᶜD^q x(t) = A x(t) + B u(t),  y(t) = C x(t) + D u(t),  0 < q < 2.

    Parameters
    ----------
    A : array_like
        State matrix, n × n (units of x per s^q per unit of x); a scalar for n = 1.
    B : array_like
        Input matrix, n × m; a 1-D array is one column (m = 1).
    C : array_like
        Output matrix, p × n; a 1-D array is one row (p = 1).
    D : array_like
        Feedthrough, p × m; a scalar is broadcast to p × m.
    order : float
        Commensurate order q, 0 < q < 2 (dimensionless).

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        The matrices, two-dimensional, as floats.
    order : float
        The order q.
    """

    def __init__(self, A, B, C, D, order: float):
        A = _real_matrix(A, "A")
        A = A.reshape(1, 1) if A.ndim == 0 else A
        if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] == 0:
            raise ValueError(f"FractionalStateSpace: A must be square, got shape {A.shape}")
        n = A.shape[0]
        B = _real_matrix(B, "B")
        B = B.reshape(n, -1) if B.ndim < 2 and B.size == n else B
        C = _real_matrix(C, "C")
        C = C.reshape(-1, n) if C.ndim < 2 and C.size == n else C
        if B.ndim != 2 or B.shape[0] != n or B.shape[1] == 0:
            raise ValueError(f"FractionalStateSpace: B must have {n} rows, got shape {B.shape}")
        if C.ndim != 2 or C.shape[1] != n or C.shape[0] == 0:
            raise ValueError(f"FractionalStateSpace: C must have {n} columns, got shape {C.shape}")
        D = _real_matrix(D, "D")
        shape = (C.shape[0], B.shape[1])
        if D.ndim == 0:
            D = np.full(shape, float(D))
        D = D.reshape(shape) if D.size == shape[0] * shape[1] else D
        if D.shape != shape:
            raise ValueError(f"FractionalStateSpace: D must have shape {shape}, got {D.shape}")
        try:
            q = float(order)
        except (TypeError, ValueError):
            raise ValueError(
                f"FractionalStateSpace: order must be a number, got {order!r}"
            ) from None
        if not (math.isfinite(q) and 0 < q < 2):
            raise ValueError(f"FractionalStateSpace: order q must be in (0, 2), got {order!r}")
        self.A, self.B, self.C, self.D, self.order = A, B, C, D, q

    # -- structure ----------------------------------------------------------------
    @property
    def nstates(self) -> int:
        """Number of states n."""
        return self.A.shape[0]

    @property
    def ninputs(self) -> int:
        """Number of inputs m."""
        return self.B.shape[1]

    @property
    def noutputs(self) -> int:
        """Number of outputs p."""
        return self.C.shape[0]

    @property
    def poles_lambda(self) -> np.ndarray:
        """Eigenvalues of A: the roots of the pseudo-polynomial in λ = s^q (complex, 1/s^q)."""
        return np.linalg.eigvals(self.A).astype(complex)

    def is_stable(self) -> bool:
        """Matignon's test on the eigenvalues of A: every |arg λ_i| > qπ/2.

        This is the stability of the state (every mode), as pole placement
        judges it; the transfer function may hide a mode by cancellation. An
        eigenvalue at 0 is not stable; eigenvalues within
        :data:`~pendulab.fractional.matignon.MATIGNON_MARGIN` (rad) of the
        boundary count as not stable.

        Returns
        -------
        bool
            The verdict.
        """
        eigenvalues = self.poles_lambda
        scale = max(1.0, float(np.max(np.abs(eigenvalues))))
        if np.any(np.abs(eigenvalues) <= 1e-14 * scale):
            return False
        bound = self.order * np.pi / 2 + MATIGNON_MARGIN
        return bool(np.all(np.abs(np.angle(eigenvalues)) > bound))

    # -- conversions ----------------------------------------------------------------
    def to_transfer_function(self) -> FractionalTF:
        """The transfer function C (s^q I - A)^{-1} B + D as a :class:`FractionalTF`.

        python-control's ``ss2tf`` in λ = s^q, then λ^k → s^{kq}; coefficients
        below 1e-9 of the largest of their polynomial are rounding and are
        dropped (the denominator comes out monic in λ). Nothing is cancelled.

        Returns
        -------
        FractionalTF
            Y(s)/U(s) from zero initial conditions.

        Raises
        ------
        ValueError
            If the system is not single-input single-output.
        """
        if self.ninputs != 1 or self.noutputs != 1:
            raise ValueError(
                f"FractionalStateSpace: to_transfer_function needs a SISO system, got "
                f"{self.noutputs} outputs × {self.ninputs} inputs"
            )
        tf = ct.ss2tf(ct.ss(self.A, self.B, self.C, self.D))
        num, den = _cleaned(tf.num[0][0]), _cleaned(tf.den[0][0])
        num_terms = _terms(num, self.order) or [(0.0, 0.0)]
        return FractionalTF(num_terms, _terms(den, self.order))

    @classmethod
    def from_transfer_function(
        cls, system: FractionalTF, order: float | None = None
    ) -> FractionalStateSpace:
        """A controllable canonical realization in λ = s^q of a commensurate transfer function.

        Parameters
        ----------
        system : FractionalTF
            A proper transfer function in λ (degree of the numerator in λ at
            most that of the denominator).
        order : float, optional
            The order q, 0 < q < 2, of which every order of ``system`` is an
            integer multiple. By default its
            :meth:`~FractionalTF.commensurate_order`, divided by the smallest
            integer that brings it below 2 (``s^2.2`` is ``λ^2`` with q = 1.1).

        Returns
        -------
        FractionalStateSpace
            ``scipy.signal.tf2ss`` of the numerator and denominator in λ: the
            controllable canonical form (first row of A the negated, normalized
            denominator coefficients; B the first unit vector).

        Raises
        ------
        ValueError
            If ``system`` is not a FractionalTF, its orders are not commensurate
            (or not multiples of ``order``), or it is improper in λ.
        """
        if not isinstance(system, FractionalTF):
            raise ValueError(
                f"FractionalStateSpace: expected a FractionalTF, got {type(system).__name__}"
            )
        if order is None:
            base = system.commensurate_order()
            if base is None:
                raise ValueError(
                    f"FractionalStateSpace: orders {system.orders} are not commensurate"
                )
            q = base / (math.floor(base / 2) + 1) if base >= 2 else base
        else:
            q = float(order)
            if not (math.isfinite(q) and 0 < q < 2):
                raise ValueError(f"FractionalStateSpace: order q must be in (0, 2), got {order!r}")
        den = system.pseudo_polynomial(q)
        if not system.num:
            num = np.zeros(1)
        else:  # the numerator, as the denominator of the reciprocal
            num = FractionalTF([(1.0, 0.0)], system.num).pseudo_polynomial(q)
        if len(num) > len(den):
            raise ValueError(
                f"FractionalStateSpace: {system} is improper in λ = s^{q:g} "
                f"(degree {len(num) - 1} over {len(den) - 1})"
            )
        if len(den) == 1:
            raise ValueError(f"FractionalStateSpace: {system} is a gain, it has no states")
        A, B, C, D = scipy.signal.tf2ss(num, den)
        return cls(A, B, C, D, q)

    # -- time responses -------------------------------------------------------------
    def _modes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Eigenvalues, right eigenvectors V and left ones W = V^{-1} of A."""
        eigenvalues, V = np.linalg.eig(self.A)
        condition = np.linalg.cond(V)
        if not np.isfinite(condition) or condition > EIGENVECTOR_CONDITION_LIMIT:
            raise ValueError(
                "FractionalStateSpace: A is defective (eigenvector condition number "
                f"{condition:.3g} > {EIGENVECTOR_CONDITION_LIMIT:.0e}); the modal solution "
                "needs a diagonalizable A"
            )
        return eigenvalues, V, np.linalg.inv(V)

    def _modal_sum(self, t: np.ndarray, weights: np.ndarray, beta: float, power: float):
        """Σ_i v_i (w_i · weights) t^power E_{q,β}(λ_i t^q), as an n × len(t) real array."""
        eigenvalues, V, W = self._modes()
        tq = t**self.order
        factor = t**power if power else np.ones_like(t)
        total = np.zeros((self.nstates, t.size), dtype=complex)
        conjugates_paired = np.sum(eigenvalues.imag > 0) == np.sum(eigenvalues.imag < 0)
        for i, lam in enumerate(eigenvalues):
            if conjugates_paired and lam.imag < 0:
                continue  # the conjugate of a mode already counted
            coefficient = V[:, i] * (W[i] @ weights)
            if lam.imag == 0:
                series = mittag_leffler(lam.real * tq, self.order, beta)
                total += np.outer(coefficient, factor * series)
            else:
                series = mittag_leffler(lam * tq.astype(complex), self.order, beta)
                term = np.outer(coefficient, factor * series)
                total += 2 * term.real if conjugates_paired else term
        scale = max(1.0, float(np.max(np.abs(total)))) if total.size else 1.0
        if np.max(np.abs(total.imag), initial=0.0) > 1e-8 * scale:
            raise ValueError("FractionalStateSpace: complex modal sum (A, B or x0 not real?)")
        return total.real

    def initial_response(self, T, x0, dx0=None) -> ct.TimeResponseData:
        """Exact free response from Caputo initial conditions (u = 0).

        x(t) = E_{q,1}(A t^q) x0 + t E_{q,2}(A t^q) dx0, summed over the modes
        of A. For 0 < q ≤ 1 the Caputo problem takes x(0) only; for 1 < q < 2
        it also takes x'(0) (default 0).

        Parameters
        ----------
        T : array_like
            Times t ≥ 0, in s (any order, need not be uniform).
        x0 : array_like
            Initial state x(0), length n (units of x).
        dx0 : array_like, optional
            Initial rate x'(0), length n (units of x per s); only for q > 1.

        Returns
        -------
        control.TimeResponseData
            ``outputs`` y = C x (p × len(T), squeezed for one output),
            ``states`` x (n × len(T)), ``inputs`` zero.

        Raises
        ------
        ValueError
            On bad times or initial conditions, ``dx0`` with q ≤ 1, or a
            defective A.
        """
        t = _times(T)
        x0 = self._vector(x0, "x0")
        states = self._modal_sum(t, x0, 1.0, 0.0)
        if dx0 is not None:
            if self.order <= 1:
                raise ValueError(
                    f"FractionalStateSpace: dx0 needs q > 1 (a Caputo problem of order "
                    f"{self.order:g} takes x(0) only)"
                )
            states = states + self._modal_sum(t, self._vector(dx0, "dx0"), 2.0, 1.0)
        return self._response(t, states, np.zeros((self.ninputs, t.size)), "initial response")

    def step_response(self, T, input: int = 0) -> ct.TimeResponseData:
        """Exact response to a unit step on one input, from rest.

        x(t) = Σ_i v_i w_i^T b_j t^q E_{q,q+1}(λ_i t^q), y = C x + D u.

        Parameters
        ----------
        T : array_like
            Times t ≥ 0, in s.
        input : int, optional
            Index j of the input that steps (default 0).

        Returns
        -------
        control.TimeResponseData
            ``outputs`` (p × len(T), squeezed for one output), ``states``
            (n × len(T)) and the step as ``inputs``.
        """
        t = _times(T)
        if not isinstance(input, (int, np.integer)) or not 0 <= input < self.ninputs:
            raise ValueError(
                f"FractionalStateSpace: input must be an index below {self.ninputs}, got {input!r}"
            )
        states = self._modal_sum(t, self.B[:, input], self.order + 1.0, self.order)
        inputs = np.zeros((self.ninputs, t.size))
        inputs[input] = 1.0
        return self._response(t, states, inputs, "step response")

    def _vector(self, value, name: str) -> np.ndarray:
        v = _real_matrix(value, name).reshape(-1)
        if v.size != self.nstates:
            raise ValueError(
                f"FractionalStateSpace: {name} must have {self.nstates} entries, got {v.size}"
            )
        return v

    def _response(self, t, states, inputs, title: str) -> ct.TimeResponseData:
        outputs = self.C @ states + self.D @ inputs
        siso = self.ninputs == 1 and self.noutputs == 1
        return ct.TimeResponseData(
            t, outputs, states=states, inputs=inputs, issiso=siso, title=title
        )

    def __repr__(self) -> str:
        return (
            f"FractionalStateSpace(order={self.order:g}, states={self.nstates}, "
            f"inputs={self.ninputs}, outputs={self.noutputs})"
        )
