"""The ``handouts`` command: ``python -m pendulab handouts --out DIR [--chapters N ...]``.

:func:`add_parser` registers it on the top-level parser's subcommands; its
handler :func:`run` imports :mod:`pendulab.handouts.coursework` (and so
nbconvert) only when the command runs, so the other commands do not pay for
it. Bad input (a chapter the book does not have, a folder that cannot be
written, unbalanced solution markers) is one line ``error: ...`` on standard
error and exit code 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register the ``handouts`` command.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subcommands (``parser.add_subparsers()``).

    Returns
    -------
    argparse.ArgumentParser
        The command's parser; its ``handler`` default is :func:`run`.
    """
    parser = subparsers.add_parser(
        "handouts",
        help="the chapters as coursework: student and instructor notebooks, printable handouts",
        description="Write, per chapter, a student notebook (solutions replaced by nbgrader's "
        "stubs, outputs cleared), a printable student handout (PDF with xelatex and pandoc, "
        "else one self-contained HTML file) into DIR/student, and the complete instructor "
        "notebook into DIR/instructor. Prints one line per file written.",
    )
    parser.add_argument(
        "--out", required=True, type=Path, metavar="DIR", help="folder to write into"
    )
    parser.add_argument(
        "--chapters",
        nargs="+",
        type=int,
        metavar="N",
        help="chapter numbers as the book numbers them (default: every chapter of _toc.yml)",
    )
    parser.add_argument(
        "--execute",
        action="store_true",
        help="run each chapter for its instructor notebook instead of copying the book's "
        "stored outputs",
    )
    parser.add_argument(
        "--printable",
        choices=("auto", "pdf", "html"),
        default="auto",
        help="the printable handout: a PDF if xelatex and pandoc are installed (auto, the "
        "default), or always pdf or html",
    )
    parser.add_argument(
        "--book",
        type=Path,
        default=None,
        metavar="DIR",
        help="the book's root, with _toc.yml (default: the clone pendulab is installed from)",
    )
    parser.set_defaults(handler=run)
    return parser


def run(args: argparse.Namespace) -> int:
    """Write the handouts that ``args`` ask for and print one line per file.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``out``, ``chapters``, ``execute``, ``printable``, ``book``.

    Returns
    -------
    int
        0 on success, 2 for bad input (with one line on standard error), 1 if a
        module the command needs (nbconvert) is not installed.
    """
    try:
        from .coursework import BOOK_DIR, write_handouts
    except ModuleNotFoundError as error:  # pendulab installed without its handouts' dependencies
        print(
            f"error: the handouts command needs {error.name} (pip install {error.name})",
            file=sys.stderr,
        )
        return 1
    try:
        written = write_handouts(
            args.out,
            args.chapters,
            book_dir=args.book or BOOK_DIR,
            execute=args.execute,
            printable=args.printable,
        )
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    for path in written:
        print(f"wrote {path}")
    return 0
