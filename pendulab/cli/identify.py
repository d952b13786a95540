"""The recording commands: ``identify pendulum|servo|plant|rig``, ``check-data``, ``synthesize``.

Each handler imports the identification it runs when it runs, so that the other commands do
not pay for it.
"""

from __future__ import annotations

import argparse
import math
import sys
import warnings
from pathlib import Path

from .output import BadInputError, _format_pole, _print_json, _require_finite

__all__ = ["add_commands"]


def _quiet_fits() -> None:
    """Silence scipy's fit warnings (inside the caller's ``warnings.catch_warnings``)."""
    from scipy.optimize import OptimizeWarning

    warnings.simplefilter("ignore", OptimizeWarning)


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


def _pendulum(args) -> int:
    from ..data import load_recording
    from ..servo_pendulum import free_response

    _quiet_fits()
    recording = load_recording(args.file, "pendulum")
    chosen = free_response.identify_free_response(recording, args.model)
    summary = _require_finite(chosen, [args.file])
    if args.json:
        _print_json(summary)
        return 0
    for warning in chosen.warnings:
        print(f"warning: {warning}")
    result = chosen.linear
    c1, c2 = result.ar_coefficients
    fit = result.fit
    print(f"pendulum free response: {result.source} (Ts = {result.sample_time:g} s)")
    if chosen.held:
        print(f"  held before release {chosen.held:.2f} s at the start, left out of the fits")
    print(
        f"  estimator          {summary['estimator']} (--model {args.model}: {chosen.model}); "
        f"amplitude {math.degrees(chosen.amplitude):.1f} deg"
    )
    if chosen.swing is not None:
        s = chosen.swing
        print(
            f"  nonlinear fit      omega_n = {s.natural_frequency:.5f} +/- "
            f"{s.natural_frequency_std:.2g} rad/s, zeta = {s.damping_ratio:.5f} +/- "
            f"{s.damping_ratio_std:.2g}, drag c = {s.quadratic_drag:.4g} +/- "
            f"{s.quadratic_drag_std:.2g} 1/rad, dry mu = {s.coulomb_friction:.4g} +/- "
            f"{s.coulomb_friction_std:.2g} rad/s^2 ({s.friction_law})"
        )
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
    from ..data import load_recording
    from ..servo_pendulum import identification

    _quiet_fits()
    result = identification.identify_servo([load_recording(f, "servo") for f in args.files])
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
    from ..data import load_recording
    from ..servo_pendulum import identification

    _quiet_fits()
    pendulum = identification.identify_pendulum(load_recording(args.pendulum, "pendulum"))
    servo = identification.identify_servo([load_recording(f, "servo") for f in args.servo])
    recordings = [load_recording(f, "plant") for f in args.plant]
    result = identification.identify_plant_from_parts(
        pendulum, servo, recordings, args.pendulum_model or "refit"
    )
    summary = _require_finite(result, [args.pendulum, *args.servo, *args.plant])
    if args.json:
        _print_json(summary)
        return 0
    _print_plant(result)
    return 0


def _rig(args) -> int:
    from ..servo_pendulum import identification

    _quiet_fits()
    files = identification.find_rig_files(args.folder)
    result = identification.identify_rig(args.folder, args.pendulum_model or "refit")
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
    from ..data import find_step, load_recording, require_oscillation, require_response

    recording = load_recording(path)
    if recording.kind in ("servo", "plant"):
        step = find_step(recording, "u")
        require_response(recording, "phi" if recording.kind == "servo" else "theta", step)
    elif recording.kind == "pendulum":
        require_oscillation(recording, "theta")
    return recording


def _check(args) -> int:
    from ..data import RecordingError, sampling_summary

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
    from ..servo_pendulum.exercise_data import write_exercise_data
    from ..servo_pendulum.experiments import write_reference_data

    try:
        written = write_reference_data(args.folder)
        written += write_exercise_data(Path(args.folder) / "exercises")
    except OSError as error:  # a file in the way (NotADirectoryError), no permission, disk full
        reason = error.strerror or str(error).removeprefix(f"{args.folder}: ")
        raise BadInputError(
            f"{args.folder}: cannot write the recordings there ({reason})"
        ) from None
    for path in written:
        print(f"wrote {path}")
    return 0


def _pendulum_model(text: str) -> str:
    """``--pendulum-model``'s value, checked against the models the identification knows."""
    from ..servo_pendulum.identification import PENDULUM_MODELS

    if text not in PENDULUM_MODELS:
        choices = ", ".join(PENDULUM_MODELS)
        raise argparse.ArgumentTypeError(f"invalid choice: {text!r} (choose from {choices})")
    return text


def _add_pendulum_model(parser: argparse.ArgumentParser) -> None:
    group = parser.add_mutually_exclusive_group()
    group.add_argument(
        "--pendulum-model",
        type=_pendulum_model,
        metavar="MODEL",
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


def add_commands(commands, json_help: str) -> None:
    """Register ``identify``, ``check-data`` and ``synthesize``.

    Parameters
    ----------
    commands : argparse._SubParsersAction
        The top-level parser's subcommands.
    json_help : str
        The help text of every ``--json`` flag.
    """
    identify = commands.add_parser(
        "identify",
        help="identify a part of the rig from recordings",
        description="Identify the pendulum, the servo, the full plant or the whole rig.",
    )
    parts = identify.add_subparsers(
        dest="part", required=True, metavar="PART", help="what to identify"
    )

    pendulum = parts.add_parser(
        "pendulum",
        help="pendulum from a free response (t, theta)",
        description="Natural frequency and damping ratio of the pendulum from a free response: "
        "the damped-sinusoid fit and the report's AR(2) least squares.",
    )
    pendulum.add_argument("file", metavar="FILE", help="free response CSV (columns t, theta)")
    pendulum.add_argument(
        "--model",
        choices=("auto", "linear", "nonlinear"),
        default="auto",
        help="the estimator of omega_n and zeta: 'linear' (the damped-sinusoid fit, valid "
        "within the report's +/-30 deg from the release), 'nonlinear' (sin theta with "
        "viscous, quadratic and dry friction, the initial state fitted), or 'auto' (default: "
        "nonlinear beyond 30 deg, from mid-swing, or with dry friction; linear otherwise)",
    )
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
