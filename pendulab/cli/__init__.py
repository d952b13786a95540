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
    Regenerate the reference recordings from the truth model (and the exercise
    recordings into ``FOLDER/exercises``).
``handouts --out DIR [--chapters N ...]``
    The chapters as coursework: per chapter a student notebook (solutions
    replaced by nbgrader's stubs, outputs cleared), a printable student handout
    (PDF with xelatex, else one self-contained HTML file) and the complete
    instructor notebook (:mod:`pendulab.handouts`).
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
import sys
import warnings

from .. import __version__
from ..handouts import command as handouts_command
from . import cartpole, identify
from .output import BUG_REPORT, BadInputError

__all__ = ["main", "build_parser", "BadInputError"]

# --------------------------------------------------------------------------- parser
DESCRIPTION = (
    "Re-compute the servo-pendulum identification from CSV recordings: the pendulum, "
    "the servo, the full plant's gain K, or the whole rig; validate recordings; "
    "regenerate the reference data; simulate the thesis' cart-pole under a PID. "
    "Exit codes: 0 success, 2 bad input, "
    "1 internal error (a bug)."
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
    json_help = "print one JSON object instead of text"
    identify.add_commands(commands, json_help)
    cartpole.add_command(commands, json_help)
    handouts_command.add_parser(commands)
    return parser


def _is_bad_input(error: Exception) -> bool:
    """Whether ``error`` is the input's fault: a recording's, or one the command found."""
    if isinstance(error, BadInputError):
        return True
    data = sys.modules.get("pendulab.data")  # only loaded commands can raise its errors
    return data is not None and isinstance(error, data.RecordingError)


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
            # (The fits' OptimizeWarning likewise, by the identification commands.)
            warnings.simplefilter("ignore", RuntimeWarning)
            return args.handler(args)
    except BrokenPipeError:
        # The reader went away (e.g. `| head`): not an error of ours.
        sys.stdout = None
        return 0
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # noqa: BLE001 - the last resort: one line, never a traceback
        if _is_bad_input(error):
            print(f"error: {error}", file=sys.stderr)
            return 2
        files = ", ".join(str(f) for f in _input_files(args)) or "no input files"
        message = " ".join(str(error).split()) or "no message"
        print(
            f"error: internal error ({type(error).__name__}: {message}) on {files}; {BUG_REPORT}",
            file=sys.stderr,
        )
        return 1
