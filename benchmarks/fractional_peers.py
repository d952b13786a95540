"""Run one peer library on one problem, in a process of its own (called by fractional.py).

    python benchmarks/fractional_peers.py relaxation PEER N [--repeat R] [--budget B]
    python benchmarks/fractional_peers.py bug NAME

prints one JSON line. ``relaxation`` solves D^0.5 y = −y, y(0) = 1 (Caputo) on
N steps of [0, 1] with the peer's best method for it (see ``RELAXATION``),
after one untimed warm-up run on 100 steps, and reports the maximum error and
the wall time of each timed run; a run longer than CAP_SECONDS is stopped
(status "over cap"). ``bug`` makes one call that shows a known peer bug (see
``BUGS``) and reports what it returned or raised. The peers are the
``bench`` extra of pyproject.toml (requirements-bench.lock).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import signal
import sys
import warnings

import numpy as np
from fractional_common import (
    ALPHA,
    CAP_SECONDS,
    grid,
    max_error,
    power_exact,
    relaxation_exact,
    time_runs,
)
from scipy.special import erfcx, gamma

WARM_UP_STEPS = 100

#: peer -> (importable module, PyPI distribution, the call made for the relaxation, a note).
PEERS = {
    "differint": (
        "differint",
        "differint",
        "differint.MittagLeffler(0.5, 1, -t**0.5)",
        "its Mittag-Leffler series, its only route for α < 1",
    ),
    "fotf": (
        "fotf",
        "fotf",
        "1 − fotf.fode_sol(a, na, b, nb, u, t)",
        "a = [1, 1], na = [0.5, 0], b = [1], nb = [0], u = 1; its GL solver of "
        "Σ a D^na y = Σ b D^nb u from rest",
    ),
    "fodeint": (
        "fodeint",
        "fodeint",
        "fodeint.fodeint(0.5, lambda y, t: -y, 1.0, t)",
        "caputoEuler, its only method",
    ),
    "pycaputo": (
        "pycaputo",
        "pycaputo",
        "caputo.PECE(..., corrector_iterations=1)",
        "pycaputo.fode.caputo's predictor-corrector, fixed step 1/N",
    ),
}


def _differint(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import differint.differint as differint

    # PCsolver, differint's only equation solver, refuses α < 1 ("Not yet supported!")
    # and fails on NumPy 2 before that (see BUGS): its Mittag-Leffler series is the route.
    return t, differint.MittagLeffler(ALPHA, 1, -(t**ALPHA))


def _fotf(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import fotf

    # fode_sol solves Σ a_i D^na_i y = Σ b_j D^nb_j u (zero initial conditions) by GL;
    # z = 1 − y solves D^0.5 z + z = 1, z(0) = 0. FOTF.step_response would call the same
    # kind of solver (fode_sol9, p = 2, less accurate here) with num and den swapped.
    z = fotf.fode_sol(
        np.array([1.0, 1.0]),
        np.array([ALPHA, 0.0]),
        np.array([1.0]),
        np.array([0.0]),
        np.ones_like(t),
        t,
    )
    return t, 1.0 - z


def _fodeint(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import fodeint

    return t, fodeint.fodeint(ALPHA, lambda y, _t: -y, 1.0, t)[:, 0]


def _pycaputo(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    from pycaputo.controller import make_fixed_controller
    from pycaputo.derivatives import CaputoDerivative
    from pycaputo.events import StepCompleted
    from pycaputo.fode import caputo
    from pycaputo.stepping import evolve

    dt = t[1] - t[0]
    stepper = caputo.PECE(
        ds=(CaputoDerivative(ALPHA),),
        control=make_fixed_controller(dt, tstart=0.0, tfinal=float(t[-1])),
        source=lambda _t, y: -y,
        y0=(np.array([1.0]),),
        corrector_iterations=1,
    )
    times, values = [], []
    # dtinit: without it the first step is estimated (smaller) and the grid shifts.
    for event in evolve(stepper, dtinit=dt):
        if isinstance(event, StepCompleted):
            times.append(event.t)
            values.append(event.y[0])
    return np.array(times), np.array(values)


RELAXATION = {
    "differint": _differint,
    "fotf": _fotf,
    "fodeint": _fodeint,
    "pycaputo": _pycaputo,
}


def _bug_differint_mittag_leffler() -> dict:
    import differint.differint as differint

    return {"got": float(differint.MittagLeffler(0.5, 1, np.full(1, -10.0))[0])}


def _bug_fotf_mittag_leffler() -> dict:
    import fotf

    return {"got": float(fotf.ml_func(0.5, np.full(1, -10.0))[0])}


def _bug_differint_gl() -> dict:
    import differint.differint as differint

    t = np.linspace(0.0, 1.0, 1_000)  # an even number of samples: see _bug_differint_gl_odd
    values = differint.GL(ALPHA, t**2, 0.0, 1.0, t.size)
    exact = power_exact(t, 2.0, ALPHA)
    errors = np.abs(values - exact)
    return {
        "max_error": float(errors.max()),
        "where": float(t[int(errors.argmax())]),
        "last_error": float(errors[-1]),
        # samples whose error is within twice that of the last one (which wraps nowhere)
        "right": int(np.count_nonzero(errors <= 2 * errors[-1])),
        "samples": int(t.size),
    }


def _bug_differint_gl_odd() -> dict:
    import differint.differint as differint

    t = grid(1_000)  # 1001 samples: irfft without n returns an even length
    return {"got": float(differint.GL(ALPHA, t**2, 0.0, 1.0, t.size).size)}


def _bug_fotf_step() -> dict:
    import fotf

    t = grid(5_000, 5.0)
    return {"got": float(fotf.FOTF([1], [0], [1], [0.5]).step_response(t)[-1])}


def _bug_differint_pc() -> dict:
    import differint.differint as differint

    # the example of PCsolver's own docstring (exact solution y = 1 + x)
    y = differint.PCsolver([1, 1], 1.5, lambda x, y: y - x - 1)
    return {"got": float(np.max(np.abs(y - (np.linspace(0, 1, 100) + 1))))}


#: bug -> (peer, the call, a note on its inputs, function).
BUGS = {
    "differint-mittag-leffler": (
        "differint",
        "differint.MittagLeffler(0.5, 1, np.full(1, -10.0))",
        "",
        _bug_differint_mittag_leffler,
    ),
    "fotf-mittag-leffler": (
        "fotf",
        "fotf.ml_func(0.5, np.full(1, -10.0))",
        "",
        _bug_fotf_mittag_leffler,
    ),
    "differint-gl": (
        "differint",
        "differint.GL(0.5, t**2, 0.0, 1.0, 1000)",
        "with t the 1000 samples of [0, 1]",
        _bug_differint_gl,
    ),
    "differint-gl-odd": (
        "differint",
        "differint.GL(0.5, t**2, 0.0, 1.0, 1001).size",
        "with t the 1001 samples of [0, 1]",
        _bug_differint_gl_odd,
    ),
    "fotf-step": (
        "fotf",
        "fotf.FOTF([1], [0], [1], [0.5]).step_response(t)[-1]",
        "the step response of 1/s^0.5 at 5 s, with t the 5001 samples of [0, 5]",
        _bug_fotf_step,
    ),
    "differint-pc": (
        "differint",
        "differint.PCsolver([1, 1], 1.5, lambda x, y: y - x - 1)",
        "the example of its docstring",
        _bug_differint_pc,
    ),
}


def installed(peer: str) -> bool:
    """Whether the peer's module can be imported here (looked up, not imported)."""
    return importlib.util.find_spec(PEERS[peer][0]) is not None


class _OverCap(Exception):
    pass


def _alarm(signum, frame):
    raise _OverCap


def run_relaxation(peer: str, n: int, repeat: int, budget: float) -> dict:
    """Warm up on WARM_UP_STEPS steps, then time the peer on n steps; a JSON-able dict."""
    if not installed(peer):
        return {"status": "not installed"}
    solve = RELAXATION[peer]
    t = grid(n)

    def capped():
        signal.setitimer(signal.ITIMER_REAL, CAP_SECONDS)
        try:
            return solve(t)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)

    signal.signal(signal.SIGALRM, _alarm)
    try:
        # warm-up (imports, JIT compilation, caches) on a small grid, not timed
        (times, values), runs = time_runs(
            capped, repeat, budget, warm_up=lambda: solve(grid(WARM_UP_STEPS))
        )
    except _OverCap:
        return {"status": "over cap"}
    if times.size != t.size or not np.allclose(times, t, rtol=0, atol=1e-9):
        return {"status": "failed", "message": f"returned {times.size} samples, not on the grid"}
    return {
        "status": "ok",
        "error": max_error(values, relaxation_exact(times)),
        "times": runs,
    }


def run_bug(name: str) -> dict:
    """Make the bug's call; what it returned, or the exception it raised."""
    peer = BUGS[name][0]
    if not installed(peer):
        return {"status": "not installed"}
    try:
        return {"status": "ok", **BUGS[name][3]()}
    except Exception as error:  # the exception is the result
        message = str(error).splitlines()[0] if str(error) else ""
        return {"status": "raised", "message": f"{type(error).__name__}: {message}"}


#: the exact values the bug rows are compared with.
EXPECTED = {
    "differint-mittag-leffler": float(erfcx(10.0)),  # E_0.5(−10) = erfcx(10)
    "fotf-mittag-leffler": float(erfcx(10.0)),
    "fotf-step": float(5.0**ALPHA / gamma(1 + ALPHA)),  # step of 1/s^0.5: t^0.5/Γ(1.5)
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="task", required=True)
    relax = sub.add_parser("relaxation")
    relax.add_argument("peer", choices=sorted(PEERS))
    relax.add_argument("n", type=int)
    relax.add_argument("--repeat", type=int, default=3)
    relax.add_argument("--budget", type=float, default=math.inf)
    bug = sub.add_parser("bug")
    bug.add_argument("name", choices=sorted(BUGS))
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")  # numba performance hints, deprecations
    if args.task == "relaxation":
        result = run_relaxation(args.peer, args.n, args.repeat, args.budget)
    else:
        result = run_bug(args.name)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
