"""Which friction law a free swing follows, from its half-cycle decrements.

The three classical laws leave different marks on the amplitudes ``A_k`` of
successive extrema. At small amplitude, viscous friction ``2 zeta omega_n
theta_dot`` loses a constant fraction per half cycle (``pi zeta``: a constant
log decrement), dry (Coulomb) friction ``mu sgn(theta_dot)`` a constant angle
(``2 mu / omega_n^2``, i.e. ``4 mu / omega_n^2`` per cycle) and quadratic drag
``c |theta_dot| theta_dot`` a decrement that grows as ``A^2`` (``4 c A^2 / 3``).

At large amplitude the pendulum's ``sin(theta)`` bends all three, so the test
here uses the exact energy balance of a half swing instead. Per unit inertia
the energy is ``omega_n^2 (1 - cos A)``, and over a half swing of amplitude
``A`` each law dissipates, divided by ``omega_n^2``:

* viscous: ``2 zeta S(A)``, ``S(A) = 8 (E(m) - (1 - m) K(m))``, ``m = sin^2(A/2)``
  (the action integral of the pendulum, ``pi A^2 / 2`` for small ``A``);
* quadratic: ``4 c (sin A - A cos A)`` (``4 c A^3 / 3`` for small ``A``);
* Coulomb: ``2 (mu / omega_n^2) A`` (the path length ``2 A`` times ``mu``).

So ``cos A_{k+1} - cos A_k`` is *linear* in ``(zeta, c, mu / omega_n^2)``
with regressors known from the amplitudes. The levels ``cos A_k`` are
regressed on the cumulative sums of those regressors (the levels have
independent errors, their differences would not), together with a correction
of the offset (an offset error ``delta`` moves ``A_k`` by ``-/+ delta`` on
alternate extrema), by weighted, sign-constrained linear least squares
(:func:`scipy.optimize.lsq_linear`, friction coefficients ``>= 0``).

**The stated test.** Every subset of the three terms is fitted and scored
by the Bayesian information criterion ``BIC = n ln(RSS / n) + k ln(n)``
(``n`` extrema, ``k`` coefficients including the intercept and the offset
correction, ``RSS`` weighted). The law followed is the subset with the
fewest terms among those within 2 of the lowest BIC (a term is kept only on
"positive" evidence, :func:`select_model`): ``"viscous"``, ``"quadratic"``,
``"coulomb"``, ``"mixed"`` (two or three terms) or ``"none"``.
:func:`friction_law_figure_data` returns the per-half-cycle equivalent damping
ratio against amplitude (flat for viscous friction, falling for Coulomb
friction, rising for drag) with the curve of each fitted law, for a figure.

**Limits.** The energy balance is first order in the friction (the work is
taken along the undamped swing at the mean energies of the half swing's two
quarters): against numerical half swings it is within 1e-3 of the loss up to
160 degrees for losses of a few degrees per half swing, 1 % for drag losing
35 degrees. With an encoder's precision, drag losing ~12 degrees per half
swing at 150 degrees lets in a spurious extra term; with 0.1-degree noise at
20-60 degrees, 4 of 60 seeded swings got an extra term (never another law).
The nonlinear fit of :mod:`pendulab.identification.free_swing`, which
integrates the exact equation, has neither limit; this test gives it its
starting values and a figure.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np
import pandas as pd
from scipy.optimize import lsq_linear
from scipy.special import ellipe, ellipk

__all__ = [
    "FRICTION_TERMS",
    "SwingHalfCycles",
    "measure_half_cycles",
    "swing_action",
    "half_cycle_energy_loss",
    "FrictionLaw",
    "model_key",
    "law_name",
    "BIC_MARGIN",
    "select_model",
    "identify_friction_law",
    "friction_law_from_half_cycles",
    "friction_law_figure_data",
]

#: Names of the friction terms, in the order of their coefficients ``(zeta, c, mu)``.
FRICTION_TERMS = ("viscous", "quadratic", "coulomb")

#: Fewest samples a free swing may have.
MIN_SAMPLES = 20

#: Fewest refined extrema for the decrement regression (two coefficients plus one per term).
MIN_EXTREMA = 4


def _validated(t, theta) -> tuple[np.ndarray, np.ndarray]:
    """Float arrays of a uniformly sampled record, or ValueError with a one-line message."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(theta, dtype=float)
    if t.ndim != 1 or x.ndim != 1 or len(t) != len(x):
        raise ValueError(
            f"t and theta must be 1-D arrays of the same length, got shapes {t.shape}, {x.shape}"
        )
    if len(t) < MIN_SAMPLES:
        raise ValueError(f"free swing too short: {len(t)} samples, need at least {MIN_SAMPLES}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise ValueError("free swing contains NaN or infinite values")
    dt = np.diff(t)
    if np.any(dt <= 0) or np.ptp(dt) > 1e-3 * np.mean(dt):
        raise ValueError("free swing must be uniformly sampled with increasing times")
    return t, x


def _noise_std(x: np.ndarray) -> float:
    """Robust white-noise level (rad) from second differences (MAD / 0.6745 / sqrt(6))."""
    d2 = np.diff(x, 2)
    return float(np.median(np.abs(d2 - np.median(d2))) / 0.6745 / np.sqrt(6.0))


def swing_action(amplitude):
    """``S(A) = integral of sqrt(2 (cos theta - cos A)) d theta`` over ``[-A, A]``.

    In closed form ``8 (E(m) - (1 - m) K(m))`` with ``m = sin^2(A / 2)``; it is
    ``integral of theta_dot^2 dt / omega_n`` over a half swing of the
    undamped pendulum, ``pi A^2 / 2`` for small ``A``.

    Parameters
    ----------
    amplitude : float or array_like
        Swing amplitude ``A`` (rad), ``0 <= A < pi``.

    Returns
    -------
    float or numpy.ndarray
        ``S(A)`` (rad^2).
    """
    m = np.sin(0.5 * np.asarray(amplitude, dtype=float)) ** 2
    return 8.0 * (ellipe(m) - (1.0 - m) * ellipk(m))


def _regressors(amplitude) -> np.ndarray:
    """Energy lost per half swing per unit coefficient, ``(2 S(A), 4 (sin A - A cos A), 2 A)``."""
    a = np.asarray(amplitude, dtype=float)
    return np.stack([2.0 * swing_action(a), 4.0 * (np.sin(a) - a * np.cos(a)), 2.0 * a], axis=-1)


def _half_swing_regressors(first, second) -> np.ndarray:
    """Regressors of a half swing from amplitude ``first`` to ``second`` (rad), second order.

    The swing's energy ``1 - cos A`` falls during the half swing, so the
    viscous and drag work is the mean of the undamped work at the mean
    energies of its two quarters, ``(3 E_k + E_{k+1}) / 4`` and
    ``(E_k + 3 E_{k+1}) / 4``; the dry-friction work is exact, ``mu`` times
    the path ``A_k + A_{k+1}``. Against a numerical half swing the error is
    under 1e-3 of the loss up to 160 degrees, but 1 % for drag losing
    35 degrees per half swing (the amplitudes' mean would be off by 4 %).
    """
    e0, e1 = 1.0 - np.cos(first), 1.0 - np.cos(second)
    q1 = np.arccos(1.0 - (3.0 * e0 + e1) / 4.0)
    q2 = np.arccos(1.0 - (e0 + 3.0 * e1) / 4.0)
    out = 0.5 * (_regressors(q1) + _regressors(q2))
    out[..., 2] = first + second
    return out


def half_cycle_energy_loss(
    amplitude,
    damping_ratio: float = 0.0,
    quadratic_drag: float = 0.0,
    coulomb_friction: float = 0.0,
    natural_frequency: float = 1.0,
):
    """Energy a half swing of amplitude ``A`` dissipates, over ``omega_n^2``: ``cos A' - cos A``.

    Evaluated on the undamped swing (first order in the friction), so
    ``A'``, the next amplitude, follows from ``cos A' = cos A + loss``.

    Parameters
    ----------
    amplitude : float or array_like
        Swing amplitude ``A`` (rad).
    damping_ratio : float
        Viscous ``zeta`` (dimensionless).
    quadratic_drag : float
        ``c`` of the drag ``c |theta_dot| theta_dot`` (1/rad).
    coulomb_friction : float
        ``mu`` of the dry friction ``mu sgn(theta_dot)`` (rad/s^2).
    natural_frequency : float
        ``omega_n`` (rad/s); only the Coulomb term needs it.

    Returns
    -------
    float or numpy.ndarray
        The loss (dimensionless), shaped like ``amplitude``.
    """
    coefficients = np.array(
        [damping_ratio, quadratic_drag, coulomb_friction / natural_frequency**2]
    )
    return _regressors(amplitude) @ coefficients


@dataclass(frozen=True)
class SwingHalfCycles:
    """The extrema and zero crossings of a free swing, each refined by a local polynomial.

    Attributes
    ----------
    extremum_times, extremum_angles : numpy.ndarray
        Times (s) and measured angles (rad) of the extrema: the vertex of a
        parabola fitted over +/- 1/16 of a period around each.
    offset : float
        Rest angle ``theta_0`` (rad): the median of ``(P_k + 2 P_{k+1} + P_{k+2}) / 4``
        over three consecutive extrema (exact for a decrement linear in time).
    amplitudes : numpy.ndarray
        ``|P_k - theta_0|`` (rad).
    crossing_times : numpy.ndarray
        Times (s) the angle crosses ``theta_0``: a local straight-line fit.
    half_periods, half_period_amplitudes : numpy.ndarray
        Time between consecutive crossings (s) and the amplitude of the extremum
        between them (rad).
    natural_frequencies : numpy.ndarray
        ``2 K(sin^2(A/2)) / half_period`` (rad/s) of each half cycle: the
        small-amplitude ``omega_n`` of an undamped pendulum with that half period.
    natural_frequency : float
        Their median (rad/s).
    noise_std : float
        White-noise level of the record (rad), from its second differences.
    amplitude_std : float
        Scatter of one refined extremum (rad), from the parabola fits' residuals.
    quantization : float
        The step of a quantized record (rad, e.g. an encoder's), 0 if not quantized.
    """

    extremum_times: np.ndarray
    extremum_angles: np.ndarray
    offset: float
    amplitudes: np.ndarray
    crossing_times: np.ndarray
    half_periods: np.ndarray
    half_period_amplitudes: np.ndarray
    natural_frequencies: np.ndarray
    natural_frequency: float
    noise_std: float
    amplitude_std: float
    quantization: float = 0.0


def _quantization(x: np.ndarray) -> float:
    """The step of a record whose values lie on a grid (an encoder's), else 0 (rad)."""
    steps = np.abs(np.diff(x))
    steps = steps[steps > 0]
    if len(steps) == 0:
        return 0.0
    step = float(steps.min())
    counts = steps / step
    on_grid = np.all(np.abs(counts - np.round(counts)) < 1e-6 * np.maximum(1.0, counts))
    return step if on_grid else 0.0


def _local_fit(t: np.ndarray, x: np.ndarray, centre: int, half_width: int, degree: int):
    """Polynomial in ``t - t[centre]`` on ``centre +/- half_width``; None at the record's edge."""
    if centre - half_width < 0 or centre + half_width >= len(x):
        return None
    window = slice(centre - half_width, centre + half_width + 1)
    tau = t[window] - t[centre]
    coefficients, residual, *_ = np.polyfit(tau, x[window], degree, full=True)
    dof = max(1, 2 * half_width + 1 - degree - 1)
    scatter = float(np.sqrt(residual[0] / dof)) if len(residual) else 0.0
    return coefficients, scatter


def measure_half_cycles(t: np.ndarray, theta: np.ndarray) -> SwingHalfCycles:
    """Refined extrema, rest angle and zero crossings of a free swing.

    Lobes are found between crossings of the median with a hysteresis band
    (5 % of the largest excursion, at least five noise levels); partial lobes
    at the ends count if they turn round inside the record, so a recording
    that starts mid-swing keeps its first extremum.

    Parameters
    ----------
    t : array_like
        Sample times (s), uniformly spaced.
    theta : array_like
        Measured angle (rad).

    Returns
    -------
    SwingHalfCycles
        Extrema, crossings and the per-half-cycle ``omega_n`` (rad/s).

    Raises
    ------
    ValueError
        If the record is too short, not finite, not uniformly sampled, or does
        not oscillate (fewer than two crossings or two extrema).
    """
    t, x = _validated(t, theta)
    dt = t[1] - t[0]
    noise = _noise_std(x)
    centre = float(np.median(x))
    deviation = x - centre
    band = max(0.05 * float(np.max(np.abs(deviation))), 5.0 * noise)
    outside = np.flatnonzero(np.abs(deviation) > band)
    if len(outside) == 0:
        raise ValueError("free swing does not oscillate: no excursion above the noise")
    signs = np.sign(deviation[outside])
    switches = np.flatnonzero(signs[1:] != signs[:-1]) + 1
    if len(switches) < 2:
        raise ValueError(
            f"free swing does not oscillate: {len(switches)} crossings of its median, need 2"
        )
    half_samples = float(np.median(np.diff(outside[switches])))
    # Lobes: runs of samples outside the band with one sign.
    bounds = np.r_[0, switches, len(outside)]
    peak_width = max(2, int(round(half_samples / 8.0)))
    times, values, scatters = [], [], []
    for start, stop in zip(bounds[:-1], bounds[1:], strict=True):
        lobe = outside[start:stop]
        k = lobe[int(np.argmax(np.abs(deviation[lobe])))]
        fit = _local_fit(t, x, k, peak_width, 2)
        if fit is None:
            continue
        (a2, a1, a0), scatter = fit
        if a2 == 0.0 or abs(a1 / (2.0 * a2)) > peak_width * dt:
            continue  # no vertex inside the window: the lobe is cut by the record's end
        vertex = -a1 / (2.0 * a2)
        times.append(t[k] + vertex)
        values.append(a0 - a1 * a1 / (4.0 * a2))
        scatters.append(scatter)
    if len(values) < 2:
        raise ValueError(
            f"free swing does not oscillate: {len(values)} complete extrema found, need 2"
        )
    times, values = np.array(times), np.array(values)
    if len(values) >= 3:
        offset = float(np.median((values[:-2] + 2.0 * values[1:-1] + values[2:]) / 4.0))
    else:
        offset = float(np.mean(values))
    amplitudes = np.abs(values - offset)
    # Crossings of the offset: a straight line through +/- 1/40 period (at least 1 sample).
    y = x - offset
    sign_changes = np.flatnonzero(np.signbit(y[1:]) != np.signbit(y[:-1]))
    crossing_width = max(1, int(round(half_samples / 20.0)))
    crossings = []
    for i in range(len(times) - 1):
        inside = sign_changes[(t[sign_changes] > times[i]) & (t[sign_changes] < times[i + 1])]
        if len(inside) == 0:
            continue
        k = int(inside[len(inside) // 2])
        fit = _local_fit(t, x - offset, k, crossing_width, 1)
        if fit is None:
            continue
        (slope, intercept), _ = fit
        if slope != 0.0:
            crossings.append(t[k] - intercept / slope)
    crossings = np.array(crossings)
    lobe_amplitudes = []
    for a, b in zip(crossings[:-1], crossings[1:], strict=True):
        between = amplitudes[(times > a) & (times < b)]
        lobe_amplitudes.append(between[0] if len(between) == 1 else np.nan)
    lobe_amplitudes = np.array(lobe_amplitudes, dtype=float)
    half_periods = np.diff(crossings)
    good = np.isfinite(lobe_amplitudes) & (lobe_amplitudes < np.pi)
    half_periods, lobe_amplitudes = half_periods[good], lobe_amplitudes[good]
    frequencies = 2.0 * ellipk(np.sin(0.5 * lobe_amplitudes) ** 2) / half_periods
    if len(frequencies):
        natural_frequency = float(np.median(frequencies))
    else:  # a single half period between two extrema, at small amplitude
        natural_frequency = float(np.pi / np.median(np.diff(times)))
    return SwingHalfCycles(
        extremum_times=times,
        extremum_angles=values,
        offset=offset,
        amplitudes=amplitudes,
        crossing_times=crossings,
        half_periods=half_periods,
        half_period_amplitudes=lobe_amplitudes,
        natural_frequencies=frequencies,
        natural_frequency=natural_frequency,
        noise_std=noise,
        amplitude_std=float(np.median(scatters)) * np.sqrt(3.0 / (2 * peak_width + 1)),
        quantization=_quantization(x),
    )


@dataclass(frozen=True)
class FrictionLaw:
    """The friction law a free swing follows, from its extrema (see the module docstring).

    Attributes
    ----------
    law : str
        ``"viscous"``, ``"quadratic"``, ``"coulomb"``, ``"mixed"`` or ``"none"``.
    terms : tuple of str
        The terms of the selected fit, from :data:`FRICTION_TERMS`.
    damping_ratio, quadratic_drag, coulomb_friction : float
        The selected fit's ``zeta`` (dimensionless), ``c`` (1/rad) and ``mu``
        (rad/s^2); zero for a term left out.
    damping_ratio_std, quadratic_drag_std, coulomb_friction_std : float
        Their standard deviations, from the weighted least-squares covariance
        scaled by the residual variance (0 for a term left out).
    offset : float
        Rest angle ``theta_0`` (rad), corrected by the regression.
    natural_frequency : float
        ``omega_n`` (rad/s) used to turn ``mu / omega_n^2`` into ``mu``.
    criterion : dict
        BIC of every subset of terms, keyed by ``"+".join(terms)`` (``"none"``
        for the empty one); lower is better.
    fits : dict
        ``(zeta, c, mu)`` of every subset, same keys.
    amplitudes : numpy.ndarray
        Offset-corrected amplitudes ``A_k`` of the extrema (rad).
    extremum_times : numpy.ndarray
        Their times (s).
    """

    law: str
    terms: tuple
    damping_ratio: float
    quadratic_drag: float
    coulomb_friction: float
    damping_ratio_std: float
    quadratic_drag_std: float
    coulomb_friction_std: float
    offset: float
    natural_frequency: float
    criterion: dict = field(default_factory=dict)
    fits: dict = field(default_factory=dict)
    amplitudes: np.ndarray = field(default_factory=lambda: np.zeros(0))
    extremum_times: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``law``, ``terms``, the coefficients and their standard deviations
            (dimensionless, 1/rad, rad/s^2), ``offset`` (rad),
            ``natural_frequency`` (rad/s) and ``criterion``.
        """
        names = (
            "damping_ratio",
            "quadratic_drag",
            "coulomb_friction",
            "damping_ratio_std",
            "quadratic_drag_std",
            "coulomb_friction_std",
            "offset",
            "natural_frequency",
        )
        out = {"law": self.law, "terms": list(self.terms)}
        out.update({name: float(getattr(self, name)) for name in names})
        out["criterion"] = {k: float(v) for k, v in self.criterion.items()}
        return out


def model_key(terms) -> str:
    """Key of a subset of :data:`FRICTION_TERMS` in :attr:`FrictionLaw.criterion`.

    Parameters
    ----------
    terms : sequence of str
        Friction terms, in the order of :data:`FRICTION_TERMS`.

    Returns
    -------
    str
        ``"+".join(terms)``, or ``"none"`` for no term.
    """
    return "+".join(terms) if terms else "none"


def law_name(terms) -> str:
    """The name of the law a subset of terms makes.

    Parameters
    ----------
    terms : sequence of str
        Friction terms, from :data:`FRICTION_TERMS`.

    Returns
    -------
    str
        ``"none"``, the single term's name, or ``"mixed"``.
    """
    if not terms:
        return "none"
    return terms[0] if len(terms) == 1 else "mixed"


#: A term must lower the BIC by more than this to be kept (Kass & Raftery's "positive" evidence).
BIC_MARGIN = 2.0


def select_model(criterion: dict) -> str:
    """The parsimonious choice: fewest terms among models within :data:`BIC_MARGIN` of the best.

    Parameters
    ----------
    criterion : dict
        BIC by model key (see :func:`model_key`).

    Returns
    -------
    str
        The chosen key; among equally small models, the lowest BIC.
    """
    lowest = min(criterion.values())
    close = [key for key, value in criterion.items() if value <= lowest + BIC_MARGIN]

    def size(key):
        return 0 if key == "none" else key.count("+") + 1

    return min(close, key=lambda key: (size(key), criterion[key]))


def identify_friction_law(
    t: np.ndarray, theta: np.ndarray, *, natural_frequency: float | None = None
) -> FrictionLaw:
    """Tell viscous, quadratic and Coulomb friction apart from a free swing's decrements.

    Parameters
    ----------
    t : array_like
        Sample times (s), uniformly spaced.
    theta : array_like
        Measured angle (rad); it may start mid-swing.
    natural_frequency : float, optional
        ``omega_n`` (rad/s); by default the median of the half periods'
        amplitude-corrected estimates (:func:`measure_half_cycles`).

    Returns
    -------
    FrictionLaw
        The law of lowest BIC, its coefficients and every candidate's BIC.

    Raises
    ------
    ValueError
        For a bad record (see :func:`measure_half_cycles`) or fewer than four
        extrema.
    """
    cycles = measure_half_cycles(t, theta)
    return friction_law_from_half_cycles(cycles, natural_frequency or cycles.natural_frequency)


def friction_law_from_half_cycles(
    cycles: SwingHalfCycles, natural_frequency: float
) -> FrictionLaw:
    """:func:`identify_friction_law` on half cycles already measured.

    Parameters
    ----------
    cycles : SwingHalfCycles
        From :func:`measure_half_cycles`.
    natural_frequency : float
        ``omega_n`` (rad/s), to turn ``mu / omega_n^2`` into ``mu``.

    Returns
    -------
    FrictionLaw
        As :func:`identify_friction_law`.

    Raises
    ------
    ValueError
        If there are fewer than four extrema.
    """
    amplitudes = cycles.amplitudes
    n = len(amplitudes)
    if n < MIN_EXTREMA:
        raise ValueError(
            f"friction law needs at least {MIN_EXTREMA} extrema, the free swing has {n}"
        )
    signs = np.sign(cycles.extremum_angles - cycles.offset)
    per_half_swing = _half_swing_regressors(amplitudes[:-1], amplitudes[1:])
    cumulative = np.vstack([np.zeros(3), np.cumsum(per_half_swing, axis=0)])
    # cos A_k = alpha - s_k delta sin A_k + sum_j<k regressors_j . (zeta, c, mu / wn^2)
    sines = np.sin(amplitudes)
    weights = 1.0 / np.maximum(np.abs(sines), 0.05)
    target = np.cos(amplitudes) * weights
    base = np.column_stack([np.ones(n), -signs * sines])
    criterion, fits, solutions = {}, {}, {}
    for size in range(4):
        for terms in combinations(FRICTION_TERMS, size):
            columns = [FRICTION_TERMS.index(term) for term in terms]
            design = np.column_stack([base, cumulative[:, columns]]) * weights[:, None]
            lower = np.r_[-np.inf, -np.inf, np.zeros(size)]
            solution = lsq_linear(design, target, bounds=(lower, np.inf), method="bvls")
            residual = design @ solution.x - target
            rss = max(float(residual @ residual), 1e-300)
            key = model_key(terms)
            criterion[key] = n * np.log(rss / n) + design.shape[1] * np.log(n)
            coefficients = np.zeros(3)
            coefficients[columns] = solution.x[2:]
            coefficients[2] *= natural_frequency**2
            fits[key] = tuple(float(c) for c in coefficients)
            solutions[key] = (terms, design, solution.x, rss)
    best = select_model(criterion)
    terms, design, x, rss = solutions[best]
    stds = np.zeros(3)
    dof = n - design.shape[1]
    if dof > 0:
        covariance = np.linalg.pinv(design.T @ design) * rss / dof
        columns = [FRICTION_TERMS.index(term) for term in terms]
        stds[columns] = np.sqrt(np.diag(covariance)[2:])
        stds[2] *= natural_frequency**2
    zeta, c, mu = fits[best]
    return FrictionLaw(
        law=law_name(terms),
        terms=tuple(terms),
        damping_ratio=zeta,
        quadratic_drag=c,
        coulomb_friction=mu,
        damping_ratio_std=float(stds[0]),
        quadratic_drag_std=float(stds[1]),
        coulomb_friction_std=float(stds[2]),
        offset=cycles.offset + float(x[1]),
        natural_frequency=float(natural_frequency),
        criterion=criterion,
        fits=fits,
        amplitudes=amplitudes - signs * float(x[1]),
        extremum_times=cycles.extremum_times,
    )


def friction_law_figure_data(law: FrictionLaw, points: int = 100) -> dict[str, pd.DataFrame]:
    """The diagnostic figure's data: equivalent damping ratio per half cycle against amplitude.

    A half cycle from ``A_k`` to ``A_{k+1}`` has the equivalent viscous
    damping ratio ``zeta_eq = (cos A_{k+1} - cos A_k) / (2 S)``, with ``S``
    the swing action at the half cycle's energy (see :func:`swing_action`):
    ``ln(A_k / A_{k+1}) / pi`` at small amplitude. Viscous friction gives a
    flat ``zeta_eq``, Coulomb friction one falling as ``2 mu / (pi omega_n^2 A)``
    and drag one rising as ``4 c A / (3 pi)``.

    Parameters
    ----------
    law : FrictionLaw
        The result of :func:`identify_friction_law`.
    points : int
        Points of each law's curve.

    Returns
    -------
    dict
        ``"half_cycles"``: a DataFrame with ``amplitude`` (rad, mean of the
        two extrema), ``decrement`` (rad, ``A_k - A_{k+1}``) and
        ``equivalent_damping_ratio`` (dimensionless); ``"laws"``: a DataFrame
        with ``amplitude`` (rad) and one column per single-term fit
        (``viscous``, ``quadratic``, ``coulomb``) and ``selected``, each the
        equivalent damping ratio of that fit (dimensionless).
    """
    a = law.amplitudes
    action = _half_swing_regressors(a[:-1], a[1:])[:, 0]
    half_cycles = pd.DataFrame(
        {
            "amplitude": 0.5 * (a[:-1] + a[1:]),
            "decrement": a[:-1] - a[1:],
            "equivalent_damping_ratio": (np.cos(a[1:]) - np.cos(a[:-1])) / action,
        }
    )
    grid = np.linspace(max(1e-3, 0.8 * a.min()), min(np.pi - 1e-3, 1.1 * a.max()), points)
    curves = {"amplitude": grid}
    denominator = 2.0 * swing_action(grid)
    keys = {term: term for term in FRICTION_TERMS} | {"selected": model_key(law.terms)}
    for column, key in keys.items():
        zeta, c, mu = law.fits[key]
        loss = half_cycle_energy_loss(grid, zeta, c, mu, law.natural_frequency)
        curves[column] = loss / denominator
    return {"half_cycles": half_cycles, "laws": pd.DataFrame(curves)}
