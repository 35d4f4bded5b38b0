"""The atlas command's refinement options, added to its parser by the CLI.

add_arguments(parser)  # --only, --precision, --budget, --no-duration-check
run_atlas(path, **refine_kwargs(args))
"""

from __future__ import annotations

import argparse
from typing import Any

__all__ = ["add_arguments", "refine_kwargs"]


def _fraction(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number in (0, 1), got {text!r}") from None
    if not 0 < v < 1:
        raise argparse.ArgumentTypeError(f"expected a number in (0, 1), got {text!r}")
    return v


def _runs(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}")
    return v


def _names(text: str) -> list[str]:
    names = [n.strip() for n in text.split(",") if n.strip()]
    if not names:
        raise argparse.ArgumentTypeError(f"expected factor names separated by commas, got {text!r}")
    return names


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add --only, --precision, --budget and --no-duration-check to the atlas parser."""
    parser.add_argument(
        "--only",
        type=_names,
        metavar="FACTOR[,FACTOR]",
        help="study only these factors (e.g. ground_friction,delta)",
    )
    parser.add_argument(
        "--precision",
        type=_fraction,
        default=0.05,
        help="refine each breaking point until its 95%% interval is within ± this fraction "
        "of the estimate (default 0.05)",
    )
    parser.add_argument(
        "--budget",
        type=_runs,
        default=120,
        metavar="RUNS",
        help="most refinement runs per breaking point (default 120; 0: the ladder only)",
    )
    parser.add_argument(
        "--no-duration-check",
        action="store_true",
        help="skip rerunning the cells beside each breaking point at 2.5× the duration",
    )


def refine_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    """run_atlas's keyword arguments from the parsed options."""
    return {
        "only": args.only,
        "precision": args.precision,
        "budget": args.budget,
        "duration_check": not args.no_duration_check,
    }
