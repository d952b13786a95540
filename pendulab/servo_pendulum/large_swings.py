"""Large swings and dry friction: the pendulum from any release (chapter 1's last section).

The report identifies its pendulum from a release inside ±30°, recorded from
the release, as a linear second-order system. A real rig is rarely used that
way: it is released from wherever the hand lets go, the recording starts
when someone presses the button, and the bearing adds dry friction. This
module runs the book's estimators on such recordings, synthesized from
:data:`BENCH_TRUTH`, an encoder bench modelled on a real one (0.09° steps,
1 kHz, 5 s per recording, each starting mid-swing):

* :func:`release_sweep`: ``omega_n`` from the linear model, the damped-sinusoid
  fit with its amplitude law and the nonlinear free-swing fit, against the
  release amplitude;
* :func:`friction_law_cases`: the half-cycle friction-law diagnostic and the
  nonlinear fit on three truths, each with one friction law;
* :func:`held_start_case`: a recording started before the release.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from ..data import Recording
from ..identification.damped_sinusoid import fit_damped_sinusoid
from ..identification.free_swing import FreeSwingFit, fit_free_swing
from ..identification.friction_law import FrictionLaw, identify_friction_law
from ..notation import number
from ..sensors import Encoder
from .experiments import Experiment, simulate_experiment
from .free_response import FreeResponseIdentification, identify_free_response
from .models import pendulum_period_ratio
from .truth import PendulumTruth, TruthModel

__all__ = [
    "BENCH_TRUTH",
    "BENCH_RELEASES",
    "RECORDING_START",
    "DURATION",
    "FRICTION_CASES",
    "bench_recording",
    "release_sweep",
    "ESTIMATORS",
    "release_errors",
    "release_table",
    "FrictionCase",
    "friction_law_cases",
    "friction_case_table",
    "friction_case_errors",
    "held_start_case",
]

#: The encoder bench: ``omega_n`` = 10.9 rad/s (an equivalent length of 8.3 cm), viscous
#: ``zeta`` = 0.004, dry friction ``mu`` = 0.35 rad/s² (0.67° of amplitude lost per
#: cycle), no drag; a 0.09° encoder whose zero is 0.02 rad off the rest, read at 1 kHz.
BENCH_TRUTH = TruthModel(
    pendulum=PendulumTruth(
        natural_frequency=10.9, damping_ratio=0.004, quadratic_drag=0.0, coulomb_friction=0.35
    ),
    sample_time=1e-3,
    encoder=Encoder(resolution=float(np.deg2rad(0.09)), zero_angle=-0.02),
    seed=20261213,
)

#: The releases of :func:`release_sweep` (rad): 10° to 160°.
BENCH_RELEASES = tuple(np.deg2rad([10.0, 20.0, 30.0, 45.0, 60.0, 80.0, 100.0, 130.0, 160.0]))

#: Time from the release to the first sample (s): every bench recording starts mid-swing.
RECORDING_START = 0.37

#: Length of a bench recording (s).
DURATION = 5.0

#: One truth per friction law for :func:`friction_law_cases`: the bench's pendulum with
#: viscous friction only, air drag only, or dry friction only, each strong enough to shrink
#: a 90° swing by a factor of two or more in 8 s, so that the laws' shapes show.
FRICTION_CASES = {
    "viscous": PendulumTruth(10.9, damping_ratio=0.015, quadratic_drag=0.0),
    "quadratic": PendulumTruth(10.9, damping_ratio=0.0, quadratic_drag=0.03),
    "coulomb": PendulumTruth(10.9, damping_ratio=0.0, quadratic_drag=0.0, coulomb_friction=2.0),
}


def bench_recording(
    release: float,
    *,
    truth: TruthModel = BENCH_TRUTH,
    recording_start: float = RECORDING_START,
    duration: float = DURATION,
    seed: int | None = None,
) -> Recording:
    """A free swing of the bench, as its encoder records it.

    Parameters
    ----------
    release : float
        Release angle (rad).
    truth : TruthModel
        The rig (its pendulum, encoder and sample time).
    recording_start : float
        Time from the release to the first sample (s); negative: the recording
        starts that long before the release, the pendulum held still.
    duration : float
        Length of the recording (s).
    seed : int, optional
        Seed of the sensor noise; ``truth.seed`` by default.

    Returns
    -------
    Recording
        Columns ``t`` (s) and ``theta`` (rad).
    """
    experiment = Experiment(
        "bench", "pendulum", duration, initial_angle=release, recording_start=recording_start
    )
    frame = simulate_experiment(truth, experiment, seed)
    source = f"bench release {np.rad2deg(release):.0f} deg"
    return Recording.from_arrays(source, "pendulum", t=frame["t"], theta=frame["theta"])


def release_sweep(releases=BENCH_RELEASES, truth: TruthModel = BENCH_TRUTH) -> pd.DataFrame:
    """``omega_n`` by each estimator, against the release amplitude.

    Release ``i`` is recorded with seed ``truth.seed + i``.

    Parameters
    ----------
    releases : sequence of float
        Release angles (rad).
    truth : TruthModel
        The rig.

    Returns
    -------
    pandas.DataFrame
        One row per release: ``release`` and ``amplitude`` (the largest recorded
        swing, rad); ``omega_n`` (rad/s) of ``linear_model`` (a damped sinusoid
        of constant frequency), ``damped_sinusoid`` (with its amplitude law:
        ``identify pendulum --model linear``) and ``nonlinear`` (the free-swing
        fit), with ``nonlinear_std``; ``period_law``: ``omega_n`` over the
        exact period ratio at the release, the frequency of an undamped swing of
        that amplitude (rad/s); ``model`` (what ``--model auto`` chooses),
        ``friction_law``, ``coulomb_friction`` and ``coulomb_friction_std``
        (rad/s²) of the nonlinear fit; ``ar_real``: whether the report's AR(2)
        poles are real.
    """
    rows = []
    wn = truth.pendulum.natural_frequency
    for i, release in enumerate(releases):
        recording = bench_recording(release, truth=truth, seed=truth.seed + i)
        chosen = identify_free_response(recording)
        swing = chosen.swing
        linear = fit_damped_sinusoid(recording.t, recording["theta"], amplitude_law=False)
        rows.append(
            {
                "release": float(release),
                "amplitude": chosen.amplitude,
                "linear_model": linear.natural_frequency,
                "damped_sinusoid": chosen.linear.fit.natural_frequency,
                "nonlinear": swing.natural_frequency,
                "nonlinear_std": swing.natural_frequency_std,
                "period_law": wn / pendulum_period_ratio(float(release)),
                "model": chosen.model,
                "friction_law": swing.friction_law,
                "coulomb_friction": swing.coulomb_friction,
                "coulomb_friction_std": swing.coulomb_friction_std,
                "ar_real": bool(np.all(np.imag(chosen.linear.ar_discrete_poles) == 0)),
            }
        )
    return pd.DataFrame(rows)


#: The estimators of :func:`release_sweep`, by column, with their names in the book.
ESTIMATORS = {
    "linear_model": "linear model (constant frequency)",
    "damped_sinusoid": "damped-sinusoid fit (amplitude law)",
    "nonlinear": "nonlinear free-swing fit",
    "period_law": "undamped swing at the release (exact period)",
}


def release_errors(sweep: pd.DataFrame, natural_frequency: float) -> pd.DataFrame:
    """Relative error of each estimator's ``omega_n``, in %, by release.

    Parameters
    ----------
    sweep : pandas.DataFrame
        The output of :func:`release_sweep`.
    natural_frequency : float
        The truth's ``omega_n`` (rad/s).

    Returns
    -------
    pandas.DataFrame
        Index: the release (°, rounded to 1e-6); one column per :data:`ESTIMATORS`
        entry, named by it: ``100 (omega_n / natural_frequency - 1)`` (%).
    """
    errors = {
        name: 100.0 * (sweep[column].to_numpy() / natural_frequency - 1.0)
        for column, name in ESTIMATORS.items()
    }
    # Rounded to a micro-degree, so that a release given as np.deg2rad(30) is the row 30.0.
    index = pd.Index(np.round(np.rad2deg(sweep["release"].to_numpy()), 6), name="release (°)")
    return pd.DataFrame(errors, index=index)


def _with_std(value: float, std: float) -> str:
    """``value ± std``, the standard deviation to two significant digits."""
    decimals = 4 if not std > 0 else int(np.clip(1 - np.floor(np.log10(std)), 0, 9))
    return f"{number(value, decimals)} ± {number(std, decimals)}"


def release_table(sweep: pd.DataFrame, pendulum: PendulumTruth) -> pd.DataFrame:
    """The sweep as the book shows it: amplitudes, errors and the nonlinear fit's estimates.

    Parameters
    ----------
    sweep : pandas.DataFrame
        The output of :func:`release_sweep`.
    pendulum : PendulumTruth
        The truth the recordings were synthesized from.

    Returns
    -------
    pandas.DataFrame
        Index: the release (°). Columns (strings): the largest recorded swing (°), the
        ``omega_n`` errors of the linear model and the damped-sinusoid fit (%), the
        nonlinear fit's ``omega_n`` ± one standard deviation (rad/s, the deviation to two
        significant digits) and its error (parts per million), and its dry friction ``mu``
        ± one standard deviation (rad/s²).
    """
    errors = release_errors(sweep, pendulum.natural_frequency)
    frame = pd.DataFrame(
        {
            "largest recorded swing (°)": [number(a, 1) for a in np.rad2deg(sweep["amplitude"])],
            "linear model, ωₙ error (%)": [
                number(e, 2) for e in errors[ESTIMATORS["linear_model"]]
            ],
            "damped-sinusoid fit, ωₙ error (%)": [
                number(e, 2) for e in errors[ESTIMATORS["damped_sinusoid"]]
            ],
            "nonlinear fit, ωₙ (rad/s)": [
                _with_std(v, e)
                for v, e in zip(sweep["nonlinear"], sweep["nonlinear_std"], strict=True)
            ],
            "its error (ppm)": [number(1e4 * e, 1) for e in errors[ESTIMATORS["nonlinear"]]],
            "nonlinear fit, μ (rad/s²)": [
                _with_std(v, e)
                for v, e in zip(
                    sweep["coulomb_friction"], sweep["coulomb_friction_std"], strict=True
                )
            ],
        },
        index=errors.index.map(lambda r: number(r, 0)),
    )
    frame.index.name = "release (°)"
    return frame


@dataclass(frozen=True)
class FrictionCase:
    """One friction law's recording, told apart two ways.

    Attributes
    ----------
    truth : PendulumTruth
        The pendulum the recording was synthesized from.
    release : float
        Its release angle (rad); the recording starts :data:`RECORDING_START` later.
    recording : Recording
        Its free swing, as the bench's encoder reads it.
    law : FrictionLaw
        The half-cycle diagnostic (:func:`~pendulab.identification.friction_law.
        identify_friction_law`).
    fit : FreeSwingFit
        The nonlinear free-swing fit (``friction="auto"``).
    """

    truth: PendulumTruth
    release: float
    recording: Recording
    law: FrictionLaw
    fit: FreeSwingFit


def friction_law_cases(
    cases: dict | None = None,
    release: float = float(np.deg2rad(90.0)),
    duration: float = 8.0,
    truth: TruthModel = BENCH_TRUTH,
) -> dict[str, FrictionCase]:
    """The friction-law diagnostic and the nonlinear fit on one recording per law.

    Case ``i`` is recorded with seed ``truth.seed + 100 + i``.

    Parameters
    ----------
    cases : dict, optional
        Name to :class:`PendulumTruth`; :data:`FRICTION_CASES` by default.
    release : float
        Release angle of every case (rad).
    duration : float
        Length of each recording (s).
    truth : TruthModel
        The rig whose encoder and sample time are used.

    Returns
    -------
    dict of str to FrictionCase
        Same keys as ``cases``.
    """
    out = {}
    for i, (name, pendulum) in enumerate((cases or FRICTION_CASES).items()):
        rig = replace(truth, pendulum=pendulum)
        recording = bench_recording(release, truth=rig, duration=duration, seed=rig.seed + 100 + i)
        t, theta = recording.t, recording["theta"]
        law, fit = identify_friction_law(t, theta), fit_free_swing(t, theta)
        out[name] = FrictionCase(pendulum, float(release), recording, law, fit)
    return out


#: Each friction term: its symbol, its attribute (truth, diagnostic and fit), unit, decimals.
_TERMS = {
    "viscous": ("ζ", "damping_ratio", "", 4),
    "quadratic": ("c", "quadratic_drag", " /rad", 4),
    "coulomb": ("μ", "coulomb_friction", " rad/s²", 3),
}


def _terms_text(source, terms, with_std: bool) -> str:
    parts = []
    for term in terms:
        symbol, attribute, unit, digits = _TERMS[term]
        value = getattr(source, attribute)
        if with_std:
            text = f"{symbol} = {_with_std(value, getattr(source, attribute + '_std'))}"
        else:
            text = f"{symbol} = {number(value, digits)}"
        parts.append(text + unit)
    return "; ".join(parts) or "none"


def friction_case_table(cases: dict[str, FrictionCase]) -> pd.DataFrame:
    """What each friction-law case's truth has, and what the two tests find.

    Parameters
    ----------
    cases : dict of str to FrictionCase
        The output of :func:`friction_law_cases`.

    Returns
    -------
    pandas.DataFrame
        Index: the case. Columns (strings): the truth's friction, the half-cycle
        diagnostic's law and coefficients ± one standard deviation, the nonlinear fit's, and
        the nonlinear fit's ``omega_n`` error (parts per million).
    """
    rows = {}
    for name, case in cases.items():
        truth_terms = [t for t, (_, a, _, _) in _TERMS.items() if getattr(case.truth, a) > 0]
        wn = case.truth.natural_frequency
        rows[name] = {
            "truth": _terms_text(case.truth, truth_terms, with_std=False),
            "half-cycle diagnostic": f"{case.law.law}: "
            + _terms_text(case.law, case.law.terms, with_std=True),
            "nonlinear fit": f"{case.fit.friction_law}: "
            + _terms_text(case.fit, case.fit.friction_terms, with_std=True),
            "its ωₙ error (ppm)": number(1e6 * (case.fit.natural_frequency / wn - 1.0), 1),
        }
    frame = pd.DataFrame.from_dict(rows, orient="index")
    frame.index.name = "truth's law"
    return frame


def friction_case_errors(cases: dict[str, FrictionCase]) -> dict[str, float]:
    """The largest relative error of each test's friction coefficients, over the cases.

    Parameters
    ----------
    cases : dict of str to FrictionCase
        The output of :func:`friction_law_cases`.

    Returns
    -------
    dict
        ``"law"`` (the half-cycle diagnostic) and ``"fit"`` (the nonlinear fit): the largest
        ``|estimate / truth - 1|`` over every coefficient the truths have (dimensionless).
    """
    attributes = [attribute for _, attribute, _, _ in _TERMS.values()]

    def worst(source) -> float:
        return max(
            abs(getattr(source(case), a) / getattr(case.truth, a) - 1.0)
            for case in cases.values()
            for a in attributes
            if getattr(case.truth, a) > 0
        )

    return {"law": worst(lambda case: case.law), "fit": worst(lambda case: case.fit)}


def held_start_case(
    release: float = float(np.deg2rad(60.0)),
    held: float = 1.0,
    truth: TruthModel = BENCH_TRUTH,
) -> FreeResponseIdentification:
    """The bench recorded from ``held`` seconds before the release.

    Parameters
    ----------
    release : float
        Release angle (rad).
    held : float
        How long before the release the recording starts (s).
    truth : TruthModel
        The rig.

    Returns
    -------
    FreeResponseIdentification
        ``identify pendulum``'s result (with ``held``, the hold it found and left out, s).
    """
    recording = bench_recording(
        release, truth=truth, recording_start=-held, duration=DURATION + held, seed=truth.seed
    )
    return identify_free_response(recording)
