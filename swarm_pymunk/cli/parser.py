"""The argument parser of every subcommand, with their examples."""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable
from typing import NoReturn

EXAMPLES = {
    "run": """examples:
  swarm-pymunk run scenarios/paper/fig4e-star-both.yaml
  swarm-pymunk run scenarios/paper/fig4c-star-repulsion.yaml --video gif \\
      --set robots.mass=2 --set robots.nominal_mass=1
  swarm-pymunk run my.yaml --out renders/try1 --set control.interactions.0.range=3 --quiet
  swarm-pymunk run long.yaml --memory-limit 16G""",
    "check": """examples:
  swarm-pymunk check scenarios/paper/fig4e-star-both.yaml
  swarm-pymunk check my.yaml --set robots.count=120""",
    "schema": """examples:
  swarm-pymunk schema > scenario.schema.json
  swarm-pymunk schema --markdown > docs/scenarios.md""",
    "render": """examples:
  swarm-pymunk render renders/fig4e-star-both
  swarm-pymunk render renders/fig4e-star-both --gif --fps 15 --size 640x480 --trails 5""",
    "shape": """examples:
  swarm-pymunk shape scenarios/paper/fig3-letter-P.yaml
  swarm-pymunk shape scenarios/paper/fig7-GRASP.yaml --out renders/grasp-shapes.png
  swarm-pymunk shape scenarios/paper/fig7-GRASP.yaml --out renders/grasp/""",
    "sweep": """examples:
  swarm-pymunk sweep scenarios/sweeps/mass-friction.yaml
  swarm-pymunk sweep scenarios/sweeps/noise-range.yaml --workers 2 --out renders/noise
  swarm-pymunk sweep scenarios/sweeps/damping-gain.yaml --scheduler local
  swarm-pymunk sweep scenarios/sweeps/dt-period.yaml --scheduler tcp://10.0.0.5:8786""",
    "atlas": """examples:
  swarm-pymunk atlas scenarios/paper/fig4c-star-repulsion.yaml --quick --workers 2
  swarm-pymunk atlas scenarios/paper/fig4e-star-both.yaml --out renders/atlas/fig4e""",
    "bench": """examples:
  swarm-pymunk bench
  swarm-pymunk bench --sizes 1000 --json renders/bench.json
  swarm-pymunk bench --sizes 1000 --memory""",
}


class _Parser(argparse.ArgumentParser):
    """argparse, with a bad flag reported on one line (and exit code 2)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"error: {self.prog}: {message} (see '{self.prog} --help')\n")


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


_SCHEDULER = re.compile(r"(?:(?:tcp|tls|ws|wss|ucx)://)?\[?[\w.:-]+?\]?:(\d{1,5})|inproc://\S+")


def _scheduler(text: str) -> str:
    """'local', or a Dask scheduler address with its port: tcp://host:8786, host:8786."""
    match = _SCHEDULER.fullmatch(text)
    if text != "local" and not (match and (match[1] is None or 0 < int(match[1]) < 65536)):
        raise argparse.ArgumentTypeError(
            f"expected 'local' or a scheduler address such as tcp://host:8786, got {text!r}"
        )
    return text


def _fps(text: str) -> float:
    from swarm_pymunk.schema.scenario import MAX_FPS

    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 0 < value <= MAX_FPS:  # NaN and inf fail too
        raise argparse.ArgumentTypeError(
            f"expected frames per second in (0, {MAX_FPS}], got {text!r}"
        )
    return value


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 0 <= value <= 1e6:
        raise argparse.ArgumentTypeError(f"expected seconds from 0 to 1e6, got {text!r}")
    return value


def _common() -> argparse.ArgumentParser:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument(
        "--debug",
        action="store_true",
        default=argparse.SUPPRESS,
        help="show the traceback of an unexpected error",
    )
    return common


def _add_set(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--set",
        dest="sets",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scenario key (dotted, list indices allowed; value read as YAML)",
    )


def _add_memory_limit(p: argparse.ArgumentParser, machine: bool = False) -> None:
    default = "half the physical memory" if machine else "4G or half the physical memory if less"
    p.add_argument(
        "--memory-limit",
        metavar="SIZE",
        help="refuse runs estimated to hold more than this in memory, e.g. 16G, 500M or none "
        f"(default: $SWARM_PYMUNK_MEMORY_LIMIT, else {default})",
    )


def _add_run(add: Callable[[str, str], argparse.ArgumentParser]) -> None:
    run = add("run", "run a scenario file and write its result directory")
    run.add_argument("scenario", help="scenario YAML file")
    run.add_argument(
        "--out",
        help="result directory (default: renders/<scenario name>/); an earlier result there "
        "is replaced, any other non-empty directory refused",
    )
    _add_set(run)
    run.add_argument(
        "--video",
        choices=["mp4", "gif", "none"],
        default=None,
        help="video to write into the result directory (default: mp4)",
    )
    run.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    _add_memory_limit(run)


def _add_render(add: Callable[[str, str], argparse.ArgumentParser]) -> None:
    render = add("render", "re-render a result directory's video and figures without simulating")
    render.add_argument("result_dir", help="a directory written by 'swarm-pymunk run'")
    render.add_argument("--gif", action="store_true", help="write video.gif instead of video.mp4")
    render.add_argument("--fps", type=_fps, help="video frames per second (default: render.fps)")
    render.add_argument("--size", help="frame size WxH in pixels (default: render.size)")
    render.add_argument(
        "--trails", type=_seconds, help="trail length in seconds (default: render.trails)"
    )
    render.add_argument("--quiet", action="store_true", help="no progress bar")


def _add_sweep(add: Callable[[str, str], argparse.ArgumentParser]) -> None:
    sweep = add("sweep", "run a parameter sweep: grid or sample x seeds, durable and resumable")
    sweep.add_argument("sweep", help="sweep YAML file")
    sweep.add_argument("--workers", type=_positive_int, help="parallel runs (default: CPU count)")
    sweep.add_argument(
        "--scheduler",
        type=_scheduler,
        help="'local' (a Dask LocalCluster) or a Dask scheduler address tcp://host:port",
    )
    sweep.add_argument("--out", help="store directory (default: renders/sweeps/<sweep name>/)")
    sweep.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_memory_limit(sweep, machine=True)


def _add_atlas(add: Callable[[str, str], argparse.ArgumentParser]) -> None:
    atlas = add("atlas", "a designed robustness study of a scenario: where does it break?")
    atlas.add_argument("scenario", help="scenario YAML file")
    atlas.add_argument("--quick", action="store_true", help="fewer levels and seeds (minutes)")
    atlas.add_argument("--out", help="output directory (default: renders/atlas/<scenario name>/)")
    atlas.add_argument("--workers", type=_positive_int, help="parallel runs (default: CPU count)")
    atlas.add_argument(
        "--scheduler", type=_scheduler, help="'local' (a Dask LocalCluster) or tcp://host:port"
    )
    atlas.add_argument("--no-videos", action="store_true", help="skip the best and worst videos")
    atlas.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_memory_limit(atlas, machine=True)
    from swarm_pymunk.atlas.options import add_arguments

    add_arguments(atlas)


def _add_others(add: Callable[[str, str], argparse.ArgumentParser]) -> None:
    check = add("check", "validate a scenario and report the paper's assumptions, without running")
    check.add_argument("scenario", help="scenario YAML file")
    _add_set(check)
    _add_memory_limit(check)

    schema = add("schema", "print the JSON Schema of scenario files")
    schema.add_argument(
        "--markdown", action="store_true", help="print the key reference (docs/scenarios.md)"
    )

    shape = add(
        "shape", "plot the shape function(s) of a scenario: heat map, zero set, constraint points"
    )
    shape.add_argument("scenario", help="scenario YAML file")
    shape.add_argument(
        "--out", help="PNG file, or a directory to write shape.png into (default: renders/<name>/)"
    )
    _add_set(shape)

    bench = add("bench", "time the tick against bare pymunk for 100 to 10,000 robots")
    bench.add_argument("--sizes", default="100,1000,10000", help="comma-separated robot counts")
    bench.add_argument("--json", help="also write the figures to this JSON file")
    bench.add_argument(
        "--memory",
        action="store_true",
        help="also measure peak resident memory of a 1,000-robot, 600 s run (takes minutes)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand."""
    from swarm_pymunk import __version__

    common = _common()
    parser = _Parser(
        prog="swarm-pymunk",
        description="Decentralized shape-generation controllers (Hsieh, Kumar & Chaimowicz 2008) "
        "on pymunk robots: run scenarios headless, render, sweep.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Run 'swarm-pymunk COMMAND --help' for a command's options and examples.",
        parents=[common],
    )
    parser.add_argument("--version", action="version", version=f"swarm_pymunk {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    def add(name: str, help_: str) -> argparse.ArgumentParser:
        return sub.add_parser(
            name,
            help=help_,
            description=help_,
            epilog=EXAMPLES.get(name),
            formatter_class=argparse.RawDescriptionHelpFormatter,
            parents=[common],
        )

    for adder in (_add_run, _add_others, _add_render, _add_sweep, _add_atlas):
        adder(add)
    return parser
