"""Command-line interface: ``python -m pendulab ...``.

Commands
--------
``identify pendulum FILE [--json]``
    The pendulum from a free response: the damped-sinusoid fit (the book's
    estimate) and the report's AR(2) least squares.
``identify servo FILE [FILE ...] [--json]``
    Per servo step: the free two-pole fit, the critically damped fit with
    dead time and the settling-time rule; then their averages.
``identify plant --pendulum FILE --servo FILE... --plant FILE... [--pendulum-model M] [--json]``
    The gain ``K`` of the full plant from its step recordings, with the
    book's estimator by default (``--pendulum-model refit``: the
    damped-sinusoid pendulum with its damping refitted on the steps, as in
    chapter 3). ``free-response`` keeps the free response's damping;
    ``ar`` (or ``--ar``) uses the report's AR(2) poles.
``identify rig FOLDER [--pendulum-model M] [--json]``
    The whole chain of chapters 1-3 on a folder laid out like ``data/``
    (:func:`~pendulab.servo_pendulum.identification.find_rig_files`).
``check-data PATH... [--json]``
    Validate recordings (files, or folders of ``*.csv``), each as the kind
    its columns name.
``synthesize FOLDER``
    Regenerate the reference recordings from the truth model.
``cartpole --kp KP --ki KI --kd KD [--lam L] [--mu M] [--method M] [--filter N] ...``
    (also ``[--gravity G] [--nonlinear] [--t-final T] [--time-step DT] [--json]``)
    The thesis' disturbance-rejection run: the cart-pole's angle loop under a
    PID on ``-theta``, hit by 1000 N for 1 ms at ``t = 0``
    (:func:`~pendulab.cartpole.angle_loop.angle_loop_summary`); also
    ``--t-final T`` (s, default 5) and ``--time-step DT`` (s, default 0.001).
    An unstable controller is a result (``stable: false``, exit 0), not an error.

``--json`` prints one JSON object (the result's ``to_dict()``); ``--version``
prints the package version.

Exit codes: 0 for success; 2 for bad input, with one line
``error: <file>: <problem>`` on standard error (argparse's usage errors also
exit with 2); 1 for an internal error, reported in one line that asks for a
bug report. Nothing prints a traceback. A result that is not finite (NaN or
infinite, e.g. from absurd units) is bad input, never printed.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from pathlib import Path

from scipy.optimize import OptimizeWarning

from . import __version__
from .data import (
    RecordingError,
    find_step,
    load_recording,
    require_oscillation,
    require_response,
    sampling_summary,
)
from .servo_pendulum.identification import (
    PENDULUM_MODELS,
    find_rig_files,
    identify_pendulum,
    identify_plant_from_parts,
    identify_rig,
    identify_servo,
)

__all__ = ["main", "build_parser"]

BUG_REPORT = "please report this as a bug, with the command line that caused it"


class BadInputError(Exception):
    """Bad input found by the command line itself (printed as ``error: <message>``)."""


# --------------------------------------------------------------------------- helpers
def _format_pole(p: complex) -> str:
    return f"{p.real:.4f} {'+' if p.imag >= 0 else '-'} {abs(p.imag):.4f}j"


def _not_finite(value, path: str = "") -> str | None:
    """The first field of a ``to_dict()`` tree that is NaN or infinite, or ``None``."""
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, list | tuple):
        items = enumerate(value)
    else:
        if isinstance(value, int | float) and not math.isfinite(value):
            return path or "result"
        return None
    for key, item in items:
        found = _not_finite(item, f"{path}[{key}]" if isinstance(key, int) else f"{path}.{key}")
        if found:
            return found.lstrip(".")
    return None


def _require_finite(result, files) -> dict:
    """``result.to_dict()``, after checking that every number in it is finite."""
    summary = result.to_dict()
    field = _not_finite(summary)
    if field is not None:
        names = ", ".join(str(f) for f in files) or "input"
        raise BadInputError(
            f"{names}: numerical failure ({field} is not finite); "
            "check the recordings' units and contents"
        )
    return summary


def _print_json(summary: dict) -> None:
    print(json.dumps(summary, indent=2, allow_nan=False))


def _print_plant(result, indent: str = "") -> None:
    print(
        f"{indent}full plant: K = {result.plant_gain:.4f}, K gamma = {result.numerator_gain:.3f}"
    )
    print(
        f"{indent}  pendulum model: {result.pendulum_source} (omega_n = "
        f"{result.natural_frequency:.4f} rad/s, zeta = {result.damping_ratio:.5f})"
    )
    for s in result.steps:
        print(f"{indent}  {s.source}: best dead time {s.delay:.4f} s, own K {s.gain:.4f}")


# --------------------------------------------------------------------------- commands
def _pendulum(args) -> int:
    result = identify_pendulum(load_recording(args.file, "pendulum"))
    summary = _require_finite(result, [args.file])
    if args.json:
        _print_json(summary)
        return 0
    c1, c2 = result.ar_coefficients
    fit = result.fit
    print(f"pendulum free response: {result.source} (Ts = {result.sample_time:g} s)")
    print(
        f"  natural frequency  {fit.natural_frequency:.4f} +/- "
        f"{fit.natural_frequency_std:.4f} rad/s   (damped-sinusoid fit)"
    )
    print(f"  damping ratio      {fit.damping_ratio:.5f} +/- {fit.damping_ratio_std:.5f}")
    print(f"  continuous poles   {_format_pole(fit.poles[0])}, {_format_pole(fit.poles[1])} rad/s")
    print(f"  report's AR(2) least squares: [-a, -b] = [{c1:.5f}, {c2:.5f}]")
    print(f"    discrete poles   {_format_pole(result.ar_discrete_poles[0])}")
    print(
        f"    continuous poles {_format_pole(result.ar_continuous_poles[0])} rad/s"
        "  (biased by sensor noise; see chapter 1)"
    )
    return 0


def _servo(args) -> int:
    result = identify_servo([load_recording(f, "servo") for f in args.files])
    summary = _require_finite(result, args.files)
    if args.json:
        _print_json(summary)
        return 0
    print(f"servo: {len(result.steps)} step recording(s)")
    for s in result.steps:
        print(f"  {s.source}: u step {s.step.amplitude:+.4f} rad at {s.step.time:g} s")
        print(
            f"    critically damped fit  p = {s.critical.pole:.4f} rad/s, "
            f"gamma = {s.critical.gain:.3f}, DC gain = {s.critical.dc_gain:.4f}, "
            f"dead time = {s.critical.delay:.4f} s"
        )
        print(
            f"    free two-pole fit      poles {_format_pole(s.free.poles[0])}, "
            f"overshoot {s.free.overshoot:.2f} %"
        )
        print(
            f"    settling-time rule     t_s = {s.settling.settling_time:.3f} s -> "
            f"p = -4/t_s = {s.settling.pole:.3f} rad/s"
        )
    print(
        f"  average: p = {result.pole:.4f} rad/s, gamma = {result.gain:.3f}, "
        f"DC gain = {result.dc_gain:.4f}"
    )
    print(f"  worst dead time: {result.delay:.4f} s")
    return 0


def _plant(args) -> int:
    pendulum = identify_pendulum(load_recording(args.pendulum, "pendulum"))
    servo = identify_servo([load_recording(f, "servo") for f in args.servo])
    recordings = [load_recording(f, "plant") for f in args.plant]
    result = identify_plant_from_parts(pendulum, servo, recordings, args.pendulum_model or "refit")
    summary = _require_finite(result, [args.pendulum, *args.servo, *args.plant])
    if args.json:
        _print_json(summary)
        return 0
    _print_plant(result)
    return 0


def _rig(args) -> int:
    files = find_rig_files(args.folder)
    result = identify_rig(args.folder, args.pendulum_model or "refit")
    pendulum, servo, plant = result.pendulum, result.servo, result.plant
    summary = _require_finite(result, [args.folder])
    if args.json:
        _print_json(summary)
        return 0
    print(
        f"rig: {args.folder} ({files.pendulum.name}, {len(files.servo)} servo step(s), "
        f"{len(files.plant)} full-plant step(s))"
    )
    print(
        f"  pendulum: omega_n = {pendulum.natural_frequency:.4f} rad/s, "
        f"zeta = {pendulum.damping_ratio:.5f} (damped-sinusoid fit of {pendulum.source})"
    )
    print(
        f"  servo: p = {servo.pole:.4f} rad/s, gamma = {servo.gain:.3f}, "
        f"DC gain = {servo.dc_gain:.4f}, worst dead time {servo.delay:.4f} s"
    )
    _print_plant(plant, indent="  ")
    return 0


def _csv_files(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        files.extend(sorted(p.glob("*.csv")) if p.is_dir() else [p])
    return files


def _check_one(path: Path):
    """Load ``path`` as the kind its columns name and run that kind's checks."""
    recording = load_recording(path)
    if recording.kind in ("servo", "plant"):
        step = find_step(recording, "u")
        require_response(recording, "phi" if recording.kind == "servo" else "theta", step)
    elif recording.kind == "pendulum":
        require_oscillation(recording, "theta")
    return recording


def _check(args) -> int:
    files = _csv_files(args.paths)
    if not files:
        raise BadInputError(f"{' '.join(args.paths)}: no CSV files found")
    rows = []
    for path in files:
        row = {"path": str(path), "ok": True, "kind": None, "samples": None}
        row.update({"sample_time": None, "error": None})
        try:
            recording = _check_one(path)
        except RecordingError as error:
            row.update(ok=False, error=str(error))
            if not args.json:
                print(f"error: {error}", file=sys.stderr)
        else:
            row.update(
                kind=recording.kind, samples=len(recording), sample_time=recording.sample_time
            )
            if not args.json:
                print(f"ok    {sampling_summary(recording)}")
        rows.append(row)
    ok = all(row["ok"] for row in rows)
    if args.json:
        _print_json({"ok": ok, "files": rows})
    return 0 if ok else 2


def _synthesize(args) -> int:
    from .servo_pendulum.experiments import write_reference_data

    try:
        written = write_reference_data(args.folder)
    except OSError as error:  # a file in the way (NotADirectoryError), no permission, disk full
        reason = error.strerror or str(error).removeprefix(f"{args.folder}: ")
        raise BadInputError(
            f"{args.folder}: cannot write the recordings there ({reason})"
        ) from None
    for path in written:
        print(f"wrote {path}")
    return 0


def _number(args, name: str) -> float | None:
    """The number given to ``--name``, or ``None`` if the option was left out."""
    text = getattr(args, name.replace("-", "_"))
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        raise BadInputError(f"cartpole --{name}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise BadInputError(f"cartpole --{name}: must be a finite number, got {text!r}")
    return value


def _cartpole_controller(values: dict, method: str = "direct"):
    """The angle controller the options ask for: the integer PID, or a FOPID."""
    from .cartpole.angle_loop import angle_pid
    from .fractional.fopid import FOPID

    if values["lam"] == 1 and values["mu"] == 1 and method == "direct":
        return angle_pid(values["kp"], values["ki"], values["kd"], values["filter"])
    if values["filter"] is not None:
        raise ValueError("--filter applies to the integer PID only (--lam 1 --mu 1, direct)")
    return FOPID(values["kp"], values["ki"], values["kd"], values["lam"], values["mu"])


def _cartpole_summary(controller, values: dict, args) -> dict:
    """Run the pulse; the integer PID by the exact continuous route, a FOPID directly."""
    import numpy as np

    from .cartpole.angle_loop import disturbance_rejection, run_parameters
    from .cartpole.fopid_loop import fopid_rejection
    from .fractional.fopid import FOPID
    from .metrics import integral_criteria, rise_time

    params = run_parameters(values["gravity"], values["t-final"], values["time-step"])
    timing = {"t_final": values["t-final"], "time_step": values["time-step"]}
    if isinstance(controller, FOPID):
        summary = fopid_rejection(
            controller, params, method=args.method, nonlinear=args.nonlinear, **timing
        ).to_dict()
    else:
        result = disturbance_rejection(controller, params, nonlinear=args.nonlinear, **timing)
        summary = result.to_dict()
        t, theta = result.response.time, result.response.outputs[2]
        with np.errstate(over="ignore", invalid="ignore"):  # an unstable run may overflow
            summary.update(integral_criteria(t, -theta) if np.all(np.isfinite(theta)) else {})
            summary["rise_time"] = rise_time(t, theta)
        summary["stability_method"] = "closed-loop poles"
        summary["method"] = "exact"
    for key in ("iae", "ise", "itae", "rise_time"):  # not finite: not a number to print
        value = summary.get(key)
        summary[key] = value if value is not None and math.isfinite(value) else None
    return summary


def _format_value(value, unit: str, digits: int = 4) -> str:
    if value is None:
        return "n/a"
    text = f"{value:.{digits}e}" if abs(value) >= 1e6 else f"{value:.{digits}f}"
    return f"{text} {unit}".rstrip()


def _cartpole(args) -> int:
    names = ("kp", "ki", "kd", "filter", "gravity", "lam", "mu", "t-final", "time-step")
    values = {name: _number(args, name) for name in names}
    try:
        controller = _cartpole_controller(values, args.method)
        summary = _cartpole_summary(controller, values, args)
    except ValueError as error:
        message = str(error)
        for name, flag in (("t_final", "--t-final"), ("time_step", "--time-step")):
            message = message.replace(name, flag)
        raise BadInputError(f"cartpole: {message}") from None
    summary["gains"] = {"kp": values["kp"], "ki": values["ki"], "kd": values["kd"]}
    summary["orders"] = {"lam": values["lam"], "mu": values["mu"]}
    summary["filter"] = values["filter"]
    if args.json:
        _print_json(summary)
        return 0
    derivative = (
        "ideal derivative"
        if values["filter"] is None
        else f"filter N = {values['filter']:g} rad/s"
    )
    if summary["closed_loop_poles"] is None or values["lam"] != 1 or values["mu"] != 1:
        derivative = f"lambda = {values['lam']:g}, mu = {values['mu']:g}, {args.method} solver"
    print(
        f"cart-pole angle loop: {summary['controller']} kp = {values['kp']:g} N/rad, "
        f"ki = {values['ki']:g} N/(rad s), kd = {values['kd']:g} N s/rad, {derivative}"
    )
    model = "nonlinear plant" if args.nonlinear else "linear model"
    print(
        f"  {model}, g = {summary['gravity']:g} m/s^2; 1000 N for 1 ms at t = 0 (1 N s); "
        f"{values['t-final']:g} s"
    )
    verdict = "stable" if summary["stable"] else "UNSTABLE"
    if summary["closed_loop_poles"] is None:
        method = summary["stability_method"]
        print(f"  closed-loop poles  none: fractional orders; {method}: {verdict}")
    else:
        # Conjugate pairs once, with ±; real poles without a zero imaginary part.
        pairs = [complex(re, im) for re, im in summary["closed_loop_poles"] if im >= -1e-12]
        poles = ", ".join(
            f"{p.real:.4f} ± {p.imag:.4f}j" if p.imag > 1e-12 else f"{p.real:.4f}" for p in pairs
        )
        print(f"  closed-loop poles  {poles} rad/s: {verdict}")
    print(
        f"  peak angle         {_format_value(summary['peak'], 'rad')} at "
        f"{_format_value(summary['t_peak'], 's', 3)}"
    )
    print(f"  undershoot         {_format_value(summary['undershoot'], 'rad')}")
    settling = summary["settling_time"]
    if settling is not None:
        settling_text = f"{settling:.3f} s (2 % of the largest |theta|)"
    elif not summary["stable"]:
        settling_text = "none: the loop is unstable"
    else:
        settling_text = f"not settled within {summary['t_final']:g} s"
    print(f"  settling time      {settling_text}")
    print(f"  peak force         {_format_value(summary['peak_force'], 'N', 2)}")
    print(
        f"  cart velocity      {_format_value(summary['cart_velocity'], 'm/s')} at the end "
        f"(largest |x| {_format_value(summary['cart_excursion'], 'm', 3)})"
    )
    rise = _format_value(summary["rise_time"], "s", 4)
    print(f"  rise time          {rise} (10-90 % of |theta| to its first peak)")
    units = {"iae": "rad s", "ise": "rad^2 s", "itae": "rad s^2"}
    criteria = [
        "n/a" if summary[k] is None else f"{summary[k]:.4e} {unit}" for k, unit in units.items()
    ]
    print(f"  IAE, ISE, ITAE     {', '.join(criteria)}")
    if summary["diverged"]:
        print(
            f"  the response overflowed: the numbers are those up to t = "
            f"{summary['t_final']:.3f} s"
        )
    return 0


# --------------------------------------------------------------------------- parser
DESCRIPTION = (
    "Re-compute the servo-pendulum identification from CSV recordings: the pendulum, "
    "the servo, the full plant's gain K, or the whole rig; validate recordings; "
    "regenerate the reference data; simulate the thesis' cart-pole under a PID. "
    "Exit codes: 0 success, 2 bad input, "
    "1 internal error (a bug)."
)


def _add_pendulum_model(parser: argparse.ArgumentParser) -> None:
    group = parser.add_mutually_exclusive_group()
    group.add_argument(
        "--pendulum-model",
        choices=list(PENDULUM_MODELS),
        default=None,  # "refit"; None lets argparse see "--ar --pendulum-model refit" as a clash
        help="the pendulum in the full-plant model: 'refit' (default, as the book's chapter 3: "
        "damped-sinusoid fit of the free response, damping refitted on the steps), "
        "'free-response' (the damped-sinusoid fit as it is), or 'ar' (the report's AR(2) poles)",
    )
    group.add_argument(
        "--ar",
        dest="pendulum_model",
        action="store_const",
        const="ar",
        help="the same as --pendulum-model ar (the report's method)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for documentation and tests).

    Returns
    -------
    argparse.ArgumentParser
        The parser of ``python -m pendulab``.
    """
    parser = argparse.ArgumentParser(prog="python -m pendulab", description=DESCRIPTION)
    parser.add_argument("--version", action="version", version=f"pendulab {__version__}")
    commands = parser.add_subparsers(
        dest="command", required=True, metavar="COMMAND", help="what to do"
    )

    identify = commands.add_parser(
        "identify",
        help="identify a part of the rig from recordings",
        description="Identify the pendulum, the servo, the full plant or the whole rig.",
    )
    parts = identify.add_subparsers(
        dest="part", required=True, metavar="PART", help="what to identify"
    )
    json_help = "print one JSON object instead of text"

    pendulum = parts.add_parser(
        "pendulum",
        help="pendulum from a free response (t, theta)",
        description="Natural frequency and damping ratio of the pendulum from a free response: "
        "the damped-sinusoid fit and the report's AR(2) least squares.",
    )
    pendulum.add_argument("file", metavar="FILE", help="free response CSV (columns t, theta)")
    pendulum.add_argument("--json", action="store_true", help=json_help)
    pendulum.set_defaults(handler=_pendulum)

    servo = parts.add_parser(
        "servo",
        help="servo from step responses (t, u, phi)",
        description="Critically damped servo model with dead time, the free two-pole fit and "
        "the settling-time rule, per step and averaged.",
    )
    servo.add_argument(
        "files", nargs="+", metavar="FILE", help="servo step CSV files (columns t, u, phi)"
    )
    servo.add_argument("--json", action="store_true", help=json_help)
    servo.set_defaults(handler=_servo)

    plant = parts.add_parser(
        "plant",
        help="full-plant gain K from step responses (t, u, theta)",
        description="The gain K of the full plant by regression on its step recordings, with "
        "the servo and pendulum identified from their own recordings.",
    )
    plant.add_argument(
        "--pendulum", required=True, metavar="FILE", help="free response (t, theta)"
    )
    plant.add_argument(
        "--servo", nargs="+", required=True, metavar="FILE", help="servo steps (t, u, phi)"
    )
    plant.add_argument(
        "--plant", nargs="+", required=True, metavar="FILE", help="full-plant steps (t, u, theta)"
    )
    _add_pendulum_model(plant)
    plant.add_argument("--json", action="store_true", help=json_help)
    plant.set_defaults(handler=_plant)

    rig = parts.add_parser(
        "rig",
        help="pendulum, servo and full plant from one folder",
        description="The whole identification chain of chapters 1-3 on a folder holding "
        "pendulum_free_response.csv, servo_step_*.csv and plant_step_*.csv.",
    )
    rig.add_argument("folder", metavar="FOLDER", help="folder of recordings laid out like data/")
    _add_pendulum_model(rig)
    rig.add_argument("--json", action="store_true", help=json_help)
    rig.set_defaults(handler=_rig)

    check = commands.add_parser(
        "check-data",
        help="validate recordings",
        description="Validate recordings, each as the kind its columns name, and print one "
        "line per file. Exit code 2 if any file fails.",
    )
    check.add_argument("paths", nargs="+", metavar="PATH", help="CSV files or folders of them")
    check.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object with a row per file (path, ok, kind, samples, sample_time, "
        "error)",
    )
    check.set_defaults(handler=_check)

    synth = commands.add_parser(
        "synthesize",
        help="regenerate the reference recordings",
        description="Regenerate the reference recordings from the truth model.",
    )
    synth.add_argument(
        "folder", metavar="FOLDER", help="folder to write into (created if missing)"
    )
    synth.set_defaults(handler=_synthesize)
    _add_cartpole(commands, json_help)
    return parser


def _add_cartpole(commands, json_help: str) -> None:
    cartpole = commands.add_parser(
        "cartpole",
        help="the cart-pole's angle loop under a PID, hit by a 1 N s pulse",
        description="The thesis' disturbance-rejection set-up: the cart-pole (thesis "
        "parameters) regulated to theta = 0 by a PID acting on -theta, with 1000 N for 1 ms "
        "added to the control force at t = 0. Prints the closed-loop poles, the peak angle, "
        "the settling time, the peak force and the cart's final velocity. An unstable "
        "controller still exits 0, with stable: false.",
    )
    numbers = (
        ("--kp", "KP", True, None, "proportional gain (N/rad)"),
        ("--ki", "KI", True, None, "integral gain (N/(rad s))"),
        ("--kd", "KD", True, None, "derivative gain (N s/rad)"),
        (
            "--filter",
            "N",
            False,
            None,
            "derivative filter kd N s/(s + N), N > 0 in rad/s (default: an ideal derivative)",
        ),
        ("--lam", "LAMBDA", False, "1", "order of the integral, ki s^-lambda (default 1)"),
        ("--mu", "MU", False, "1", "order of the derivative, kd s^mu (default 1)"),
        ("--gravity", "G", False, "9.81", "gravitational acceleration (m/s^2, default 9.81)"),
        ("--t-final", "T", False, "5", "simulated time (s, default 5)"),
        (
            "--time-step",
            "DT",
            False,
            "0.001",
            "spacing of the samples (s, at most the 1 ms pulse; default 0.001)",
        ),
    )
    for flag, metavar, required, default, text in numbers:
        # Read as text and checked by the command, so that a bad number is one error line.
        cartpole.add_argument(flag, metavar=metavar, required=required, default=default, help=text)
    cartpole.add_argument(
        "--nonlinear",
        action="store_true",
        help="simulate the nonlinear plant (the poles are then its linearization's)",
    )
    cartpole.add_argument(
        "--method",
        choices=("direct", "discrete", "exact", "oustaloup"),
        default="direct",
        help="for fractional orders: 'direct' solves the loop in the time domain by product "
        "integration (default; the only one with --nonlinear); 'discrete' runs the sampled "
        "Grunwald-Letnikov controller; 'exact' inverts the linear loop's Laplace transforms; "
        "'oustaloup' replaces each fractional power by an Oustaloup filter (N = 5, "
        "1e-3 to 1e3 rad/s)",
    )
    cartpole.add_argument("--json", action="store_true", help=json_help)
    cartpole.set_defaults(handler=_cartpole)


def _input_files(args) -> list:
    files = []
    for name in ("file", "pendulum", "folder"):
        if getattr(args, name, None):
            files.append(getattr(args, name))
    for name in ("files", "servo", "plant", "paths"):
        files.extend(getattr(args, name, None) or [])
    return files


def main(argv: list[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after ``python -m pendulab``; default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit code: 0 for success, 2 for bad input, 1 for an internal error.
    """
    args = build_parser().parse_args(argv)
    try:
        with warnings.catch_warnings():
            # Floating-point warnings from the fits would print several lines; a result that
            # is not finite is refused by _require_finite instead.
            warnings.simplefilter("ignore", RuntimeWarning)
            warnings.simplefilter("ignore", OptimizeWarning)
            return args.handler(args)
    except (RecordingError, BadInputError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader went away (e.g. `| head`): not an error of ours.
        sys.stdout = None
        return 0
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # noqa: BLE001 - the last resort: one line, never a traceback
        files = ", ".join(str(f) for f in _input_files(args)) or "no input files"
        message = " ".join(str(error).split()) or "no message"
        print(
            f"error: internal error ({type(error).__name__}: {message}) on {files}; {BUG_REPORT}",
            file=sys.stderr,
        )
        return 1
