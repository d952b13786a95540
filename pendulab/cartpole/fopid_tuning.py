"""Tuning the PID and the FOPID the same way: one optimizer, one cost, one set of constraints.

The thesis tunes its FOPID by trial and error with the PID's gains held
(§8). A fair comparison gives both controllers the same search:

* **cost**: the ITAE of θ after the 1 N·s pulse over 5 s
  (:func:`~pendulab.cartpole.fopid_pulse.pulse_metrics`), relative to the
  starting point's;
* **constraints** (:class:`TuningConstraints`): the loop is stable
  (Matignon where commensurate); max |θ| ≤ 0.05 rad (the thesis' criterion of
  §3.1.1); θ settles (2 % band) within 5 s; the controller's peak force is
  bounded; and the gain crossover (the highest frequency where |C P| = 1)
  is bounded. Without the last two the ITAE has no minimum: it falls without
  end as the gains grow, which no actuator and no sampled controller
  follows. A violated constraint adds 100 times its relative violation
  (an exterior penalty, so that the search can come back); an unstable loop
  costs 1000;
* **optimizer**: :func:`scipy.optimize.minimize` with Nelder–Mead on the
  logarithms of the gains (and, for the FOPID, on λ and μ), the same
  evaluation budget for both.

Each evaluation of a fractional controller runs on the thesis' own route,
the Oustaloup filter of §9 (N = 5, 1e-4 to 1e4 rad/s, realized as a state
space: :func:`~pendulab.cartpole.fopid_pulse.oustaloup_after_pulse`), about
5–9 ms, where the exact inversion takes 20–35 ms; the figures of merit it gives
differ from the exact ones by 0.01–1 % (peak force up to 1.3 %). The PID's are
exact either way. The best controller is then scored again on the exact
route (:attr:`TuningResult.exact`), which is what the chapter reports. The
orders are rounded to a lattice (0.05 by default, the resolution one would
type into a FOMCON block), on which the loop is commensurate of low degree
and Matignon's test decides its stability exactly and in well under a
millisecond.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from ..fractional.fopid import FOPID
from .fopid_loop import angle_loop_transfer_function
from .fopid_pulse import PulseMetrics, pulse_grid, pulse_metrics
from .fopid_robustness import gain_crossover
from .model import THESIS_PARAMETERS, CartPoleParameters

__all__ = [
    "TuningConstraints",
    "Evaluation",
    "TuningResult",
    "TUNING_GRID",
    "FORCE_WINDOW",
    "FEASIBILITY_TOLERANCE",
    "evaluate",
    "tune",
]

#: The samples of every evaluation (s): 0.5 ms apart over the pulse and the first 40 ms, then
#: 2.5 ms (the fastest modes the crossover bound allows, about 100 rad/s, get 25 samples a period:
#: at 25 ms the trapezoidal ITAE of a tuned loop was 12 % low).
TUNING_GRID = pulse_grid(fast=0.04, fast_step=5e-4, slow_step=2.5e-3)

#: The force is evaluated up to this time only (s): its peak comes with the pulse and the first
#: swing (at 1–40 ms for every controller of the chapter).
FORCE_WINDOW = 0.25
#: A constraint counts as met within this relative violation (the Oustaloup route's error).
FEASIBILITY_TOLERANCE = 0.015

_UNSTABLE_COST = 1e3  # the cost of an unstable (or unevaluated) loop
_PENALTY = 100.0  # weight of a relative violation


@dataclass(frozen=True)
class TuningConstraints:
    """The constraints both controllers are tuned under.

    Attributes
    ----------
    max_angle : float, default 0.05
        Bound on max |θ| (rad), the thesis' criterion for the pulse (§3.1.1).
    max_settling_time : float, default 5
        θ must settle (2 % band) within this time (s), the thesis' criterion.
    max_force : float, default 100
        Bound on the controller's peak force (N).
    max_crossover : float, default 100
        Bound on the gain crossover frequency (rad/s): a tenth of the 1 kHz
        sampling rate of the thesis' 1 ms step, and about the crossover of the
        thesis' PID.
    """

    max_angle: float = 0.05
    max_settling_time: float = 5.0
    max_force: float = 100.0
    max_crossover: float = 100.0

    def __post_init__(self):
        for name in ("max_angle", "max_settling_time", "max_force", "max_crossover"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"TuningConstraints: {name} must be a positive number")


@dataclass(frozen=True)
class Evaluation:
    """One controller scored: its figures of merit, its violations and its cost.

    Attributes
    ----------
    controller : FOPID
        The controller scored.
    metrics : PulseMetrics or None
        The pulse response's numbers; None if the loop is unstable or was not evaluated.
    crossover : float
        The gain crossover frequency (rad/s).
    violations : dict
        Relative violation of each constraint (0 when met): ``angle``,
        ``settling``, ``force``, ``crossover``.
    cost : float
        ITAE over the reference ITAE plus the penalties (dimensionless).
    reason : str
        ``"ok"`` or ``"unstable"``.
    route : str
        How the response was computed: ``"exact"``, ``"oustaloup"`` or ``"direct"``.
    """

    controller: FOPID
    metrics: PulseMetrics | None
    crossover: float
    violations: dict
    cost: float
    reason: str
    route: str

    @property
    def feasible(self) -> bool:
        """Whether the loop is stable and every constraint holds (within 1.5 %)."""
        worst = max(self.violations.values())
        return self.reason == "ok" and worst <= FEASIBILITY_TOLERANCE


@dataclass(frozen=True)
class TuningResult:
    """What one Nelder–Mead search found.

    Attributes
    ----------
    start : Evaluation
        The starting controller, scored.
    best : Evaluation
        The best controller found, scored as during the search.
    verified : Evaluation
        The same controller scored on an independent route: exact for a
        PID, the direct time solver for a FOPID.
    evaluations : int
        How many distinct controllers were scored.
    history : numpy.ndarray
        The best cost so far after each evaluation (dimensionless).
    orders_free : bool
        Whether λ and μ were searched (FOPID) or held at 1 (PID).
    """

    start: Evaluation
    best: Evaluation
    verified: Evaluation
    evaluations: int
    history: np.ndarray = field(repr=False)
    orders_free: bool


def evaluate(
    controller: FOPID,
    constraints: TuningConstraints = TuningConstraints(),
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    reference_itae: float = 1.0,
    route: str | None = None,
    t=None,
) -> Evaluation:
    """Score one controller: the tuning cost and the constraints it violates.

    Parameters
    ----------
    controller : FOPID
        The controller.
    constraints : TuningConstraints
        The bounds.
    params : CartPoleParameters
        The cart-pole's parameters.
    reference_itae : float, default 1
        The ITAE the cost is relative to (rad·s²).
    route : {"exact", "oustaloup", "direct"}, optional
        How to compute the response; default exact for integer orders (where
        the two agree), the Oustaloup filter otherwise. Where the exact
        inversion fails (a pole pair hugging the branch cut), the direct time
        solver is used and :attr:`Evaluation.route` says so.
    t : array_like, optional
        The grid (s); default :data:`TUNING_GRID`.

    Returns
    -------
    Evaluation
        The score.
    """
    t = TUNING_GRID if t is None else t
    if route is None:
        route = "exact" if controller.is_integer else "oustaloup"
    loop = angle_loop_transfer_function(controller, params)
    crossover = gain_crossover(controller, params)
    none = {"angle": 0.0, "settling": 0.0, "force": 0.0, "crossover": 0.0}
    if not loop.is_stable():
        return Evaluation(controller, None, crossover, none, _UNSTABLE_COST, "unstable", route)
    window = {"force_window": FORCE_WINDOW}
    try:
        m = pulse_metrics(controller, params, t, route=route, **window)
    except ValueError:
        if route != "exact":
            raise
        # The inversion can fail when a pole pair hugs the branch cut (its Hankel integral then
        # underflows): the direct time solver answers instead.
        route = "direct"
        m = pulse_metrics(controller, params, t, route=route)
    settling = m.settling_time
    violations = {
        "angle": max(0.0, m.largest_angle / constraints.max_angle - 1.0),
        "settling": 1.0
        if settling is None
        else max(0.0, settling / constraints.max_settling_time - 1.0),
        "force": max(0.0, m.peak_force / constraints.max_force - 1.0),
        "crossover": max(0.0, crossover / constraints.max_crossover - 1.0),
    }
    cost = m.itae / reference_itae + _PENALTY * sum(violations.values())
    return Evaluation(controller, m, crossover, violations, float(cost), "ok", route)


def _controller(x: np.ndarray, orders_free: bool, step: float) -> FOPID | None:
    kp, ki, kd = np.exp(np.clip(x[:3], -20.0, 20.0))
    lam, mu = (1.0, 1.0)
    if orders_free:
        lam, mu = (round(round(v / step) * step, 10) for v in x[3:5])
        if not (0.0 < lam < 2.0 and 0.0 < mu < 2.0):
            return None
    return FOPID(float(kp), float(ki), float(kd), lam, mu)


def tune(
    start: FOPID,
    *,
    orders_free: bool,
    constraints: TuningConstraints = TuningConstraints(),
    params: CartPoleParameters = THESIS_PARAMETERS,
    max_evaluations: int = 60,
    order_step: float = 0.05,
    gain_step: float = 0.05,
    order_spread: float = 0.2,
    t=None,
) -> TuningResult:
    """Minimize the ITAE under the constraints by Nelder–Mead, from ``start``.

    Parameters
    ----------
    start : FOPID
        The starting controller (its orders are used only if ``orders_free``).
    orders_free : bool
        Search λ and μ too (FOPID); otherwise the orders stay at 1 (PID).
    constraints : TuningConstraints
        The bounds.
    params : CartPoleParameters
        The cart-pole's parameters.
    max_evaluations : int, default 60
        The budget of controllers scored.
    order_step : float, default 0.05
        The lattice of λ and μ.
    gain_step : float, default 0.05
        The initial simplex's step in the logarithm of each gain, relative
        to it (SciPy's default rule: 5 % of each coordinate).
    order_spread : float, default 0.2
        Its step in λ and in μ.
    t : array_like, optional
        The grid of every evaluation (s); default :data:`TUNING_GRID`.

    Returns
    -------
    TuningResult
        The start and the best controller, scored, and the search's history.

    Raises
    ------
    ValueError
        If the budget is not a positive integer or the start is unstable.
    """
    if not isinstance(start, FOPID):
        raise ValueError(f"start must be a FOPID, got {type(start).__name__}")
    if int(max_evaluations) != max_evaluations or max_evaluations < 1:
        raise ValueError(f"max_evaluations must be a positive integer, got {max_evaluations!r}")
    if not (math.isfinite(order_step) and 0 < order_step <= 0.5):
        raise ValueError(f"order_step must be in (0, 0.5], got {order_step!r}")
    x0 = np.log([start.kp, start.ki, start.kd])
    if orders_free:
        x0 = np.concatenate([x0, [start.lam, start.mu]])
    first = _controller(x0, orders_free, order_step)
    reference = evaluate(first, constraints, params, t=t)
    if reference.metrics is None:
        raise ValueError(f"tune: the start {first.name} is {reference.reason}")
    itae = reference.metrics.itae
    start_score = evaluate(first, constraints, params, reference_itae=itae, t=t)
    best = [start_score]
    history: list[float] = []
    seen: dict[tuple, Evaluation] = {}

    def cost(x):
        c = _controller(x, orders_free, order_step)
        if c is None:
            return _UNSTABLE_COST
        key = (c.kp, c.ki, c.kd, c.lam, c.mu)
        if key not in seen:
            seen[key] = evaluate(c, constraints, params, reference_itae=itae, t=t)
            if seen[key].cost < best[0].cost:
                best[0] = seen[key]
            history.append(best[0].cost)
        return seen[key].cost

    steps = list(gain_step * np.abs(x0[:3])) + ([order_spread] * 2 if orders_free else [])
    simplex = np.vstack([x0, x0 + np.diag(steps)])
    minimize(
        cost,
        x0,
        method="Nelder-Mead",
        options={
            "maxfev": int(max_evaluations),
            "xatol": 1e-3,
            "fatol": 1e-4,
            "initial_simplex": simplex,
        },
    )
    winner = best[0].controller
    return TuningResult(
        start=start_score,
        best=best[0],
        verified=evaluate(
            winner,
            constraints,
            params,
            reference_itae=itae,
            route="exact" if winner.is_integer else "direct",
            t=t,
        ),
        evaluations=len(history),
        history=np.asarray(history),
        orders_free=orders_free,
    )
