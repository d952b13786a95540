"""Accuracy and speed of pendulab.fractional against peer libraries (a script, not a test).

Run from the repository root::

    python benchmarks/fractional.py [--repeat 5] [--write]

``--write`` also writes the tables to benchmarks/results/fractional.md, which
book/appendix_benchmarks.md includes; without it they are only printed. The
peers (differint, fotf, fodeint, pycaputo) are the ``bench`` extra
(requirements-bench.lock); each one that cannot be imported gets "not installed"
rows, so the script also runs with requirements.lock alone.

Tables (N = number of steps on [0, 1], h = 1/N, N + 1 samples):

1. the relaxation D^0.5 y = −y, y(0) = 1 (Caputo), exact y = E_0.5(−t^0.5) =
   erfcx(√t): pendulab's Mittag-Leffler function, its exact commensurate step
   response and an Oustaloup filter simulated by python-control; each peer's best
   method, run by benchmarks/fractional_peers.py in a process of its own (a run
   over CAP_SECONDS is stopped, larger N are then skipped; a hung process is
   killed);
2. known peer bugs, each shown by one call, beside pendulab's answer;
3. the GL, RL and Caputo derivatives and the GL and RL integrals of t² (order
   ±0.5) against Γ(3)/Γ(3 ∓ α) t^(2 ∓ α), with the observed order;
4. Oustaloup filters of s^0.5 and of 1/(s^0.5 + 1) against the exact frequency
   response.

Errors are maximum absolute errors over all samples. Times are the median of
``--repeat`` timed runs (time.perf_counter) after one untimed warm-up run; a peer
makes fewer runs when they add up to over PEER_BUDGET seconds.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

import control as ct
import numpy as np
import scipy
from fractional_common import (
    ALPHA,
    CAP_SECONDS,
    SIZES,
    error_text,
    grid,
    markdown_table,
    max_error,
    median_text,
    observed_order,
    power_exact,
    relaxation_exact,
    time_runs,
)
from fractional_peers import BUGS, EXPECTED, PEERS, installed

from pendulab import fractional
from pendulab.notation import number

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "fractional.md"
PEER_SCRIPT = HERE / "fractional_peers.py"
#: a peer's timed runs at one N stop once they total this (s); at least one is made.
PEER_BUDGET = 20.0
#: a peer process still running after this is killed (s): the cap plus start-up.
PEER_TIMEOUT = CAP_SECONDS + 60.0
#: Oustaloup route of the relaxation: band (rad/s) and order N.
OUSTALOUP_ROUTE = (1e-3, 1e4, 6)
#: every library runs with one BLAS/OpenMP thread (see single_threaded).
ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
#: the target issue 9 sets for pendulab's relaxation at N = 1e5.
TARGET_ERROR, TARGET_SECONDS = 1e-6, 0.5


def version(distribution: str) -> str:
    try:
        return importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def single_threaded(argv: list[str]) -> None:
    """Re-run this script with one BLAS thread unless it already has one.

    The variables must be set before NumPy loads OpenBLAS, so the process is
    replaced (os.execve) before anything is measured. Measured on the 2-core
    machine: with OpenBLAS's default of two threads, fodeint's 10⁵ steps (10⁵
    small matrix-vector products) take over 60 s instead of 3.2 s.
    """
    if all(os.environ.get(key) == value for key, value in ONE_THREAD.items()):
        return
    environment = {**os.environ, **ONE_THREAD}
    script = str(Path(__file__).resolve())
    os.execve(sys.executable, [sys.executable, script, *argv], environment)


def machine_text() -> str:
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    peers = ", ".join(f"{name} {version(PEERS[name][1])}" for name in PEERS)
    threads = ", ".join(f"{key}={os.environ.get(key, 'unset')}" for key in ONE_THREAD)
    return (
        f"Machine: {cores} cores ({cpu_model()}), {platform.system()} {platform.machine()}, "
        f"one thread per library ({threads}); the runs are sequential. "
        f"Python {platform.python_version()}, NumPy {np.__version__}, "
        f"SciPy {scipy.__version__}, python-control {ct.__version__}, "
        f"pendulab {version('pendulab')}; peers: {peers}"
        + (f", numba {version('numba')}" if version("numba") != "not installed" else "")
        + ".\n"
    )


# -- measurements: each cell is a dict {"status", "error", "times", "message"} ---------------


def measure(solve, exact, repeat: int) -> dict:
    """Time ``solve()`` (warm-up excluded) and compare it with ``exact``."""
    values, times = time_runs(solve, repeat)
    end = max_error(np.ravel(values)[-1:], np.ravel(exact)[-1:])
    return {"status": "ok", "error": max_error(values, exact), "end_error": end, "times": times}


def pendulab_relaxation(repeat: int, names: list[str]) -> list[tuple[str, str, str, dict]]:
    """pendulab's rows; appends each route's short name to ``names``."""
    system = fractional.FractionalTF([(1.0, 0.0)], [(1.0, ALPHA), (1.0, 0.0)])
    oustaloup = system.to_oustaloup(*OUSTALOUP_ROUTE)
    wl, wh, order = OUSTALOUP_ROUTE
    routes = [
        (
            "mittag_leffler",
            "mittag_leffler(-t**0.5, 0.5)",
            "the exact solution evaluated (power series, |z| ≤ 1 here)",
            lambda t: fractional.mittag_leffler(-(t**ALPHA), ALPHA),
        ),
        (
            "FractionalTF.step_response",
            "1 − FractionalTF([(1, 0)], [(1, 0.5), (1, 0)]).step_response(t)",
            "exact step response (Mittag-Leffler partial fractions)",
            lambda t: 1 - np.asarray(system.step_response(t).outputs).ravel(),
        ),
        (
            "solve_fode",
            "solve_fode([(1, 0.5), (1, 0)], t, initial=[1.0])",
            "the general solver with Caputo initial conditions",
            lambda t: np.asarray(
                fractional.solve_fode([(1.0, ALPHA), (1.0, 0.0)], t, initial=[1.0]).outputs
            ).ravel(),
        ),
        (
            "to_oustaloup",
            "1 − control.step_response(G, t)",
            f"G the same system's to_oustaloup({wl:g}, {wh:g}, {order}): Oustaloup filters, "
            "simulated by python-control",
            lambda t: 1 - np.asarray(ct.step_response(oustaloup, t).outputs).ravel(),
        ),
    ]
    rows = []
    for name, call, note, route in routes:
        cells = {}
        for n in SIZES:
            t = grid(n)
            cells[n] = measure(lambda t=t, route=route: route(t), relaxation_exact(t), repeat)
        rows.append(("pendulab", call, note, cells))
        names.append(name)
    return rows


def run_peer(arguments: list[str]) -> dict:
    command = [sys.executable, str(PEER_SCRIPT), *arguments]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=PEER_TIMEOUT)
    except subprocess.TimeoutExpired:
        return {"status": "killed"}
    lines = done.stdout.strip().splitlines()
    if done.returncode != 0 or not lines:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        return {"status": "failed", "message": last}
    return json.loads(lines[-1])


def peer_relaxation(repeat: int) -> list[tuple[str, str, str, dict]]:
    rows = []
    for peer, (_, _, call, note) in PEERS.items():
        cells, over = {}, None
        for n in SIZES:
            if not installed(peer):
                cells[n] = {"status": "not installed"}
            elif over is not None:
                cells[n] = {"status": "skipped", "message": f"N = {over:,} took over the cap"}
            else:
                arguments = ["relaxation", peer, str(n), "--repeat", str(repeat)]
                cells[n] = run_peer([*arguments, "--budget", str(PEER_BUDGET)])
                status = cells[n]["status"]
                if status in ("over cap", "killed") or (
                    status == "ok" and max(cells[n]["times"]) > CAP_SECONDS
                ):
                    over = n
        rows.append((peer, call, note, cells))
    return rows


# -- formatting ----------------------------------------------------------------------------


def cell_texts(cell: dict, repeat: int) -> tuple[str, str]:
    """(error, time) texts of one measurement."""
    status = cell["status"]
    if status == "ok":
        runs = len(cell["times"])
        suffix = "" if runs >= repeat else f" ({runs} run{'s' if runs > 1 else ''})"
        return error_text(cell["error"]), median_text(cell["times"]) + suffix
    if status == "over cap":
        return "stopped", f"> {CAP_SECONDS:.0f}"
    if status == "killed":
        return "killed (hung)", f"> {PEER_TIMEOUT:.0f}"
    if status == "skipped":
        return "skipped", "–"
    if status == "not installed":
        return "not installed", "–"
    return f"failed: {cell.get('message', '')}", "–"


def orders(cells: dict, key: str = "error") -> list[str]:
    """Observed order at each N against the N before it ("–" for the first), from ``key``."""
    texts = ["–"]
    for coarse, fine in zip(SIZES, SIZES[1:], strict=False):
        a, b = cells[coarse], cells[fine]
        order = None
        if a["status"] == "ok" and b["status"] == "ok":
            order = observed_order(a[key], b[key], fine / coarse)
        texts.append("–" if order is None else number(order, 2))
    return texts


def method_text(call: str, note: str) -> str:
    return f"`{call}`: {note}" if note else f"`{call}`"


def relaxation_rows(rows, repeat: int) -> list[list[str]]:
    """One table row per method and N; the method is named on its first row."""
    out = []
    for library, call, note, cells in rows:
        if all(cell["status"] == "not installed" for cell in cells.values()):
            out.append([library, method_text(call, note), "all", "not installed", "–", "–"])
            continue
        for i, (n, order) in enumerate(zip(SIZES, orders(cells), strict=True)):
            error, seconds = cell_texts(cells[n], repeat)
            first = i == 0
            name = [library, method_text(call, note)] if first else ["", ""]
            out.append([*name, power_text(n), error, order, seconds])
    return out


def power_text(n: int) -> str:
    return error_text(float(n)).replace("1.0×", "")


def target_text(rows, names: list[str]) -> str:
    """Whether the two exact routes meet issue 9's target at the largest N."""
    n = SIZES[-1]
    verdicts = []
    for name, (_, _, _, cells) in zip(names[:2], rows[:2], strict=True):
        cell = cells[n]
        met = (
            cell["status"] == "ok"
            and cell["error"] <= TARGET_ERROR
            and statistics.median(cell["times"]) < TARGET_SECONDS
        )
        verdicts.append(f"`{name}`: {'met' if met else 'NOT met'}")
    return (
        f"Issue 9's target for pendulab, a maximum error ≤ {error_text(TARGET_ERROR)} at "
        f"N = {power_text(n)} in under {TARGET_SECONDS} s: " + "; ".join(verdicts) + ".\n"
    )


def relaxation_section(repeat: int) -> str:
    names: list[str] = []
    rows = pendulab_relaxation(repeat, names) + peer_relaxation(repeat)
    table = markdown_table(
        "The relaxation D^0.5 y = −y, y(0) = 1 on [0, 1]: maximum error against "
        "erfcx(√t) and median wall time",
        "bench-relaxation",
        ["library", "method", "N", "max error", "observed order", "time (s)"],
        relaxation_rows(rows, repeat),
    )
    return table + "\n" + target_text(rows, names)


def bug_judges() -> dict:
    """bug -> (the exact answer, as written; whether a result shows the bug)."""
    ml, step = EXPECTED["differint-mittag-leffler"], EXPECTED["fotf-step"]
    ml_text = f"{number(ml, 5)} (erfcx(10))"
    return {
        "differint-mittag-leffler": (ml_text, lambda r: abs(r["got"] - ml) > 1e-2 * ml),
        "fotf-mittag-leffler": (ml_text, lambda r: abs(r["got"] - ml) > 1e-2 * ml),
        "differint-gl": (
            "error ≈ that at t = 1 everywhere",
            lambda r: r["right"] < r["samples"] // 2,
        ),
        "differint-gl-odd": ("1001 values", lambda r: r["got"] != 1001),
        "fotf-step": (
            f"{number(step, 4)} (t^0.5/Γ(1.5))",
            lambda r: abs(r["got"] / step - 1) > 1e-2,
        ),
        # the docstring's example must run and give y = 1 + x
        "differint-pc": ("runs; y = 1 + x", lambda r: r["got"] > 1e-6),
    }


def bug_rows() -> list[list[str]]:
    judges = bug_judges()
    rows = []
    for name, (peer, call, note, _) in BUGS.items():
        result = run_peer(["bug", name])
        status = result["status"]
        if status not in ("ok", "raised"):
            message = f"{status} {result.get('message', '')}".strip()
            rows.append([peer, method_text(call, note), "–", message, "–"])
            continue
        exact, shows_bug = judges[name]
        wrong = status == "raised" or shows_bug(result)
        measured = measured_text(name, result)
        rows.append([peer, method_text(call, note), exact, measured, verdict(wrong)])
    return rows


def verdict(wrong: bool) -> str:
    return "bug reproduced" if wrong else "not reproduced (correct)"


def measured_text(name: str, result: dict) -> str:
    if result["status"] == "raised":
        return f"raises `{result['message']}`"
    if name == "differint-gl":
        return (
            f"max error {error_text(result['max_error'])} at t = {result['where']:g}; "
            f"{error_text(result['last_error'])} at t = 1; {result['right']} of "
            f"{result['samples']} samples within twice that"
        )
    if name == "differint-gl-odd":
        return f"{result['got']:.0f} values"
    if name == "differint-pc":
        return f"max error {error_text(result['got'])}"
    got = result["got"]
    return error_text(got) if abs(got) >= 1e4 else number(got, 4)


def pendulab_contrast_rows() -> list[list[str]]:
    """pendulab on the bugs' problems, judged by the same tests as the peers."""
    judges = bug_judges()
    ml = float(fractional.mittag_leffler(-10.0, ALPHA))
    t = np.linspace(0.0, 1.0, 1_000)
    errors = np.abs(fractional.grunwald_letnikov(t**2, ALPHA, t[1]) - power_exact(t, 2.0, ALPHA))
    right = int(np.count_nonzero(errors <= 2 * errors[-1]))
    step = fractional.FractionalTF([(1.0, 0.0)], [(1.0, ALPHA)]).step_response(grid(5_000, 5.0))
    last = float(np.asarray(step.outputs).ravel()[-1])
    exact_ml, exact_step = EXPECTED["differint-mittag-leffler"], EXPECTED["fotf-step"]
    cases = [
        (
            method_text("mittag_leffler(-10.0, 0.5)", ""),
            "differint-mittag-leffler",
            {"got": ml},
            f"{number(ml, 5)} (error {error_text(abs(ml - exact_ml))})",
        ),
        (
            method_text("grunwald_letnikov(t**2, 0.5, t[1])", "the same 1000 samples"),
            "differint-gl",
            {"right": right, "samples": t.size},
            f"max error {error_text(errors.max())}; {error_text(errors[-1])} at t = 1; "
            f"{right} of {t.size} samples within twice that",
        ),
        (
            method_text("FractionalTF([(1, 0)], [(1, 0.5)]).step_response(t)[-1]", "the same t"),
            "fotf-step",
            {"got": last},
            f"{number(last, 4)} (error {error_text(abs(last - exact_step))})",
        ),
    ]
    rows = []
    for call, bug, result, measured in cases:
        exact, shows_bug = judges[bug]
        rows.append(
            ["pendulab", call, exact, measured, "wrong" if shows_bug(result) else "correct"]
        )
    return rows


def bug_section() -> str:
    return markdown_table(
        "Known peer bugs, each shown by one call, and pendulab on the same problems",
        "bench-peer-bugs",
        ["library", "call", "exact", "measured", "verdict"],
        bug_rows() + pendulab_contrast_rows(),
    )


def operator_section(repeat: int) -> str:
    gl, rl, cap = fractional.grunwald_letnikov, fractional.riemann_liouville, fractional.caputo
    operators = [
        ("grunwald_letnikov(f, 0.5, h)", "GL derivative", ALPHA, lambda f, h: gl(f, ALPHA, h)),
        ("riemann_liouville(f, 0.5, h)", "RL derivative, L1", ALPHA, lambda f, h: rl(f, ALPHA, h)),
        ("caputo(f, 0.5, h)", "Caputo derivative, L1", ALPHA, lambda f, h: cap(f, ALPHA, h)),
        (
            'caputo(f, 0.5, h, method="bdf2")',
            "Caputo derivative, BDF2 convolution quadrature",
            ALPHA,
            lambda f, h: cap(f, ALPHA, h, method="bdf2"),
        ),
        ("grunwald_letnikov(f, -0.5, h)", "GL integral", -ALPHA, lambda f, h: gl(f, -ALPHA, h)),
        (
            "fractional_integral(f, 0.5, h)",
            "RL integral, product trapezoid",
            -ALPHA,
            lambda f, h: fractional.fractional_integral(f, ALPHA, h),
        ),
    ]
    rows = []
    for call, note, order, operator in operators:
        cells = {}
        for n in SIZES:
            t = grid(n)
            f, h, exact = t**2, t[1], power_exact(t, 2.0, order)
            cells[n] = measure(lambda f=f, h=h, op=operator: op(f, h), exact, repeat)
        pairs = zip(SIZES, orders(cells), orders(cells, "end_error"), strict=True)
        for i, (n, order, end_order) in enumerate(pairs):
            cell = cells[n]
            rows.append(
                [
                    method_text(call, note) if i == 0 else "",
                    power_text(n),
                    error_text(cell["error"]),
                    order,
                    error_text(cell["end_error"]),
                    end_order,
                    cell_texts(cell, repeat)[1],
                ]
            )
    header = ["method", "N", "max error", "observed order", "error at t = 1", "observed order"]
    header.append("time (s)")
    return markdown_table(
        "Fractional operators of f = t² on [0, 1] (order ±0.5) against "
        "Γ(3)/Γ(3 ∓ 0.5) t^(2 ∓ 0.5): maximum error, observed orders between "
        "consecutive N, median wall time",
        "bench-operators",
        header,
        rows,
    )


def oustaloup_section(repeat: int) -> str:
    wl, wh = 1e-2, 1e2
    omega = np.logspace(-2, 2, 801)
    inner = (omega >= 10 * wl) & (omega <= wh / 10)
    system = fractional.FractionalTF([(1.0, 0.0)], [(1.0, ALPHA), (1.0, 0.0)])
    cases = []
    for refined in (False, True):
        kind = "refined" if refined else "standard"
        for order in (2, 4, 6):
            cases.append(
                (
                    f"oustaloup(0.5, 1e-2, 1e2, {order}{', refined=True' if refined else ''})",
                    kind,
                    order,
                    lambda order=order, refined=refined: fractional.oustaloup(
                        ALPHA, wl, wh, order, refined
                    ),
                    (1j * omega) ** ALPHA,
                )
            )
    exact_system = np.asarray(system.frequency_response(omega).complex).ravel()
    for refined in (False, True):
        cases.append(
            (
                'FractionalTF.parse("1/(s^0.5 + 1)").to_oustaloup(1e-2, 1e2, 4'
                f"{', refined=True' if refined else ''})",
                "refined" if refined else "standard",
                4,
                lambda refined=refined: system.to_oustaloup(wl, wh, 4, refined),
                exact_system,
            )
        )
    rows = []
    for call, kind, order, build, exact in cases:
        filt, times = time_runs(build, repeat)
        ratio = filt(1j * omega) / exact
        magnitude = np.abs(20 * np.log10(np.abs(ratio)))
        phase = np.abs(np.degrees(np.angle(ratio)))
        rows.append(
            [
                f"`{call}`",
                kind,
                str(order),
                number(magnitude.max(), 3),
                number(magnitude[inner].max(), 3),
                number(phase.max(), 2),
                number(phase[inner].max(), 3),
                median_text(times),
            ]
        )
    return markdown_table(
        "Oustaloup filters on the band 10⁻²–10² rad/s against the exact frequency response "
        "(largest errors at 801 frequencies over the band; inner: one decade inside each edge)",
        "bench-oustaloup",
        [
            "filter",
            "kind",
            "order N",
            "dB error, band",
            "dB error, inner",
            "phase error (°), band",
            "phase error (°), inner",
            "build (s)",
        ],
        rows,
    )


def report(repeat: int) -> str:
    parts = [
        "<!-- Written by `python benchmarks/fractional.py --write`: do not edit by hand. -->\n",
        machine_text(),
        relaxation_section(repeat),
        bug_section(),
        operator_section(repeat),
        oustaloup_section(repeat),
    ]
    return "\n".join(parts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="timed runs per cell (median)")
    parser.add_argument("--write", action="store_true", help=f"also write {RESULTS.name}")
    args = parser.parse_args(argv)
    single_threaded(sys.argv[1:] if argv is None else argv)
    text = report(args.repeat)
    print(text)
    if args.write:
        RESULTS.parent.mkdir(parents=True, exist_ok=True)
        RESULTS.write_text(text)
        print(f"written: {RESULTS.relative_to(HERE.parent)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
