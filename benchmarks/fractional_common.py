"""Pieces shared by benchmarks/fractional.py and its peer runner (benchmarks/fractional_peers.py).

Pure functions only: the grid, the exact solutions, the error and observed
order, the timing loop and the Markdown formatting. Nothing here imports a peer
library, so the peer runner can use it in a process of its own.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable, Sequence

import numpy as np
from scipy.special import erfcx, gamma

from pendulab.notation import number, scientific

__all__ = [
    "ALPHA",
    "CAP_SECONDS",
    "ROUNDING",
    "SIZES",
    "grid",
    "markdown_table",
    "max_error",
    "observed_order",
    "power_exact",
    "relaxation_exact",
    "seconds",
    "error_text",
    "median_text",
    "time_runs",
]

#: numbers of steps N on [0, 1] (h = 1/N, N + 1 samples).
SIZES = (1_000, 10_000, 100_000)
#: the fractional order of every problem.
ALPHA = 0.5
#: a single peer run longer than this is stopped, and larger N are skipped (s).
CAP_SECONDS = 60.0
#: errors below this are rounding: no order is computed from them.
ROUNDING = 1e-13


def grid(n: int, t_final: float = 1.0) -> np.ndarray:
    """The uniform grid t_k = k T / N, k = 0 … N (N steps, N + 1 samples), in s."""
    if int(n) != n or n < 1:
        raise ValueError(f"grid: the number of steps must be a positive integer, got {n!r}")
    return np.linspace(0.0, t_final, int(n) + 1)


def relaxation_exact(t: np.ndarray) -> np.ndarray:
    """Exact solution of D^0.5 y = −y, y(0) = 1 (Caputo): E_0.5(−t^0.5) = erfcx(√t)."""
    return erfcx(np.sqrt(t))


def power_exact(t: np.ndarray, p: float, alpha: float) -> np.ndarray:
    """D^α t^p = Γ(p+1)/Γ(p+1−α) t^(p−α); α < 0 gives the integral of order −α."""
    return gamma(p + 1) / gamma(p + 1 - alpha) * t ** (p - alpha)


def max_error(values, exact) -> float:
    """Largest absolute difference; inf if ``values`` holds NaN or inf (never NaN)."""
    values = np.asarray(values, dtype=float).ravel()
    exact = np.asarray(exact, dtype=float).ravel()
    if values.shape != exact.shape:
        raise ValueError(f"max_error: {values.size} values against {exact.size} exact ones")
    if not np.all(np.isfinite(exact)):
        raise ValueError("max_error: the exact solution contains NaN or inf")
    if not np.all(np.isfinite(values)):
        return math.inf
    return float(np.max(np.abs(values - exact)))


def observed_order(coarse: float, fine: float, refinement: float) -> float | None:
    """Order p of an error C h^p from two step sizes h and h / refinement.

    None when either error is at rounding level (below :data:`ROUNDING`) or not
    finite: the ratio then says nothing about the method.
    """
    if refinement <= 1:
        raise ValueError(f"observed_order: refinement must be > 1, got {refinement!r}")
    errors = (coarse, fine)
    if not all(math.isfinite(e) and e >= ROUNDING for e in errors):
        return None
    return math.log(coarse / fine) / math.log(refinement)


def time_runs(
    function: Callable[[], object],
    repeat: int,
    budget: float = math.inf,
    warm_up: Callable[[], object] | None = None,
) -> tuple[object, list[float]]:
    """One untimed warm-up call, then up to ``repeat`` timed calls of ``function``.

    The warm-up is ``warm_up()`` if given (e.g. the same solver on a small
    grid), else ``function()``. The timed calls stop early once their total
    reaches ``budget`` seconds (at least one is always made). Returns the last
    result and the wall times (time.perf_counter, s) of the timed calls; their
    median is the reported time.
    """
    if repeat < 1:
        raise ValueError(f"time_runs: repeat must be >= 1, got {repeat!r}")
    (warm_up or function)()
    times: list[float] = []
    result = None
    while len(times) < repeat and (not times or sum(times) < budget):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return result, times


def seconds(value: float) -> str:
    """A wall time in s with three significant digits, fixed point (0.000170, 26.8)."""
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"seconds: expected a positive time, got {value!r}")
    decimals = max(0, 2 - math.floor(math.log10(value)))
    return number(value, decimals)


def error_text(value: float | None) -> str:
    """An error in powers of ten (``1.3×10⁻⁴``); 'not finite' for inf."""
    if value is None:
        return "–"
    if not math.isfinite(value):
        return "not finite"
    return scientific(value, 1)


def markdown_table(
    caption: str, name: str, header: Sequence[str], rows: Sequence[Sequence[str]]
) -> str:
    """A captioned, numbered MyST table (a ``{table}`` directive around a pipe table)."""
    width = len(header)
    if any(len(row) != width for row in rows):
        raise ValueError("markdown_table: every row needs one cell per column")

    def line(cells: Sequence[str]) -> str:
        return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"

    body = [line(header), "| " + " | ".join("---" for _ in header) + " |"]
    body += [line(row) for row in rows]
    return "\n".join([f":::{{table}} {caption}", f":name: {name}", "", *body, ":::", ""])


def median_text(times: Sequence[float]) -> str:
    """The median wall time of the timed runs, as :func:`seconds` writes it."""
    return seconds(statistics.median(times))
