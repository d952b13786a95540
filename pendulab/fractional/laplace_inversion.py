"""Inverse Laplace transforms of fractional rational functions: poles plus a Hankel integral.

For F(s) = N(s)/D(s), with N and D sums of real multiples of s^γ (γ ≥ 0,
principal branch −π < arg s ≤ π), the Bromwich integral is deformed onto the
negative real axis of the principal sheet (a Hankel contour). What remains is
exact:

    f(t) = Σ_p Res[F(s) e^{st}, p] + L + (1/π) ∫_0^∞ e^{−rt} Im F(r e^{−iπ}) dr,

* the sum runs over the zeros p of D on the principal sheet (s ≠ 0),
  found in w = log s (:func:`principal_poles`) and counted by the argument
  principle, so that none is missed; poles with Re p > 0 make f grow, as
  they must;
* L = lim_{s→0} s F(s), the contribution of the small circle around the
  branch point (the final value of a step response);
* the integral along the cut is computed with the trapezoidal rule in
  x = log r, which converges exponentially for these integrands, and its
  small-r tail by moments. When a zero of D sits near the cut (a pole just
  beyond the principal sheet makes the integrand a narrow peak there), the
  contour is two rays arg s = ±θ inside the sheet instead, θ = π − δ kept
  away from every pole, with the poles |arg p| < θ as residues and the
  small circle at the origin contributing L θ/π.

When every order is an integer there is no cut, and f is the sum of the
residues at all poles (s = 0 included). Repeated or clustered poles are
handled by a contour integral around the cluster. Nothing is time-stepped:
the result at each t is accurate to about 1e-12 relative, whatever the grid
(see ``tests/fractional/test_laplace_inversion.py``), commensurate or not.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from scipy import special

__all__ = [
    "principal_poles",
    "principal_zero_count",
    "inverse_laplace",
    "pole_region_stable",
]

_CLUSTER = 1e-5  # poles closer than this (relative) are treated as one cluster
_SEED_DEGREES = (120, 480)  # degrees in λ = s^q tried, in turn, to seed the pole search


def _terms(terms, what: str) -> list[tuple[float, float]]:
    out = []
    for c, o in terms:
        c, o = float(c), float(o)
        if not (math.isfinite(c) and math.isfinite(o)) or o < 0:
            raise ValueError(
                f"inverse Laplace: {what} term ({c!r}, {o!r}): need finite values, order >= 0"
            )
        if c != 0:
            out.append((c, o))
    if not out and what == "denominator":
        raise ValueError("inverse Laplace: the denominator is identically zero")
    return sorted(out, key=lambda t: -t[1])


def _polar(terms, r: np.ndarray, theta: np.ndarray | float) -> np.ndarray:
    """Σ c s^γ at s = r e^{iθ}, each power taken as r^γ e^{iγθ}."""
    r = np.asarray(r, dtype=float)
    out = np.zeros(np.broadcast(r, theta).shape, dtype=complex)
    for c, o in terms:
        out += c * r**o * np.exp(1j * o * theta)
    return out


def _at(terms, s: np.ndarray) -> np.ndarray:
    s = np.asarray(s, dtype=complex)
    return _polar(terms, np.abs(s), np.angle(s))


def _integer(terms) -> bool:
    return all(float(o).is_integer() for _, o in terms)


def _derivative_at(terms, s: np.ndarray) -> np.ndarray:
    return _at([(c * o, o - 1.0) for c, o in terms if o != 0], s) if terms else 0 * s


def _radius_bounds(terms) -> tuple[float, float]:
    """Radii inside and outside which Σ c s^γ (lowest order 0) has no zero."""
    orders = np.array([o for _, o in terms])
    mags = np.abs([c for c, _ in terms])
    top, low = int(np.argmax(orders)), int(np.argmin(orders))

    def dominated(log_r: float, lead: int) -> bool:
        powers = mags * np.exp(orders * log_r)
        return powers[lead] > np.sum(np.delete(powers, lead))

    lo, hi = -1.0, 1.0
    while not dominated(lo, low):
        lo *= 2
    while not dominated(hi, top):
        hi *= 2
    if lo - 1.0 < -690.0 or hi + 1.0 > 690.0:  # e^±690 is the edge of double precision
        raise ValueError(
            "inverse Laplace: a zero of the denominator lies beyond double precision "
            f"(|s| ~ e^{lo if lo - 1.0 < -690.0 else hi:.0f} rad/s)"
        )
    return math.exp(lo - 1.0), math.exp(hi + 1.0)


def _seed_order(orders: list[float], max_degree: int) -> tuple[float, list[int]]:
    """A commensurate order q and integer powers k with k q ≈ each order."""
    span = max(orders)
    fractions = [Fraction(o).limit_denominator(1000) for o in orders]
    if all(abs(float(f) - o) <= 1e-9 for f, o in zip(fractions, orders, strict=True)):
        den = math.lcm(*(f.denominator for f in fractions))
        num = 0
        for f in fractions:
            num = math.gcd(num, f.numerator * (den // f.denominator))
        q = num / den if num else 1.0
        if span / q <= max_degree:
            return q, [round(o / q) for o in orders]
    q = span / max_degree
    return q, [round(o / q) for o in orders]


def _newton(terms, w: np.ndarray, iterations: int = 40) -> np.ndarray:
    """Newton's method for Σ c e^{γ w} = 0 in w = log s (stays on the sheet)."""
    c = np.array([t[0] for t in terms])[:, None]
    o = np.array([t[1] for t in terms])[:, None]
    w = w.astype(complex).copy()
    for _ in range(iterations):
        e = c * np.exp(o * w[None, :])
        f, df = e.sum(axis=0), (o * e).sum(axis=0)
        safe = np.where(df == 0, 1.0, df)
        step = np.where(df == 0, 0.0, f / safe)
        w -= step
        if np.all(np.abs(step) <= 1e-15 * (1 + np.abs(w))):
            break
    return w


def _winding(terms, log_lo: float, log_hi: float) -> int:
    """Zeros of Σ c e^{γw} in log_lo < Re w < log_hi, |Im w| < π, by the argument principle."""
    sides = [
        (np.linspace(log_lo, log_hi, 2), np.full(2, -math.pi)),
        (np.full(2, log_hi), np.linspace(-math.pi, math.pi, 2)),
        (np.linspace(log_hi, log_lo, 2), np.full(2, math.pi)),
        (np.full(2, log_lo), np.linspace(math.pi, -math.pi, 2)),
    ]
    total = 0.0
    for xs, ys in sides:
        n = 512
        while True:
            x = np.linspace(xs[0], xs[-1], n)
            y = np.linspace(ys[0], ys[-1], n)
            values = _polar(terms, np.exp(x), y)
            if np.min(np.abs(values)) == 0:
                raise ValueError(
                    "inverse Laplace: a pole lies on the branch cut (negative real axis)"
                )
            steps = np.angle(values[1:] / values[:-1])
            if np.max(np.abs(steps)) < 0.5 or n > 2**20:
                break
            n *= 4
        total += float(np.sum(steps))
    return round(total / (2 * math.pi))


def _multiplicity(terms, w0: complex, others: list[complex]) -> int:
    """Zeros of Σ c e^{γw} inside a small circle around w0 (the argument principle)."""
    gaps = [abs(w0 - v) for v in others if v != w0] + [math.pi - abs(w0.imag)]
    radius = min(0.1, 0.4 * min(gaps))
    z = w0 + radius * np.exp(2j * math.pi * np.arange(513) / 512)
    values = _polar(terms, np.exp(z.real), z.imag)
    return round(float(np.sum(np.angle(values[1:] / values[:-1]))) / (2 * math.pi))


def principal_zero_count(den) -> int:
    """Number of zeros of D(s) = Σ a s^α on the principal sheet, s ≠ 0, by the argument principle.

    Parameters
    ----------
    den : list of (float, float)
        ``(coefficient, order)`` pairs of D, orders ≥ 0.

    Returns
    -------
    int
        The winding number of D(e^w) around the strip |Im w| < π between
        radii that bound every zero.
    """
    terms = _terms(den, "denominator")
    low = min(o for _, o in terms)
    terms = [(c, o - low) for c, o in terms]
    if len(terms) == 1:
        return 0
    r_lo, r_hi = _radius_bounds(terms)
    return _winding(terms, math.log(r_lo), math.log(r_hi))


def _search(terms, orders: list[float], max_degree: int) -> list[complex]:
    """Zeros in w = log s, seeded from a commensurate polynomial of degree <= max_degree."""
    q, powers = _seed_order(orders, max_degree)
    coefficients = np.zeros(max(powers) + 1)
    for (c, _), k in zip(terms, powers, strict=True):
        coefficients[max(powers) - k] += c
    lam = np.roots(np.trim_zeros(coefficients, "f")).astype(complex)
    lam = lam[lam != 0]
    # s = λ^{1/q} on every branch that lands on the principal sheet (several when q > 1)
    turns = np.arange(-math.ceil(q / 2) - 1, math.ceil(q / 2) + 2)
    angles = (np.angle(lam)[:, None] + 2 * math.pi * turns[None, :]).ravel()
    moduli = np.repeat(np.abs(lam), turns.size)
    keep = np.abs(angles) < q * math.pi * 1.05
    w = np.log(moduli[keep]) / q + 1j * angles[keep] / q
    exact = all(abs(k * q - o) <= 1e-12 * max(1.0, o) for k, o in zip(powers, orders, strict=True))
    steps = [1.0] if exact else list(np.linspace(0.2, 1.0, 5))
    for tau in steps:
        stage = [(c, k * q + tau * (o - k * q)) for (c, o), k in zip(terms, powers, strict=True)]
        w = _newton(stage, w)
    w = w[np.isfinite(w) & (np.abs(w.imag) < math.pi)]
    found: list[complex] = []
    residual = np.abs(_polar(terms, np.exp(w.real), w.imag))
    scale = np.sum(np.abs([c for c, _ in terms])[:, None] * np.exp(np.outer(orders, w.real)), 0)
    for wi in w[residual <= 1e-7 * scale]:  # a double zero is found to about sqrt(eps)
        if all(abs(wi - v) > 1e-6 * (1 + abs(v)) for v in found):
            found.append(complex(wi))
    return found


def principal_poles(den) -> np.ndarray:
    """Zeros of D(s) = Σ a s^α on the principal sheet (−π < arg s < π), s = 0 excluded.

    Seeds come from a commensurate order q (exact when the orders are
    commensurate with degree ≤ 120 in λ = s^q, otherwise the orders rounded
    to multiples of q = max order / 120): the roots λ with |arg λ| < qπ,
    mapped to s = λ^{1/q}. Each seed is continued to the true orders and
    polished by Newton's method in w = log s. The number found is checked
    against :func:`principal_zero_count`.

    Parameters
    ----------
    den : list of (float, float)
        ``(coefficient, order)`` pairs of D, orders ≥ 0.

    Returns
    -------
    numpy.ndarray
        The zeros (complex, rad/s), sorted by real part, largest first.

    Raises
    ------
    RuntimeError
        If the search finds a different number of zeros than the argument
        principle counts.
    """
    terms = _terms(den, "denominator")
    low = min(o for _, o in terms)
    terms = [(c, o - low) for c, o in terms]
    if len(terms) == 1:
        return np.zeros(0, complex)
    orders = [o for _, o in terms]
    count = principal_zero_count(den)
    found: list[complex] = []
    for degree in _SEED_DEGREES:  # a finer seed when the coarse one misses poles
        found = _search(terms, orders, degree)
        if found and len(found) != count:  # repeated zeros: count each by a small circle
            found = [v for v in found for _ in range(_multiplicity(terms, v, found))]
        if len(found) == count:
            break
    else:
        raise RuntimeError(
            f"inverse Laplace: found {len(found)} poles on the principal sheet, "
            f"the argument principle counts {count}"
        )
    poles = np.exp(np.array(found, dtype=complex))
    return poles[np.argsort(-poles.real, kind="stable")]


def pole_region_stable(den) -> bool:
    """Stability of 1/D(s) from its poles on the principal sheet (any orders).

    Stable when every zero of D on the principal sheet has Re s < 0 and D(0)
    ≠ 0 (a zero order term); for commensurate orders this is Matignon's
    verdict, since |arg λ| > qπ/2 is |arg s| > π/2 for s = λ^{1/q}.

    Parameters
    ----------
    den : list of (float, float)
        ``(coefficient, order)`` pairs of D.

    Returns
    -------
    bool
        The verdict (cancellations with a numerator are not considered).
    """
    terms = _terms(den, "denominator")
    if min(o for _, o in terms) > 0:
        return False
    poles = np.roots(_integer_polynomial(terms)) if _integer(terms) else principal_poles(terms)
    return bool(np.all(poles.real < 0))


def _integer_polynomial(terms) -> np.ndarray:
    degree = int(max(o for _, o in terms))
    p = np.zeros(degree + 1)
    for c, o in terms:
        p[degree - int(o)] += c
    return p


def _clusters(poles: np.ndarray) -> list[np.ndarray]:
    groups: list[list[complex]] = []
    for p in poles:
        for g in groups:
            if min(abs(p - v) for v in g) <= _CLUSTER * max(1.0, abs(p)):
                g.append(p)
                break
        else:
            groups.append([p])
    return [np.array(g) for g in groups]


def _residue_sum(num, den, poles: np.ndarray, t: np.ndarray, cut: bool) -> np.ndarray:
    """Σ Res[F e^{st}] over the poles, isolated ones by N/D', clusters by a contour."""
    total = np.zeros(t.shape, dtype=complex)
    groups = _clusters(poles)
    centers = np.array([g.mean() for g in groups])
    for group, center in zip(groups, centers, strict=True):
        if group.size == 1:
            p = group[0]
            total += _at(num, p) / _derivative_at(den, p) * np.exp(p * t)
            continue
        others = np.delete(centers, np.flatnonzero(centers == center)[0])
        clearance = [np.min(np.abs(others - center))] if others.size else []
        if cut:
            clearance.append(abs(center))
            if center.real < 0:
                clearance.append(abs(center.imag))
        spread = float(np.max(np.abs(group - center)))
        room = 0.25 * min(clearance) if clearance else max(1.0, abs(center))
        if 4 * spread >= room:
            raise ValueError("inverse Laplace: a cluster of poles is too close to other poles")
        radius = room
        m = int(max(64, 4 * math.e * radius * float(np.max(t)) + 64))
        theta = 2 * math.pi * (np.arange(m) + 0.5) / m
        s = center + radius * np.exp(1j * theta)
        weights = _at(num, s) / _at(den, s) * radius * np.exp(1j * theta) / m
        total += np.exp(center * t) * (weights @ np.exp(np.outer(s - center, t)))
    return total


def _low_order_limit(num, den) -> tuple[float, float]:
    """Exponent e and coefficient of s F(s) ~ c s^e as s → 0."""
    b = min(num, key=lambda t: t[1])
    a = min(den, key=lambda t: t[1])
    return 1.0 + b[1] - a[1], b[0] / a[0]


_RAY_OFFSETS = (0.3, 0.25, 0.35, 0.2, 0.4, 0.15, 0.45, 0.1, 0.5)  # δ tried for the rays (rad)


def _cut_is_clear(den, poles: np.ndarray) -> bool:
    """Whether no zero of D lies near the cut, so that the integral can run along it.

    No principal pole within 0.3 rad of the cut, and |D| along the cut nowhere
    below 5 % of the sum of its terms' magnitudes (a zero just beyond the
    sheet makes it dip).
    """
    if poles.size and float(np.min(math.pi - np.abs(np.angle(poles)))) < 0.3:
        return False
    low = min(o for _, o in den)
    terms = [(c, o - low) for c, o in den]
    r = np.logspace(-8, 8, 1601)
    value = np.abs(_polar(terms, r, math.pi))
    size = np.sum([abs(c) * r**o for c, o in terms], axis=0)
    return bool(np.min(value / size) > 0.05)


def _ray_angle(poles: np.ndarray) -> float:
    """θ = π − δ for the rays of the Hankel contour, kept away from every pole's angle.

    Rays inside the cut keep the integrand smooth when a pole sits just beyond
    the principal sheet, right against the cut, where it would make the
    integrand along the cut itself a narrow peak.
    """
    angles = np.abs(np.angle(poles)) if poles.size else np.zeros(0)
    best, clearance = math.pi - _RAY_OFFSETS[0], -1.0
    for delta in _RAY_OFFSETS:
        theta = math.pi - delta
        gap = float(np.min(np.abs(angles - theta))) if angles.size else math.pi
        if gap >= 0.1:
            return theta
        if gap > clearance:
            best, clearance = theta, gap
    return best


def _hankel_integral(
    num, den, t: np.ndarray, theta: float, poles: np.ndarray, r_min: float | None = None
) -> np.ndarray:
    """(1/π) ∫_0^∞ Im[F(r e^{iθ}) e^{t r e^{iθ}} e^{iθ}] dr at every t > 0, trapezoid in x = log r.

    The two rays arg s = ±θ (π/2 < θ < π) and the small circle at the origin
    replace the Bromwich line; the poles with |arg p| < θ are added apart.
    With ``r_min`` (= 0.01 / max t) the rays start there, for :func:`_arc_integral`.
    """
    positive = t[t > 0]
    out = np.zeros(t.shape)
    if positive.size == 0:
        return out
    gap = min((abs(abs(float(np.angle(p))) - theta) for p in poles), default=math.pi)
    dx = min(0.05, gap / 5)
    orders = sorted({o for _, o in num} | {o for _, o in den})
    slopes = [b - a for a, b in zip(orders, orders[1:], strict=False) if b - a > 1e-12]
    e, _ = _low_order_limit(num, den)
    if e > 1e-12:
        slopes.append(e)
    delta = min(slopes, default=1.0)  # the integrand decays like r^delta as r -> 0
    decay = -math.cos(theta)  # |e^{t r e^{iθ}}| = e^{−t r cos δ}
    x_mid = math.log(1e-2 / float(np.max(positive)))  # below it, r t < 0.01 for every t
    x_hi = math.log(60.0 / (decay * float(np.min(positive))))  # above it, < e^{-60}
    n_tail = min(int(45.0 / (delta * dx)) + 1, int(690.0 / dx))  # r stays above 1e-300
    if r_min is None:
        x = x_mid + dx * np.arange(-n_tail, max(int((x_hi - x_mid) / dx), 0) + 2)
        step = np.full(x.shape, dx)
    else:
        # The rays start at the arc (x_mid): composite Gauss-Legendre panels in x, exact at
        # a finite end, where the trapezoid's endpoint error would be O(dx^2).
        width = min(0.5, 10 * dx)
        panels = max(1, math.ceil((x_hi - x_mid) / width))
        nodes, gauss = np.polynomial.legendre.leggauss(24)
        starts = x_mid + width * np.arange(panels)
        x = (starts[:, None] + 0.5 * width * (nodes + 1.0)).ravel()
        step = np.tile(0.5 * width * gauss, panels)
    r = np.exp(x)
    # The ratio is unchanged when every order drops by the lowest one of D, and then neither
    # side underflows at tiny r.
    low = min(o for _, o in den)
    ratio = _polar([(c, o - low) for c, o in num], r, theta) / _polar(
        [(c, o - low) for c, o in den], r, theta
    )
    ray = -1.0 if theta == math.pi else np.exp(1j * theta)
    weights = ratio * ray * r * step
    main = x >= x_mid
    if theta == math.pi:  # along the cut itself: real exponentials, the fast path
        values = np.exp(-np.outer(positive, r[main])) @ weights[main]
    else:
        values = np.exp(np.outer(positive, ray * r[main])) @ weights[main]
    tail_w, tail_z = weights[~main], ray * r[~main]
    power = np.ones_like(tail_z)
    for k in range(12):  # e^{t z} as its Taylor series where |t z| < 0.01
        values = values + positive**k / math.factorial(k) * complex(np.sum(tail_w * power))
        power = power * tail_z
    out[t > 0] = values.imag / math.pi
    return out


def _arc_integral(num, den, t: np.ndarray, theta: float, radius: float) -> np.ndarray:
    """(1/2πi) ∫ F(s) e^{st} ds over the arc |s| = radius, arg s from −θ to θ (Gauss–Legendre).

    With the rays from ``radius`` outwards it closes the contour round every singularity
    nearer the origin than ``radius``: a pole there needs no residue, and so no cancellation
    between an enormous residue and an enormous integral (a pole at 1e-25 rad/s, as the
    FOPID loop of λ = 0.9 has, has residues of 1e26). ``radius |t| <= 0.01`` keeps e^{st}
    smooth on the arc.
    """
    nodes, weights = np.polynomial.legendre.leggauss(64)
    phi = 0.5 * theta * (nodes + 1.0)  # [0, θ]; the lower half is the conjugate
    z = radius * np.exp(1j * phi)
    low = min(o for _, o in den)
    values = (
        _polar([(c, o - low) for c, o in num], radius, phi)
        / _polar([(c, o - low) for c, o in den], radius, phi)
        * z
    )
    kernel = np.exp(np.outer(t, z))
    return (radius / math.pi) * 0.5 * theta * (kernel @ (weights * values / radius)).real


def _split_powers(num, den):
    """F = Σ c_k s^{e_k} (e_k < −1) + N'/D', so that s N'/D' stays bounded as s → 0."""
    powers = []
    num = list(num)
    for _ in range(64):
        b = min(num, key=lambda term: term[1])
        a = min(den, key=lambda term: term[1])
        e, c = b[1] - a[1], b[0] / a[0]
        if e >= -1 - 1e-12:
            break
        powers.append((c, e))
        merged: dict[float, float] = {}
        for coefficient, order in num + [(-c * ai, e + alpha) for ai, alpha in den]:
            key = round(order, 12)
            merged[key] = merged.get(key, 0.0) + coefficient
        size = max(abs(v) for v in merged.values())
        num = [(v, o) for o, v in merged.items() if abs(v) > 1e-13 * size]
        if not num:
            break
    else:
        raise ValueError("inverse Laplace: the expansion of F(s) at s = 0 does not terminate")
    shift = max(0.0, -min((o for _, o in num), default=0.0))
    num = [(c, o + shift) for c, o in num]
    den = [(c, o + shift) for c, o in den]
    return powers, num, den


def inverse_laplace(num, den, t) -> np.ndarray:
    """f(t) for F(s) = N(s)/D(s), both sums of real multiples of s^γ.

    Parameters
    ----------
    num, den : list of (float, float)
        ``(coefficient, order)`` pairs, orders ≥ 0 (s^γ on the principal
        branch). F must be strictly proper (F → 0 as |s| → ∞), and s F(s)
        may grow as s → 0 like s^e: each term c s^e with e < −1 is
        inverted in closed form, c t^{−e−1}/Γ(−e), and the rest as above.
    t : array_like
        Times t ≥ 0, in s (any grid).

    Returns
    -------
    numpy.ndarray
        f(t); at t = 0 the initial value lim_{s→∞} s F(s) (0, finite, or
        ±inf for an integrable singularity).

    Raises
    ------
    ValueError
        If F is not strictly proper, or if a pole lies on the branch cut.
    """
    num, den = _terms(num, "numerator"), _terms(den, "denominator")
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if t.ndim != 1 or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ValueError("inverse Laplace: times must be a 1-D array of finite t >= 0 (s)")
    if not num:
        return np.zeros(t.shape)
    top, lead = den[0][1] - num[0][1], num[0][0] / den[0][0]  # F ~ lead s^{-top}, s → ∞
    if top <= 0:
        raise ValueError("inverse Laplace: F(s) must be strictly proper (δ(t) cannot be sampled)")
    if _integer(num) and _integer(den):
        poles = np.roots(_integer_polynomial(den)).astype(complex)
        f = _residue_sum(num, den, poles, t, cut=False)
    else:
        radius = 0.01 / float(np.max(t)) if np.max(t) > 0 else 0.0
        low = min(o for _, o in den)  # s^low at the origin is the branch point, not a pole
        poles = principal_poles([(c, o - low) for c, o in den])
        if poles.size and np.any(np.abs(poles) < radius):
            # A pole so near the origin that e^{pt} ~ 1 on the grid (the FOPID loops of
            # λ < 1 have them at 1e-25 rad/s): its residue and the integral near the origin
            # are both enormous and cancel. The arc |s| = radius encloses it with the origin
            # instead, the rays start there, and F is never expanded about s = 0 (that
            # expansion's coefficients grow like |p|^-k).
            theta = math.pi if _cut_is_clear(den, poles) else _ray_angle(poles)
            far = poles[(np.abs(np.angle(poles)) < theta) & (np.abs(poles) >= radius)]
            f = _residue_sum(num, den, far, t, cut=True).astype(complex)
            f += _arc_integral(num, den, t, theta, radius)
            f += _hankel_integral(num, den, t, theta, poles, r_min=radius)
        else:
            powers, num, den = _split_powers(num, den)
            e, c = _low_order_limit(num, den) if num else (0.0, 0.0)
            poles = principal_poles(den)
            limit = c if abs(e) <= 1e-12 else 0.0
            f = np.zeros(t.shape, dtype=complex)
            if num:
                theta = math.pi if _cut_is_clear(den, poles) else _ray_angle(poles)
                inside = poles[np.abs(np.angle(poles)) < theta]
                # the small circle at the origin spans 2θ of the 2π a residue would: L θ/π
                f += limit * theta / math.pi + _residue_sum(num, den, inside, t, cut=True)
                f += _hankel_integral(num, den, t, theta, poles)
            for c_k, e_k in powers:
                f += c_k * t ** (-e_k - 1) / special.gamma(-e_k)
    scale = max(1.0, float(np.max(np.abs(f)))) if f.size else 1.0
    if f.size and np.max(np.abs(f.imag)) > 1e-7 * scale:
        raise ValueError("inverse Laplace: complex result (coefficients not real?)")
    out = f.real
    zero = t == 0
    if np.any(zero):
        if top > 1 + 1e-12:
            out[zero] = 0.0
        elif abs(top - 1) <= 1e-12:
            out[zero] = lead
        else:
            out[zero] = math.copysign(math.inf, lead)
    return out
