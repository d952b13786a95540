"""State-space realizations of Oustaloup-approximated fractional systems, without polynomials.

Every s^γ is replaced by its Oustaloup filter (exact integer part times the
filter of the fractional part) as in :meth:`FractionalTF.to_oustaloup`, but
the result is assembled as a :class:`control.StateSpace` from the modal
filters of :func:`~pendulab.fractional.oustaloup.oustaloup_ss`, exact
integrators and static sums, so no polynomial is ever expanded:

* :func:`fractional_tf_ss`: N(s)/D(s), ratios of sums Σ c s^o, in a
  controllable form: a chain of integrators whose top is solved from
  D(s) y = u, one filter per distinct fractional part of D;
* :func:`oustaloup_terms_ss`: a sum of terms Σ c s^o such as the FOPID
  C(s) = Kp + Ki s^-λ + Kd s^μ, in parallel; a term of order ≥ 1 acts on an
  extra input that carries the derivative of the signal;
* :func:`derivative_outputs`, :func:`oustaloup_loop`: the loop gain C(s) P(s)
  of such a controller with a rational plant, its derivative terms fed by
  the plant's output derivatives;
* :func:`closed_loop_poles`: the root locus of a loop by eigenvalues of the
  closed-loop A, where :func:`control.root_locus_map` expands polynomials.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np

from .oustaloup import oustaloup_ss

__all__ = [
    "closed_loop_poles",
    "derivative_outputs",
    "fractional_tf_ss",
    "oustaloup_loop",
    "oustaloup_terms_ss",
]

_ORDER_DECIMALS = 12  # as in transfer_function: orders equal to 12 decimals are one order
_PROPER_TOL = 1e-12  # relative size below which a leading coefficient counts as zero


class _Builder:
    """A state space grown block by block; a signal is (row over states, row over inputs)."""

    def __init__(self, n_inputs: int):
        self.A = np.zeros((0, 0))
        self.B = np.zeros((0, n_inputs))

    def input(self, k: int):
        d = np.zeros(self.B.shape[1])
        d[k] = 1.0
        return np.zeros(0), d

    def _pad(self, signal):
        c, d = signal
        return np.concatenate([c, np.zeros(self.A.shape[0] - len(c))]), d

    def combine(self, weighted):
        """Σ w · signal over (w, signal) pairs."""
        c = np.zeros(self.A.shape[0])
        d = np.zeros(self.B.shape[1])
        for w, signal in weighted:
            cs, ds = self._pad(signal)
            c, d = c + w * cs, d + w * ds
        return c, d

    def add(self, system: ct.StateSpace, signal):
        """Append a SISO block driven by ``signal``; return its output signal."""
        c, d = self._pad(signal)
        a, b = np.asarray(system.A), np.asarray(system.B)[:, 0]
        cc, dd = np.asarray(system.C)[0], float(np.asarray(system.D)[0, 0])
        n, k = self.A.shape[0], a.shape[0]
        grown = np.zeros((n + k, n + k))
        grown[:n, :n] = self.A
        grown[n:, :n] = np.outer(b, c)
        grown[n:, n:] = a
        self.A = grown
        self.B = np.vstack([self.B, np.outer(b, d)])
        return np.concatenate([dd * c, cc]), dd * d

    def integrate(self, signal):
        return self.add(ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]]), signal)

    def matrices(self, outputs):
        """(A, B, C, D), states reversed: a block feeds only later ones, so A is triangular."""
        rows = [self._pad(signal) for signal in outputs]
        c = np.array([r[0] for r in rows]).reshape(len(rows), self.A.shape[0])
        d = np.array([r[1] for r in rows]).reshape(len(rows), self.B.shape[1])
        return self.A[::-1, ::-1], self.B[::-1], c[:, ::-1], d


def _split(order: float, rounding: str) -> tuple[int, float]:
    """Integer and fractional part: floor (fraction in [0, 1)) or trunc (fraction in (-1, 1))."""
    o = round(float(order), _ORDER_DECIMALS)
    n = math.floor(o) if rounding == "floor" else math.trunc(o)
    f = round(o - n, _ORDER_DECIMALS)
    if abs(f) == 1.0:
        n, f = n + int(f), 0.0
    return n, f


def _check_band(omega_low, omega_high, order, refined) -> None:
    # oustaloup_ss checks these too, but only when a fractional order needs a filter
    oustaloup_ss(0.5, omega_low, omega_high, order, refined)


def _grouped(terms, top: int):
    """{fraction: [(coefficient, chain index top - n)]} for terms split by floor."""
    groups: dict[float, list[tuple[float, int]]] = {}
    for c, o in terms:
        n, f = _split(o, "floor")
        groups.setdefault(f, []).append((float(c), top - n))
    return groups


def _proportional(a, b) -> float | None:
    """κ with b = κ a when the (coefficient, index) lists are proportional, else None."""
    da, db = {}, {}
    for c, i in a:
        da[i] = da.get(i, 0.0) + c
    for c, i in b:
        db[i] = db.get(i, 0.0) + c
    if set(da) != set(db):
        return None
    i0 = next(iter(da))
    kappa = db[i0] / da[i0]
    if all(abs(db[i] - kappa * da[i]) <= 1e-14 * abs(db[i]) for i in da):
        return kappa
    return None


def fractional_tf_ss(
    num,
    den,
    omega_low: float,
    omega_high: float,
    order: int,
    refined: bool = False,
) -> ct.StateSpace:
    r"""Oustaloup approximation of Σ b s^β / Σ a s^α as a state space, no polynomials expanded.

    The approximation is that of :meth:`FractionalTF.to_oustaloup`: each
    s^o becomes s^⌊o⌋ F_f(s), F_f the Oustaloup filter of f = o - ⌊o⌋
    (:func:`~pendulab.fractional.oustaloup.oustaloup_ss`). With M = ⌊α_max⌋
    and D(s) = A_0(s) + Σ_f A_f(s) F_f(s) (A_f integer polynomials), the
    realization is a controllable form: y is the end of a chain of M
    integrators ζ_M = y, ζ_{M-i} = s^i y; each fractional part f of D gets
    one filter, driven by A_f(s) y = Σ a ζ; the chain's top ζ_0 = s^M y is
    solved from D(s) y = u (a static loop, solvable iff the approximation is
    proper). The numerator is read from the chain and the filters the same
    way. The state count is M plus 2N + 1 per fractional part (2N + 3
    refined), the transfer function's degree, except when a fractional part
    of the numerator also appears in D with a non-proportional polynomial:
    it then gets a second filter (2N + 1 more states, stable modes at that
    filter's poles that are not poles of the system). Measured on
    1/(0.8 s^2.2 + 0.5 s^0.9 + 1), 1e-4…1e6 rad/s, N = 10: the step response
    is the rational approximation's to 6e-11 (60-digit partial fractions;
    1e-8 with refined filters), so its distance to the exact response,
    2.5e-4, is the filters' error, where the transfer-function route returns
    NaN; the frequency response matches the factored approximation to 1e-10
    (tests/fractional/test_oustaloup_realization.py).

    Parameters
    ----------
    num, den : list of (float, float)
        ``(coefficient, order)`` pairs, orders ≥ 0 (as :class:`FractionalTF`).
    omega_low, omega_high : float
        Band of the filters, in rad/s.
    order : int
        N of each filter.
    refined : bool, optional
        Use refined Oustaloup filters.

    Returns
    -------
    control.StateSpace
        SISO, upper-triangular A apart from the rank-one coupling of the
        solved top.
    """
    _check_band(omega_low, omega_high, order, refined)
    num = [(float(c), float(o)) for c, o in num if c != 0]
    den = [(float(c), float(o)) for c, o in den if c != 0]
    if not den:
        raise ValueError("fractional_tf_ss: the denominator is zero")
    if any(o < 0 for _, o in num + den):
        raise ValueError("fractional_tf_ss: orders must be >= 0")
    top = max(_split(o, "floor")[0] for _, o in den)
    if num and max(_split(o, "floor")[0] for _, o in num) > top:
        raise ValueError(
            "fractional_tf_ss: the approximation is improper (numerator integer order "
            f"above the denominator's {top}); no state space exists"
        )
    build = _Builder(2)  # inputs: u and the chain's top ζ_0, solved for at the end
    chain = [build.input(1)]
    for _ in range(top):
        chain.append(build.integrate(chain[-1]))

    filters: dict[float, ct.StateSpace] = {}

    def filtered(f, weighted):
        signal = build.combine([(c, chain[i]) for c, i in weighted])
        if f == 0.0:
            return signal
        if f not in filters:
            filters[f] = oustaloup_ss(f, omega_low, omega_high, order, refined)
        return build.add(filters[f], signal)

    den_groups = _grouped(den, top)
    den_out = {f: filtered(f, w) for f, w in den_groups.items()}
    residual = build.combine([(1.0, s) for s in den_out.values()])
    parts = []
    for f, weighted in _grouped(num, top).items():
        kappa = _proportional(den_groups[f], weighted) if f in den_groups else None
        parts.append((kappa, den_out[f]) if kappa is not None else (1.0, filtered(f, weighted)))
    output = build.combine(parts)
    a, b, (c_r, c_y), (d_r, d_y) = build.matrices([residual, output])
    # scale of the top's coefficient: |Σ a_k F_f(∞)| against Σ |a_k F_f(∞)|
    scale = sum(
        abs(c) * (abs(float(filters[f].D[0, 0])) if f in filters else 1.0)
        for f, w in den_groups.items()
        for c, i in w
        if i == 0
    )
    lead = d_r[1]
    if scale == 0 or abs(lead) <= _PROPER_TOL * scale:
        raise ValueError(
            "fractional_tf_ss: the approximated denominator has no leading term "
            "(its highest integer order cancels); the approximation is improper"
        )
    # D(s) y = u:  c_r x + lead ζ_0 = u  =>  ζ_0 = (u - c_r x) / lead
    a_cl = a - np.outer(b[:, 1], c_r) / lead
    b_cl = b[:, :1] + b[:, 1:] / lead
    c_cl = c_y - d_y[1] * c_r / lead
    d_cl = d_y[0] + d_y[1] / lead
    return ct.ss(a_cl, b_cl, c_cl[None, :], [[d_cl]])


def oustaloup_terms_ss(
    terms,
    omega_low: float,
    omega_high: float,
    order: int,
    refined: bool = False,
) -> ct.StateSpace:
    r"""Oustaloup approximation of a sum of terms Σ c s^o (a FOPID) as a parallel state space.

    Each order is split towards zero, o = n + f with n an integer and
    -1 < f < 1, and c s^o becomes c s^n F_f(s) with F_f the modal Oustaloup
    filter (:func:`~pendulab.fractional.oustaloup.oustaloup_ss`; F_0 = 1).
    Terms with n ≤ 0 act on the signal u through a shared chain of exact
    integrators. A term with n ≥ 1 is improper and is not approximated by a
    proper filter: it acts as c F_f on an extra input that must carry the
    n-th derivative of the signal, u^(n). The FOPID
    C(s) = Kp + Ki s^-λ + Kd s^μ with 1 < μ < 2 thus has the inputs (e, ė)
    and output Kp e + Ki F_-λ(e) + Kd F_(μ-1)(ė); on a plant, ė is -ẏ (the
    derivative on the measurement) or s P(s) applied to the plant input
    (:func:`oustaloup_loop`). Terms sharing an input and a fractional part
    share one filter, so the state count is minimal.

    Parameters
    ----------
    terms : list of (float, float)
        ``(coefficient, order)`` pairs, any real orders.
    omega_low, omega_high : float
        Band of the filters, in rad/s.
    order : int
        N of each filter.
    refined : bool, optional
        Use refined Oustaloup filters.

    Returns
    -------
    control.StateSpace
        One output; inputs ``u``, ``du``, ``d2u``, … up to the highest
        integer part (only ``u`` when every order is below 1).
    """
    _check_band(omega_low, omega_high, order, refined)
    try:
        pairs = [(float(c), float(o)) for c, o in terms]
    except (TypeError, ValueError):
        raise ValueError(
            "oustaloup_terms_ss: terms must be a list of (coefficient, order) pairs"
        ) from None
    if not pairs or not all(math.isfinite(c) and math.isfinite(o) for c, o in pairs):
        raise ValueError("oustaloup_terms_ss: need at least one finite (coefficient, order) term")
    split = [(c, *_split(o, "trunc")) for c, o in pairs]
    n_inputs = 1 + max(max(n for _, n, _ in split), 0)
    depth = max(max(-n for _, n, _ in split), 0)
    build = _Builder(n_inputs)
    chain = [build.input(0)]
    for _ in range(depth):
        chain.append(build.integrate(chain[-1]))
    groups: dict[float, list] = {}
    for c, n, f in split:
        groups.setdefault(f, []).append((c, chain[-n] if n <= 0 else build.input(n)))
    parts = []
    for f, weighted in groups.items():
        signal = build.combine(weighted)
        if f != 0.0:
            signal = build.add(oustaloup_ss(f, omega_low, omega_high, order, refined), signal)
        parts.append((1.0, signal))
    a, b, c, d = build.matrices([build.combine(parts)])
    names = ["u"] + [f"d{k if k > 1 else ''}u" for k in range(1, n_inputs)]
    return ct.ss(a, b, c, d, inputs=names, outputs=["y"])


def derivative_outputs(system, count: int) -> ct.StateSpace:
    r"""The system with the outputs y, y', …, y^(count) of its single output.

    y^(k) = C A^k x + C A^(k-1) B u, which is exact when the relative degree
    is at least k (D = 0 and C A^j B = 0 for j < k - 1); otherwise the
    derivative would need the input's derivatives and a ValueError is raised.

    Parameters
    ----------
    system : control.StateSpace or control.TransferFunction
        Continuous-time SISO system (a transfer function is converted with
        :func:`control.ss`: fine for a low-order plant).
    count : int
        Highest derivative, ≥ 0.

    Returns
    -------
    control.StateSpace
        One input, ``count + 1`` outputs ``y``, ``dy``, ``d2y``, ….
    """
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 0:
        raise ValueError(
            f"derivative_outputs: count must be a non-negative integer, got {count!r}"
        )
    if not isinstance(system, (ct.StateSpace, ct.TransferFunction)):
        raise ValueError(f"derivative_outputs: need a python-control LTI, got {type(system)}")
    sys = ct.ss(system)
    if not sys.issiso() or not sys.isctime(strict=True):
        raise ValueError("derivative_outputs: the system must be continuous-time SISO")
    a, b = np.asarray(sys.A), np.asarray(sys.B)
    c, d = np.asarray(sys.C), np.asarray(sys.D)
    rows, feed = [c], [d]
    power, scale = c, 0.0  # C A^(k-1), and the size of the input's term in y^(k-1)
    for k in range(1, count + 1):
        # y^(k) = C A^k x + C A^(k-1) B u + (input term of y^(k-1)) u', which must vanish
        if abs(float(feed[-1][0, 0])) > _PROPER_TOL * scale:
            raise ValueError(
                f"derivative_outputs: derivative {k} of the output needs the input's "
                "derivative (relative degree too low)"
            )
        feed[-1] = np.zeros_like(feed[-1])  # a rounding residue at most
        feed.append(power @ b)
        scale = float(np.linalg.norm(power) * np.linalg.norm(b))
        power = power @ a
        rows.append(power)
    names = ["y"] + [f"d{k if k > 1 else ''}y" for k in range(1, count + 1)]
    return ct.ss(a, b, np.vstack(rows), np.vstack(feed), inputs=sys.input_labels, outputs=names)


def oustaloup_loop(
    terms,
    plant,
    omega_low: float,
    omega_high: float,
    order: int,
    refined: bool = False,
) -> ct.StateSpace:
    r"""Loop gain L(s) = C(s) P(s) of an Oustaloup-approximated controller and a rational plant.

    C(s) = Σ c s^o is realized by :func:`oustaloup_terms_ss`; its terms of
    order ≥ n ≥ 1 take the n-th derivative of their input, which here is
    s^n P(s) from :func:`derivative_outputs` (so the plant needs relative
    degree ≥ n). The closed loop is ``control.feedback(L, 1)`` (reference to
    output, C in the forward path); its poles are the eigenvalues of its A
    and :func:`closed_loop_poles` sweeps the gain.

    Parameters
    ----------
    terms : list of (float, float)
        Controller ``(coefficient, order)`` pairs, e.g.
        ``[(Kp, 0), (Ki, -lam), (Kd, mu)]``.
    plant : control.StateSpace or control.TransferFunction
        Continuous-time SISO plant.
    omega_low, omega_high : float
        Band of the filters, in rad/s.
    order : int
        N of each filter.
    refined : bool, optional
        Use refined Oustaloup filters.

    Returns
    -------
    control.StateSpace
        SISO loop gain; states of the plant then of the controller.
    """
    controller = oustaloup_terms_ss(terms, omega_low, omega_high, order, refined)
    measured = derivative_outputs(plant, controller.ninputs - 1)
    loop = ct.series(measured, controller)
    return ct.ss(loop.A, loop.B, loop.C, loop.D, inputs=["e"], outputs=["y"])


def closed_loop_poles(loop: ct.StateSpace, gains) -> ct.PoleZeroData:
    r"""Root locus of 1 + k L(s) = 0 by the eigenvalues of the closed-loop A.

    For each gain k the loop closed by negative feedback through k has
    A - k B (1 + k D)^-1 C; its eigenvalues (LAPACK, balanced) are the
    closed-loop poles. :func:`control.root_locus_map` instead finds the
    roots of den + k num, expanded polynomials, whose roots are spoilt when
    the poles span many decades (Oustaloup filters on wide bands).

    Parameters
    ----------
    loop : control.StateSpace
        Continuous-time SISO loop gain L(s).
    gains : array_like
        Gains k ≥ 0.

    Returns
    -------
    control.PoleZeroData
        ``loci`` of shape (len(gains), number of states), sorted into
        branches as :func:`control.root_locus_map` does; ``poles`` and
        ``zeros`` of L; plot with ``.plot()``.
    """
    if not isinstance(loop, ct.StateSpace) or not loop.issiso():
        raise ValueError("closed_loop_poles: loop must be a SISO control.StateSpace")
    k = np.atleast_1d(np.asarray(gains, dtype=float))
    if k.ndim != 1 or not np.all(np.isfinite(k)) or np.any(k < 0):
        raise ValueError("closed_loop_poles: gains must be a 1-D array of finite gains >= 0")
    a, b = np.asarray(loop.A), np.asarray(loop.B)
    c, d = np.asarray(loop.C), float(np.asarray(loop.D)[0, 0])
    loci = np.empty((len(k), a.shape[0]), dtype=complex)
    for i, gain in enumerate(k):
        if 1 + gain * d == 0:
            raise ValueError(f"closed_loop_poles: 1 + k D = 0 at k = {gain!r} (ill-posed loop)")
        loci[i] = np.linalg.eigvals(a - gain * (b @ c) / (1 + gain * d))
    return ct.PoleZeroData(
        loop.poles(), loop.zeros(), k, loci, dt=loop.dt, sysname=loop.name, sys=loop
    )
