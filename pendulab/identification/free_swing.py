"""Nonlinear identification of a pendulum's free swing, from any release, with real friction.

The model is the pendulum itself,

    theta'' = -omega_n^2 sin(theta - theta_0) - 2 zeta omega_n theta'
              - c |theta'| theta' - mu sgn(theta'),

with ``theta`` as the sensor reads it (``theta_0`` is the sensor's offset,
the reading at rest), integrated from an estimated state, so the record may
start mid-swing and the release may reach the inverted position. ``omega_n``
is the small-amplitude natural frequency ``sqrt(g / l)`` at every amplitude.
Dry friction has its exact sign: at each
reversal the sign flips, or the swing sticks for good where gravity cannot
overcome it (``omega_n^2 |sin(theta - theta_0)| <= mu``), as a real pendulum does.

**Fit.** The swing is integrated from its first extremum, at rest at
``theta_ref`` at time ``t_ref`` (both estimated with the rest), forward and
backward to every sample, with its sensitivities to the seven parameters, by
:func:`pendulab.identification.swing_model.swing_trajectory` (an RK4 with
exact reversals: 3.6 ms per evaluation with the Jacobian, where
:func:`scipy.integrate.odeint` on the 16 variational states takes 30 ms);
:func:`scipy.optimize.least_squares` (``trf``, friction coefficients ``>= 0``)
fits the model to the record. Guesses come from
:mod:`pendulab.identification.friction_law`: ``omega_n`` from the zero-crossing
half periods with the large-amplitude correction ``2 K(sin^2(A/2))``, the
friction coefficients from the peak decrements, the reference state from the
first refined extremum.

**Decimation.** Records sampled faster than :data:`SAMPLES_PER_PERIOD` per
small-amplitude period are smoothed by a Savitzky-Golay filter (degree 4,
``2 q + 1`` samples, exact for polynomials to degree 4, so it neither delays
nor attenuates the swing) and kept every ``q``-th sample, ``q`` the largest
integer keeping 64 samples per period. A 5 s recording at 1 kHz keeps ~500.

**Friction model (``friction="auto"``).** Every subset of
``("viscous", "quadratic", "coulomb")`` is fitted (but those the half-cycle
test of :mod:`~pendulab.identification.friction_law` puts more than
:data:`PRESCREEN_MARGIN` above its best: the all-terms model and that test's
choice always are), each from that test's coefficients for it, and scored by
``BIC = n_eff ln(RSS / n) + k ln(n_eff)``, where ``n_eff = n / tau`` discounts
the residuals' correlation (``tau``: their integrated autocorrelation time,
Bartlett-weighted over one period, from the all-terms fit). The model chosen
is the one with the fewest terms within 2 of the lowest BIC
(:func:`pendulab.identification.friction_law.select_model`); a chosen term
under two standard deviations is flagged in the warnings.

**Uncertainties.** The covariance is the sandwich ``(J^T J)^-1 J^T Omega J
(J^T J)^-1`` with ``Omega`` from the residuals' autocovariance
(Bartlett-tapered over one period: a residual-whiteness correction that
inflates the white-noise covariance when the residuals are coloured, as with
encoder steps, a filtered sensor or model error), never below the white-noise
covariance; to it is added the variance of the estimates across the
candidate friction models, weighted by ``exp(-Delta BIC / 2)`` (the
uncertainty of the model choice), and, if the sensor's gain is uncertain
(``scale_uncertainty``), the estimates' shift for that gain error.

**Measured** (``tests/identification/test_free_swing.py``, ``benchmarks/free_swing.py``):
on 5 s at 1 kHz read by a 0.09-degree encoder or with 0.1-degree noise, starting
mid-swing, releases of 20 to 160 degrees, ``omega_n`` is within 2.3e-5 of the
truth, a single friction law's coefficient within 0.1 % and viscous plus dry
friction within 3 %, the law is named right, the 2-sigma interval covers the
error in 93-100 % of seeded repetitions, and a fit takes 0.05-0.16 s.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np
from scipy.optimize import least_squares
from scipy.signal import savgol_filter
from scipy.stats import chi2

from .friction_law import (
    FRICTION_TERMS,
    FrictionLaw,
    _validated,
    friction_law_from_half_cycles,
    law_name,
    measure_half_cycles,
    model_key,
    select_model,
)
from .release import held_samples
from .swing_model import swing_trajectory

__all__ = ["SAMPLES_PER_PERIOD", "PRESCREEN_MARGIN", "FreeSwingFit", "fit_free_swing"]

# Parameter vector: omega_n, zeta, c, mu, theta_0, theta_ref, t_ref.

#: Samples per small-amplitude period kept by the decimation.
SAMPLES_PER_PERIOD = 64

#: ``ftol``, ``xtol`` and ``gtol`` of :func:`scipy.optimize.least_squares`.
TOLERANCE = 1e-8

#: Most model evaluations of one friction model's least squares.
MAX_EVALUATIONS = 60

#: A friction model whose half-cycle BIC (:mod:`~pendulab.identification.friction_law`) is
#: this far above the best is not refitted by ``friction="auto"``.
PRESCREEN_MARGIN = 40.0

#: Fewest samples to fit, after decimation.
MIN_FIT_SAMPLES = 12

#: Lags of the Ljung-Box whiteness statistic.
WHITENESS_LAGS = 20

_FRICTION_INDEX = {"viscous": 1, "quadratic": 2, "coulomb": 3}


@dataclass(frozen=True)
class FreeSwingFit:
    """Nonlinear fit of a pendulum's free swing (see the module docstring).

    Attributes
    ----------
    natural_frequency, natural_frequency_std : float
        Small-amplitude ``omega_n = sqrt(g / l)`` and its standard deviation (rad/s).
    damping_ratio, damping_ratio_std : float
        Viscous ``zeta`` and its standard deviation (dimensionless).
    quadratic_drag, quadratic_drag_std : float
        Drag ``c`` of ``c |theta'| theta'`` and its standard deviation (1/rad).
    coulomb_friction, coulomb_friction_std : float
        Dry friction ``mu`` of ``mu sgn(theta')`` and its standard deviation (rad/s^2).
    offset, offset_std : float
        Sensor offset ``theta_0``, the reading at rest, and its standard deviation (rad).
    initial_angle, initial_angle_std : float
        Fitted angle at the first sample, as read, and its standard deviation (rad).
    initial_rate, initial_rate_std : float
        Fitted angular velocity at the first sample and its standard deviation (rad/s).
    friction_terms : tuple of str
        The friction terms of the chosen model.
    friction_law : str
        ``"viscous"``, ``"quadratic"``, ``"coulomb"``, ``"mixed"`` or ``"none"``.
    criterion : dict
        BIC of every fitted friction model, by key (``"viscous+coulomb"``, ...).
    candidates : dict
        ``(omega_n, zeta, c, mu)`` of every fitted friction model, same keys.
    amplitude : float
        Largest ``|theta - theta_0|`` of the fitted swing over the record (rad): at its
        first extremum, or at the first sample if that is higher.
    residual_std : float
        Root mean square of the residuals of the decimated record (rad).
    noise_std : float
        White-noise level of the raw record (rad), from its second differences.
    whiteness_statistic, whiteness_pvalue : float
        Ljung-Box ``Q`` of the residuals over 20 lags and its p-value (chi^2,
        20 degrees of freedom): a small p-value means coloured residuals.
    variance_inflation : float
        ``omega_n``'s variance from the autocorrelation-corrected sandwich over
        its white-noise variance (1 for white residuals).
    effective_samples : float
        ``n_eff`` of the BIC.
    samples : int
        Samples fitted, after decimation.
    decimation : int
        ``q``: one sample kept in ``q``.
    start_time, end_time : float
        The window fitted (s): the first and last samples.
    held : float
        How long the record shows the pendulum held still before its release (s), left
        out of the fit (:mod:`~pendulab.identification.release`); 0 if it starts in motion.
    reference_time, reference_angle : float
        The first extremum of the fitted swing, where it is at rest: time (s)
        and angle as read (rad).
    step : float
        The integrator's largest step (s).
    evaluations : int
        Model evaluations, over every friction model fitted.
    converged : bool
        Whether the chosen model's least squares converged.
    warnings : tuple of str
        Anything that makes the numbers less trustworthy, one sentence each.
    """

    natural_frequency: float
    natural_frequency_std: float
    damping_ratio: float
    damping_ratio_std: float
    quadratic_drag: float
    quadratic_drag_std: float
    coulomb_friction: float
    coulomb_friction_std: float
    offset: float
    offset_std: float
    initial_angle: float
    initial_angle_std: float
    initial_rate: float
    initial_rate_std: float
    friction_terms: tuple
    friction_law: str
    criterion: dict
    candidates: dict
    amplitude: float
    residual_std: float
    noise_std: float
    whiteness_statistic: float
    whiteness_pvalue: float
    variance_inflation: float
    effective_samples: float
    samples: int
    decimation: int
    start_time: float
    end_time: float
    reference_time: float
    reference_angle: float
    step: float
    evaluations: int
    converged: bool
    warnings: tuple = ()
    held: float = 0.0

    def simulate(self, t: np.ndarray) -> np.ndarray:
        """The fitted swing at times ``t``.

        Parameters
        ----------
        t : array_like
            Times (s), increasing.

        Returns
        -------
        numpy.ndarray
            The angle as the sensor would read it, without noise (rad).
        """
        t = np.asarray(t, dtype=float)
        p = np.array(
            [
                self.natural_frequency,
                self.damping_ratio,
                self.quadratic_drag,
                self.coulomb_friction,
                self.offset,
                self.reference_angle,
                self.reference_time,
            ]
        )
        angle, _, _, _ = swing_trajectory(p, t, self.step, sensitivities=False)
        return angle

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            Every attribute (rad, rad/s, rad/s^2, s, dimensionless, as above);
            ``friction_terms`` and ``warnings`` as lists.
        """
        out = {}
        for name in self.__dataclass_fields__:
            value = getattr(self, name)
            if isinstance(value, tuple):
                out[name] = list(value)
            elif isinstance(value, dict):
                out[name] = {
                    k: ([float(x) for x in v] if isinstance(v, tuple) else float(v))
                    for k, v in value.items()
                }
            elif isinstance(value, (bool, str)):
                out[name] = value
            elif isinstance(value, (int, np.integer)):
                out[name] = int(value)
            else:
                out[name] = float(value)
        return out


def _decimated(t: np.ndarray, x: np.ndarray, natural_frequency: float):
    """``(q, t, x)``: the Savitzky-Golay-smoothed record kept every ``q``-th sample."""
    dt = t[1] - t[0]
    q = max(1, int(2.0 * np.pi / natural_frequency / (SAMPLES_PER_PERIOD * dt)))
    if q >= 3 and len(x) > 2 * q + 1:
        x = savgol_filter(x, 2 * q + 1, 4, mode="interp")
    return q, t[::q], x[::q]


def _autocorrelation(r: np.ndarray, lags: int) -> np.ndarray:
    """Autocorrelation of ``r`` at lags ``0..lags``, averaged over the whole record."""
    n = len(r)
    spectrum = np.fft.rfft(r - r.mean(), 2 * n)
    autocovariance = np.fft.irfft(spectrum * np.conj(spectrum))[: lags + 1] / n
    return autocovariance / autocovariance[0] if autocovariance[0] > 0 else autocovariance


def _sandwich(jac: np.ndarray, r: np.ndarray, lags: int) -> np.ndarray:
    """``J^T Omega J``, ``Omega`` Toeplitz of the residuals' autocovariance, Bartlett-tapered."""
    n = len(r)
    rho = _autocorrelation(r, lags) * float(r @ r) / n
    meat = rho[0] * (jac.T @ jac)
    for lag in range(1, min(lags, n - 1) + 1):
        cross = jac[lag:].T @ jac[:-lag]
        meat += (1.0 - lag / (lags + 1.0)) * rho[lag] * (cross + cross.T)
    return meat


@dataclass
class _Candidate:
    """One friction model's least-squares fit (internal)."""

    terms: tuple
    params: np.ndarray
    residuals: np.ndarray
    jacobian: np.ndarray
    rate_row: np.ndarray
    converged: bool
    free: np.ndarray
    evaluations: int


def _fit_candidate(terms, start, t_fit, y_fit, h_max) -> _Candidate:
    """Least squares of one friction model from the full parameter vector ``start``."""
    free = np.array([0, *sorted(_FRICTION_INDEX[term] for term in terms), 4, 5, 6])
    params = np.array(start, dtype=float)
    params[[i for i in (1, 2, 3) if i not in free]] = 0.0
    cache = {}

    def evaluate(z):
        key = z.tobytes()
        if key not in cache:
            cache.clear()
            p = params.copy()
            p[free] = z
            angle, _, sens, rate_sens = swing_trajectory(p, t_fit, h_max)
            cache[key] = (angle - y_fit, sens[:, free], rate_sens[0, free])
        return cache[key]

    lower = np.full(len(free), -np.inf)
    lower[0] = 0.05 * params[0]
    lower[np.isin(free, (1, 2, 3))] = 0.0
    result = least_squares(
        lambda z: evaluate(z)[0],
        np.maximum(params[free], lower),
        jac=lambda z: evaluate(z)[1],
        bounds=(lower, np.inf),
        method="trf",
        x_scale="jac",
        ftol=TOLERANCE,
        xtol=TOLERANCE,
        gtol=TOLERANCE,
        max_nfev=MAX_EVALUATIONS,
    )
    p = params.copy()
    p[free] = result.x
    residuals, jacobian, rate_row = evaluate(result.x)
    return _Candidate(
        tuple(terms), p, residuals, jacobian, rate_row, result.status > 0, free, result.nfev
    )


def _friction_sets(friction) -> list[tuple]:
    """The friction models to fit: every subset for ``"auto"`` (all terms first), else the one."""
    if isinstance(friction, str) and friction == "auto":
        return [c for size in (3, 2, 1, 0) for c in combinations(FRICTION_TERMS, size)]
    if isinstance(friction, str) and friction == "none":
        return [()]
    terms = (friction,) if isinstance(friction, str) else tuple(friction)
    unknown = [term for term in terms if term not in FRICTION_TERMS]
    if unknown:
        raise ValueError(
            f"unknown friction term {unknown[0]!r}: choose from {', '.join(FRICTION_TERMS)}"
        )
    return [tuple(term for term in FRICTION_TERMS if term in terms)]


def _whiteness(r: np.ndarray) -> tuple[float, float]:
    """Ljung-Box ``Q`` of the residuals over :data:`WHITENESS_LAGS` lags and its p-value."""
    n = len(r)
    lags = max(1, min(WHITENESS_LAGS, n // 5))
    rho = _autocorrelation(r, lags)[1:]
    q = float(n * (n + 2) * np.sum(rho**2 / (n - np.arange(1, lags + 1))))
    return q, float(chi2.sf(q, lags))


def fit_free_swing(
    t: np.ndarray,
    theta: np.ndarray,
    *,
    friction: str | tuple = "auto",
    scale_uncertainty: float = 0.0,
) -> FreeSwingFit:
    """Identify a pendulum from a free swing: ``omega_n``, friction, offset and initial state.

    Parameters
    ----------
    t : array_like
        Sample times (s), uniformly spaced.
    theta : array_like
        Measured angle (rad), as read by the sensor: any offset, any
        amplitude below the inverted position, starting anywhere in the swing
        or held still before the release (those samples are left out).
    friction : "auto", str or tuple of str
        ``"auto"`` chooses the friction terms by the BIC rule of the module
        docstring; otherwise the terms to fit, from ``"viscous"``,
        ``"quadratic"`` and ``"coulomb"`` (``()`` or ``"none"`` for none).
    scale_uncertainty : float
        Relative standard uncertainty of the sensor's gain (dimensionless):
        0 for an encoder, whose steps are exact; ~0.01 for the rig's
        complementary-filter IMU (its gain at the swing is 0.9 % low). Through
        the amplitude dependence of the period, a gain error ``kappa`` moves
        the estimates by ``(J^T J)^-1 J^T (kappa (theta - theta_0))``, which is
        added to their variance.

    Returns
    -------
    FreeSwingFit
        Estimates with standard deviations, the friction model chosen, the
        criterion values and warnings.

    Raises
    ------
    ValueError
        If the record is too short, not finite, not uniformly sampled, does not
        oscillate (fewer than two extrema), swings over the top, or
        ``friction`` names an unknown term.
    """
    sets = _friction_sets(friction)
    if not (np.isfinite(scale_uncertainty) and scale_uncertainty >= 0):
        raise ValueError(f"scale_uncertainty must be >= 0, got {scale_uncertainty:g}")
    t, x = _validated(t, theta)
    t_start = float(t[0])
    cycles = measure_half_cycles(t, x)
    held = held_samples(t, x, cycles)
    if held:  # the samples before the release are not a free swing
        t, x = t[held:], x[held:]
        cycles = measure_half_cycles(t, x)
    if np.max(cycles.amplitudes) >= 0.99 * np.pi:
        raise ValueError("free swing goes over the top: amplitude of pi rad or more")
    notes = []
    wn0 = cycles.natural_frequency
    law: FrictionLaw | None = None
    if len(cycles.amplitudes) >= 4:
        law = friction_law_from_half_cycles(cycles, wn0)
    else:
        notes.append(
            f"only {len(cycles.amplitudes)} extrema: the friction starts from zero and is "
            "poorly determined"
        )
    q, t_fit, y_fit = _decimated(t, x, wn0)
    if len(t_fit) < MIN_FIT_SAMPLES:
        raise ValueError(
            f"free swing too short: {len(t_fit)} samples after decimation, need {MIN_FIT_SAMPLES}"
        )
    h_max = 2.0 * np.pi / (SAMPLES_PER_PERIOD * wn0)
    offset0 = law.offset if law is not None else cycles.offset
    base = np.array(
        [wn0, 0.0, 0.0, 0.0, offset0, cycles.extremum_angles[0], cycles.extremum_times[0]]
    )
    if law is not None and len(sets) > 1:
        # Pre-screen: a model the decrements reject outright is not refitted (the all-terms
        # one and the decrements' own choice always are).
        lowest = min(law.criterion.values())
        sets = [
            terms
            for k, terms in enumerate(sets)
            if k == 0
            or terms == law.terms
            or law.criterion[model_key(terms)] <= lowest + PRESCREEN_MARGIN
        ]
    fitted: dict[str, _Candidate] = {}
    for terms in sets:
        start = base.copy()
        if law is not None:
            start[1:4] = law.fits[model_key(terms)]
        if fitted:  # the all-terms fit's frequency, offset and reference state
            start[[0, 4, 5, 6]] = next(iter(fitted.values())).params[[0, 4, 5, 6]]
        fitted[model_key(terms)] = _fit_candidate(terms, start, t_fit, y_fit, h_max)

    n = len(y_fit)
    lags = max(1, min(n // 4, int(round(2.0 * np.pi / wn0 / (t_fit[1] - t_fit[0])))))
    rho = _autocorrelation(next(iter(fitted.values())).residuals, lags)
    tau = 1.0 + 2.0 * float(np.sum((1.0 - np.arange(1, lags + 1) / (lags + 1.0)) * rho[1:]))
    n_eff = float(np.clip(n / max(tau, 1.0), 10.0, n))
    criterion = {}
    for key, candidate in fitted.items():
        rss = max(float(candidate.residuals @ candidate.residuals), 1e-300)
        criterion[key] = n_eff * np.log(rss / n) + len(candidate.free) * np.log(n_eff)
    chosen = fitted[select_model(criterion)]
    p, r, jac = chosen.params, chosen.residuals, chosen.jacobian

    # Covariance: the residuals' autocorrelation (HAC sandwich), never below white noise.
    variance = float(r @ r) / max(1, n - jac.shape[1])
    bread = np.linalg.pinv(jac.T @ jac)
    white = bread * variance
    robust = bread @ _sandwich(jac, r, lags) @ bread
    inflation = float(robust[0, 0] / white[0, 0]) if white[0, 0] > 0 else 1.0
    std = np.zeros(7)
    std[chosen.free] = np.sqrt(np.maximum(np.diag(robust), np.diag(white)))
    # The model choice: the candidates' spread, weighted by exp(-dBIC / 2).
    best = criterion[model_key(chosen.terms)]
    weights = {key: np.exp(-0.5 * (value - best)) for key, value in criterion.items()}
    total = sum(weights.values())
    spread = sum(w / total * (fitted[k].params[:5] - p[:5]) ** 2 for k, w in weights.items())
    std[:5] = np.sqrt(std[:5] ** 2 + spread)
    model = y_fit + r
    # The sensor's gain: data scaled by (1 + kappa) about the offset.
    gain_shift = np.zeros(7)
    gain_shift[chosen.free] = scale_uncertainty * (bread @ (jac.T @ (model - p[4])))
    std = np.sqrt(std**2 + gain_shift**2)
    robust = robust + np.outer(gain_shift[chosen.free], gain_shift[chosen.free])
    grad_angle, grad_rate = jac[0], chosen.rate_row

    def spread_of(gradient):
        return float(np.sqrt(max(gradient @ robust @ gradient, gradient @ white @ gradient, 0.0)))

    _, rate, _, _ = swing_trajectory(p, t_fit[:1], h_max, sensitivities=False)
    q_stat, p_value = _whiteness(r)

    if p_value < 0.01:
        widened = (
            f"widened x{np.sqrt(inflation):.2g} for their correlation"
            if inflation > 1.05
            else "not widened (the correlation does not lengthen them)"
        )
        notes.append(
            f"coloured residuals (Ljung-Box p = {p_value:.2g}): the standard deviations are "
            + widened
        )
    for term in chosen.terms:
        i = _FRICTION_INDEX[term]
        if p[i] < 2.0 * std[i]:
            notes.append(
                f"the {term} term is below two standard deviations ({p[i]:.3g} +/- "
                f"{std[i]:.2g}): the friction law is uncertain"
            )
    if not chosen.converged:
        notes.append("the least squares did not converge: the estimates may be off")
    periods = (t_fit[-1] - t_fit[0]) * p[0] / (2.0 * np.pi)
    if periods < 2.0:
        notes.append(f"the record spans {periods:.2g} periods: friction is poorly determined")
    floor = max(cycles.noise_std, cycles.quantization / np.sqrt(12.0))
    if floor > 0 and np.sqrt(variance) > 5.0 * floor and p_value < 0.01:
        notes.append(
            f"the residuals ({np.sqrt(variance):.2g} rad) are {np.sqrt(variance) / floor:.0f} "
            "times the sample-to-sample noise and correlated: the sensor filters its noise, "
            "or the model misses part of the motion"
        )
    return FreeSwingFit(
        natural_frequency=float(p[0]),
        natural_frequency_std=float(std[0]),
        damping_ratio=float(p[1]),
        damping_ratio_std=float(std[1]),
        quadratic_drag=float(p[2]),
        quadratic_drag_std=float(std[2]),
        coulomb_friction=float(p[3]),
        coulomb_friction_std=float(std[3]),
        offset=float(p[4]),
        offset_std=float(std[4]),
        initial_angle=float(model[0]),
        initial_angle_std=spread_of(grad_angle),
        initial_rate=float(rate[0]),
        initial_rate_std=spread_of(grad_rate),
        friction_terms=chosen.terms,
        friction_law=law_name(chosen.terms),
        criterion={key: float(v) for key, v in criterion.items()},
        candidates={key: tuple(float(v) for v in c.params[:4]) for key, c in fitted.items()},
        amplitude=float(max(abs(p[5] - p[4]), np.max(np.abs(model - p[4])))),
        residual_std=float(np.sqrt(np.mean(r**2))),
        noise_std=cycles.noise_std,
        whiteness_statistic=q_stat,
        whiteness_pvalue=p_value,
        variance_inflation=inflation,
        effective_samples=n_eff,
        samples=n,
        decimation=q,
        start_time=float(t_fit[0]),
        end_time=float(t_fit[-1]),
        reference_time=float(p[6]),
        reference_angle=float(p[5]),
        step=float(h_max),
        evaluations=sum(c.evaluations for c in fitted.values()),
        converged=chosen.converged,
        warnings=tuple(notes),
        held=float(t[0] - t_start) if held else 0.0,
    )
