"""The `swarm-pymunk` command (also `python -m swarm_pymunk`): the only module that prints.

Exit codes: 0 done; 1 the run failed (blow-up) or was interrupted, an output could not be
written, or an unexpected error (one line; `--debug` shows the traceback); 2 bad input — a
scenario, sweep file, result directory, flag or a run above the memory limit — as one line
naming the key, file or flag and what to change.
"""

from __future__ import annotations

import argparse
import sys
import traceback
from collections.abc import Callable

from swarm_pymunk.cli.batch import _atlas, _sweep
from swarm_pymunk.cli.lines import _one_line_warnings, _warn, _warnings_as_lines
from swarm_pymunk.cli.parser import build_parser
from swarm_pymunk.cli.single import _bench, _check, _render, _run, _schema, _shape
from swarm_pymunk.errors import InputError, RunError
from swarm_pymunk.results import summary as _started  # noqa: F401  (the command's start time)

__all__ = ["_one_line_warnings", "_warn", "_warnings_as_lines", "build_parser", "main"]


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help(sys.stderr)
        return 2
    debug = bool(getattr(args, "debug", False))
    try:
        with _one_line_warnings():
            return _COMMANDS[args.command](args)
    except InputError as exc:
        return _fail(exc, 2, debug)
    except KeyboardInterrupt:  # before a run started, or outside one: nothing to keep
        print("interrupted", file=sys.stderr)
        return 1
    except Exception as exc:
        return _fail(exc, 1, debug)


def _fail(exc: BaseException, code: int, debug: bool) -> int:
    """Print an error as one line (the traceback first with --debug); return `code`."""
    if debug:
        traceback.print_exception(exc, file=sys.stderr)
    text = " ".join(str(exc).split()) or type(exc).__name__
    if isinstance(exc, OSError) and exc.strerror:
        text = f"{exc.strerror}: {exc.filename}" if exc.filename else exc.strerror
    elif not isinstance(exc, InputError | RunError):
        text = f"unexpected {type(exc).__name__}: {text} (run again with --debug for the traceback)"
    print(f"error: {text}", file=sys.stderr)
    return code


_COMMANDS: dict[str, Callable[[argparse.Namespace], int]] = {
    "run": _run,
    "check": _check,
    "render": _render,
    "shape": _shape,
    "sweep": _sweep,
    "atlas": _atlas,
    "schema": _schema,
    "bench": _bench,
}
