"""Accuracy and speed of pendulab.fractional on closed-form problems (a script, not a test).

Run from the repository root::

    .venv/bin/python benchmarks/fractional.py [--repeat 3]

Rows:

* the relaxation D^0.5 y = −y, y(0) = 1 on [0, 1], exact y = E_0.5(−√t) = erfcx(√t):
  evaluated through :func:`~pendulab.fractional.mittag_leffler` (the exact
  route, not a time stepper) and, when ``FractionalTF.step_response`` exists,
  as 1 − the step response of 1/(s^0.5 + 1);
* the operators on t² over [0, 1] with α = 0.5 against Γ(3)/Γ(3 − α) t^{2−α}
  (derivatives) and Γ(3)/Γ(3 + α) t^{2+α} (integral).

Each row gives the maximum absolute error over the grid and the best wall time
of ``--repeat`` runs at N = 1e3, 1e4, 1e5 samples.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.special import erfcx, gamma

from pendulab import fractional

SIZES = (1_000, 10_000, 100_000)
ALPHA = 0.5


def best_time(function, repeat: int):
    result, best = None, np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return result, best


def relaxation_rows(repeat: int):
    rows = []
    for n in SIZES:
        t = np.linspace(0.0, 1.0, n)
        exact = erfcx(np.sqrt(t))
        y, seconds = best_time(lambda t=t: fractional.mittag_leffler(-np.sqrt(t), ALPHA), repeat)
        rows.append(
            ("relaxation, mittag_leffler (exact route)", n, np.max(np.abs(y - exact)), seconds)
        )
    tf_class = getattr(fractional, "FractionalTF", None)
    if tf_class is None or not hasattr(tf_class, "step_response"):
        rows.append(("relaxation, FractionalTF.step_response", 0, np.nan, np.nan))
        return rows
    system = tf_class([(1.0, 0.0)], [(1.0, ALPHA), (1.0, 0.0)])
    for n in SIZES:
        t = np.linspace(0.0, 1.0, n)
        exact = erfcx(np.sqrt(t))
        try:
            response, seconds = best_time(lambda t=t: system.step_response(t), repeat)
        except Exception as error:  # the other layer may not be finished
            print(f"FractionalTF.step_response failed at N = {n}: {error}")
            break
        y = 1 - np.asarray(response.outputs).ravel()
        rows.append(
            ("relaxation, 1 - FractionalTF.step_response", n, np.max(np.abs(y - exact)), seconds)
        )
    return rows


def operator_rows(repeat: int):
    derivative = {
        "GL derivative (order 1)": lambda f, h: fractional.grunwald_letnikov(f, ALPHA, h),
        "RL derivative, L1 (order 1.5)": lambda f, h: fractional.riemann_liouville(f, ALPHA, h),
        "Caputo L1 (order 1.5)": lambda f, h: fractional.caputo(f, ALPHA, h),
        "Caputo BDF2 CQ (order 2 at fixed t)": lambda f, h: fractional.caputo(
            f, ALPHA, h, method="bdf2"
        ),
    }
    integral = {
        "GL integral (order 1)": lambda f, h: fractional.grunwald_letnikov(f, -ALPHA, h),
        "RL integral, product trapezoid (order 2)": lambda f, h: fractional.fractional_integral(
            f, ALPHA, h
        ),
    }
    rows = []
    for table, sign in ((derivative, 1), (integral, -1)):
        for name, operator in table.items():
            for n in SIZES:
                t = np.linspace(0.0, 1.0, n)
                h = t[1]
                exact = gamma(3) / gamma(3 - sign * ALPHA) * t ** (2 - sign * ALPHA)
                value, seconds = best_time(lambda t=t, h=h, op=operator: op(t**2, h), repeat)
                rows.append((f"t^2, {name}", n, np.max(np.abs(value - exact)), seconds))
    return rows


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per row (best time kept)")
    args = parser.parse_args(argv)
    rows = relaxation_rows(args.repeat) + operator_rows(args.repeat)
    width = max(len(row[0]) for row in rows)
    print(f"{'problem / method':<{width}}  {'N':>7}  {'max error':>10}  {'time (s)':>9}")
    for name, n, error, seconds in rows:
        if n == 0:
            print(f"{name:<{width}}  {'-':>7}  {'n/a':>10}  {'n/a':>9}")
            continue
        print(f"{name:<{width}}  {n:>7}  {error:>10.2e}  {seconds:>9.4f}")


if __name__ == "__main__":
    main()
