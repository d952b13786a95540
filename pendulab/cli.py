"""Command-line interface: ``python -m pendulab ...``.

Commands
--------
``identify pendulum FILE.csv [--json]``
    AR(2) least squares (the report's method) and the damped-sinusoid fit.
``identify servo FILE.csv [FILE.csv ...] [--json]``
    Free two-pole fit, critically damped fit with dead time, settling-time rule.
``identify plant --servo FILE... --pendulum FILE --plant FILE... [--json]``
    The gain ``K`` of the full plant from its step recordings.
``check-data PATH...``
    Validate recordings (files or folders of ``*.csv``).
``synthesize FOLDER``
    Regenerate the reference recordings from the truth model.

Problems with input files are printed as one line, ``error: <file>: <problem>``,
and the exit code is 2. Nothing prints a traceback for bad input.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from .data import RecordingError, find_step, load_recording, require_oscillation, sampling_summary
from .servo_pendulum.identification import identify_pendulum, identify_plant, identify_servo

__all__ = ["main", "build_parser"]


def _format_pole(p: complex) -> str:
    return f"{p.real:.4f} {'+' if p.imag >= 0 else '-'} {abs(p.imag):.4f}j"


def _pendulum(args) -> int:
    result = identify_pendulum(load_recording(args.file, "pendulum"))
    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
        return 0
    c1, c2 = result.ar_coefficients
    fit = result.fit
    print(f"pendulum free response: {result.source} (Ts = {result.sample_time:g} s)")
    print(
        f"  natural frequency  {fit.natural_frequency:.4f} +/- {fit.natural_frequency_std:.4f} rad/s"
        "   (damped-sinusoid fit)"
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
    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
        return 0
    print(f"servo: {len(result.steps)} step recording(s)")
    for s in result.steps:
        print(f"  {s.source}: u step {s.step.amplitude:+.4f} rad at {s.step.time:g} s")
        print(
            f"    critically damped fit  p = {s.critical.pole:.4f} rad/s, gamma = {s.critical.gain:.3f}, "
            f"DC gain = {s.critical.dc_gain:.4f}, dead time = {s.critical.delay:.4f} s"
        )
        print(
            f"    free two-pole fit      poles {_format_pole(s.free.poles[0])}, "
            f"overshoot {s.free.overshoot:.2f} %"
        )
        print(
            f"    settling-time rule     t_s = {s.settling.settling_time:.3f} s -> p = -4/t_s = "
            f"{s.settling.pole:.3f} rad/s"
        )
    print(
        f"  average: p = {result.pole:.4f} rad/s, gamma = {result.gain:.3f}, DC gain = {result.dc_gain:.4f}"
    )
    print(f"  worst dead time: {result.delay:.4f} s")
    return 0


def _plant(args) -> int:
    pendulum = identify_pendulum(load_recording(args.pendulum, "pendulum"))
    servo = identify_servo([load_recording(f, "servo") for f in args.servo])
    wn, zeta = (
        pendulum.ar_natural_frequency_and_damping
        if args.ar
        else (pendulum.natural_frequency, pendulum.damping_ratio)
    )
    result = identify_plant(
        [load_recording(f, "plant") for f in args.plant], servo.gain, servo.pole, wn, zeta
    )
    a1, a0 = result.pendulum_a1, result.pendulum_a0
    summary = {
        "plant_gain": result.plant_gain,
        "numerator_gain": result.numerator_gain,
        "servo": {"pole": servo.pole, "gain": servo.gain},
        "pendulum": {"a1": a1, "a0": a0, "source": "AR(2)" if args.ar else "damped-sinusoid fit"},
        "per_step": [{"source": s.source, "delay": s.delay, "gain": s.gain} for s in result.steps],
    }
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    print(f"full plant: K = {result.plant_gain:.4f}, K gamma = {result.numerator_gain:.3f}")
    for s in result.steps:
        print(f"  {s.source}: best dead time {s.delay:.4f} s, own K {s.gain:.4f}")
    return 0


def _csv_files(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        files.extend(sorted(p.glob("*.csv")) if p.is_dir() else [p])
    return files


def _check(args) -> int:
    files = _csv_files(args.paths)
    if not files:
        raise RecordingError(f"{' '.join(args.paths)}: no CSV files found")
    failures = 0
    for path in files:
        try:
            recording = load_recording(path)
            if recording.kind in ("servo", "plant"):
                find_step(recording, "u")
            elif recording.kind == "pendulum":
                require_oscillation(recording, "theta")
            print(f"ok    {sampling_summary(recording)}")
        except RecordingError as error:
            failures += 1
            print(f"error: {error}", file=sys.stderr)
    return 2 if failures else 0


def _synthesize(args) -> int:
    from .servo_pendulum.experiments import write_reference_data

    for path in write_reference_data(args.folder):
        print(f"wrote {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for documentation and tests)."""
    parser = argparse.ArgumentParser(
        prog="python -m pendulab", description=__doc__.split("\n\n")[0]
    )
    commands = parser.add_subparsers(dest="command", required=True)

    identify = commands.add_parser("identify", help="identify a part of the plant from recordings")
    parts = identify.add_subparsers(dest="part", required=True)
    pendulum = parts.add_parser("pendulum", help="pendulum from a free response (t, theta)")
    pendulum.add_argument("file")
    pendulum.add_argument("--json", action="store_true", help="print one JSON object")
    pendulum.set_defaults(handler=_pendulum)
    servo = parts.add_parser("servo", help="servo from step responses (t, u, phi)")
    servo.add_argument("files", nargs="+")
    servo.add_argument("--json", action="store_true", help="print one JSON object")
    servo.set_defaults(handler=_servo)
    plant = parts.add_parser("plant", help="full-plant gain K from step responses (t, u, theta)")
    plant.add_argument("--pendulum", required=True, help="free response (t, theta)")
    plant.add_argument("--servo", nargs="+", required=True, help="servo steps (t, u, phi)")
    plant.add_argument("--plant", nargs="+", required=True, help="full-plant steps (t, u, theta)")
    plant.add_argument(
        "--ar", action="store_true", help="use the AR(2) pendulum poles, as the report does"
    )
    plant.add_argument("--json", action="store_true", help="print one JSON object")
    plant.set_defaults(handler=_plant)

    check = commands.add_parser("check-data", help="validate recordings")
    check.add_argument("paths", nargs="+", help="CSV files or folders")
    check.set_defaults(handler=_check)

    synth = commands.add_parser("synthesize", help="regenerate the reference recordings")
    synth.add_argument("folder")
    synth.set_defaults(handler=_synthesize)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code (2 for bad input)."""
    args = build_parser().parse_args(argv)
    try:
        with np.errstate(divide="raise", invalid="raise", over="raise"):
            return args.handler(args)
    except RecordingError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader went away (e.g. `| head`): not an error of ours.
        sys.stdout = None
        return 0
    except FloatingPointError as error:
        files = [str(f) for f in _input_files(args)]
        print(
            f"error: {', '.join(files) or 'input'}: numerical failure ({error}); check the recordings",
            file=sys.stderr,
        )
        return 2


def _input_files(args) -> list:
    files = []
    for name in ("file", "pendulum"):
        if getattr(args, name, None):
            files.append(getattr(args, name))
    for name in ("files", "servo", "plant", "paths"):
        files.extend(getattr(args, name, None) or [])
    return files
