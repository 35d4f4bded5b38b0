"""Warnings as `warning: ...` lines on stderr (the command is the only module that prints)."""

from __future__ import annotations

import sys
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import Any


def _warn(message: object) -> None:
    print(f"warning: {' '.join(str(message).split())}", file=sys.stderr)


@contextmanager
def _one_line_warnings() -> Any:
    """Show each distinct warning once, as it comes, as one `warning: ...` line.

    Distinct by category, message and origin (file and line): a library that warns each
    time it reads a file (PIL on a damaged EXIF block, read by the check, the run and the
    render) says it once per command. Python's own once-per-location registry does not
    hold here: every `warnings.catch_warnings` block on the way resets it.
    """
    before = warnings.showwarning
    shown: set[tuple[str, str, str, int]] = set()

    def show(
        message: Warning | str, category: type[Warning], filename: str, lineno: int, *_: object
    ) -> None:
        key = (category.__name__, " ".join(str(message).split()), filename, lineno)
        if key in shown:
            return
        shown.add(key)
        where = f"{Path(filename).name}:{lineno}"
        _warn(f"{message} ({category.__name__} at {where})")

    warnings.showwarning = show
    try:
        yield
    finally:
        warnings.showwarning = before


_SHOWN: set[tuple[str, str]] = set()
"""(category, message) of the warnings `_warnings_as_lines` printed in this process."""


@contextmanager
def _warnings_as_lines(*categories: type[Warning]) -> Any:
    """Print warnings of `categories` as `warning: ...` lines as they come.

    Other warnings go to the handler outside (one line each under `main`), under Python's
    usual filters.
    Nothing is recorded and nothing replayed: each warning is shown once, when it is raised
    (a warning raised while showing another cannot feed back into a list being read).
    """
    with warnings.catch_warnings():
        outer = warnings.showwarning

        def show(
            message: Warning | str,
            category: type[Warning],
            filename: str,
            lineno: int,
            file: Any = None,
            line: str | None = None,
        ) -> None:
            if issubclass(category, categories):
                key = (category.__name__, " ".join(str(message).split()))
                if key not in _SHOWN:  # a check repeated by the run says it once
                    _SHOWN.add(key)
                    _warn(message)
            else:
                outer(message, category, filename, lineno, file, line)

        warnings.showwarning = show
        for category in categories:
            warnings.simplefilter("always", category)
        yield
