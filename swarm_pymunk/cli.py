"""The `swarm-pymunk` command (also `python -m swarm_pymunk`): the only module that prints.

Exit codes: 0 done; 1 the run failed (blow-up) or was interrupted, an output could not be
written, or an unexpected error (one line; `--debug` shows the traceback); 2 bad input — a
scenario, sweep file, result directory, flag or a run above the memory limit — as one line
naming the key, file or flag and what to change.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import traceback
import warnings
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path
from typing import Any, NoReturn

from swarm_pymunk.errors import InputError, RunError, ScenarioWarning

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


# ---------------------------------------------------------------- entry point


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


def _warn(message: object) -> None:
    print(f"warning: {' '.join(str(message).split())}", file=sys.stderr)


@contextmanager
def _one_line_warnings() -> Any:
    """Show every warning as it comes as one `warning: ...` line (no source line below it)."""
    before = warnings.showwarning

    def show(
        message: Warning | str, category: type[Warning], filename: str, lineno: int, *_: object
    ) -> None:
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


def _load(args: argparse.Namespace) -> Any:
    from swarm_pymunk.input.scenario import load_scenario, parse_set

    overrides = dict(parse_set(s) for s in args.sets)
    with _warnings_as_lines(ScenarioWarning):
        return load_scenario(Path(args.scenario), overrides)


# ---------------------------------------------------------------- commands


def _validated(args: argparse.Namespace, *, video: bool) -> tuple[Any, Any, Any]:
    """Load the scenario and make every pre-run check, as `run` and `check` both do.

    Returns:
        (scenario, memory estimate, shape cache holding the built targets).
    """
    from swarm_pymunk.input import budget
    from swarm_pymunk.run.sim import preflight
    from swarm_pymunk.shapes.build import ShapeCache

    limit = budget.memory_limit(args.memory_limit)
    with budget.limited(limit):  # a shape's fit (while loading: range auto) obeys it too
        scenario = _load(args)
        estimate = budget.run_estimate(scenario, video=video, streamed=True)
        budget.check(estimate, limit)
        shapes = ShapeCache()
        with _warnings_as_lines(ScenarioWarning):
            preflight(scenario, shapes)  # starts, obstacles, walls, G_d: what `run` refuses
    return scenario, estimate, shapes


def _check(args: argparse.Namespace) -> int:
    from swarm_pymunk.input import budget
    from swarm_pymunk.input.checks import assumption_report

    scenario, estimate, _ = _validated(args, video=True)
    lines, problems = assumption_report(scenario)
    print(f"{args.scenario}: valid scenario '{scenario.name}'")
    for line in lines:
        print(f"  {line}")
    print(f"  memory: about {budget.format_bytes(estimate.total)} ({estimate.describe()})")
    print(f"  disk: up to {budget.format_bytes(budget.disk_bytes(scenario))} (trajectory.zarr)")
    for p in problems:
        _warn(p)
    return 0


def _run(args: argparse.Namespace) -> int:
    from swarm_pymunk.input import budget
    from swarm_pymunk.input.checks import assumption_report
    from swarm_pymunk.results import resultdir
    from swarm_pymunk.results.result import discard_run, mark_ended, mark_running
    from swarm_pymunk.run.sim import simulate

    video = args.video or "mp4"
    scenario, _, shapes = _validated(args, video=video != "none")
    out = Path(args.out) if args.out else Path("renders") / scenario.name
    budget.check_disk(scenario, out)
    if video != "none":
        budget.check_video(scenario.duration, scenario.render.fps, scenario.render.speed)
    for problem in assumption_report(scenario)[1]:  # the paper's §4.1 assumptions, before the run
        _warn(problem)
    created = resultdir.claim(out)
    mark_running(out, scenario)
    try:
        with _warnings_as_lines(ScenarioWarning):  # those of the checks are not repeated
            result = simulate(scenario, progress=not args.quiet, out=out, shape_cache=shapes)
    except InputError:  # an infeasible start: nothing ran, leave nothing behind
        discard_run(out, created)
        raise
    except KeyboardInterrupt:  # during setup, before the first step: nothing was recorded
        mark_ended(out, "interrupted", "interrupted before the first step")
        raise
    except Exception as exc:
        mark_ended(out, "failed", f"{type(exc).__name__}: {' '.join(str(exc).split())}")
        raise
    result.save(out)
    for warning in result.warnings:  # e.g. contact that did not hold (deep overlaps)
        _warn(warning)
    written, render_failed = [], False
    if len(result.times):  # a run that failed at its first step has no frame to draw
        written, render_failed = _write_outputs(result, out, video, quiet=args.quiet)
    if not args.quiet:
        _summary(result, out, written)
    if result.status != "completed":
        print(f"error: run {result.status}: {result.reason} (kept in {out}/)", file=sys.stderr)
        return 1
    return 1 if render_failed else 0


def _write_outputs(result: Any, out: Path, video: str, *, quiet: bool) -> tuple[list[Path], bool]:
    """Video and figures; a missing encoder is one error line, the data is saved anyway."""
    from swarm_pymunk.render import RenderError, render_outputs
    from swarm_pymunk.run.interrupts import sigterm_as_interrupt

    try:
        with sigterm_as_interrupt():  # SIGTERM while encoding: no partial file left behind
            return render_outputs(result, out, video=video, progress=not quiet), False
    except RenderError as exc:
        print(f"error: {' '.join(str(exc).split())}", file=sys.stderr)
        return [], True


def _summary(result: Any, out: Path, written: list[Path]) -> None:
    from swarm_pymunk.results.metrics import HEADLINE_METRICS

    m = result.metrics
    print(f"{result.status}: {result.scenario.name} -> {out}/")
    for key in HEADLINE_METRICS:
        print(f"  {key}: {m.get(key)}")
    for path in written:
        print(f"  wrote {path}")


def _render(args: argparse.Namespace) -> int:
    from swarm_pymunk.input import budget
    from swarm_pymunk.results import resultdir
    from swarm_pymunk.results.result import Result

    where = Path(args.result_dir)
    if where.is_dir():  # a run writing here is refused; one claiming it meanwhile is, too
        resultdir.lock(where)
    result = Result.load(where)  # before importing the renderer: fail fast
    drawn = resultdir.drawn_from(resultdir.read_manifest(where))
    from swarm_pymunk.render import parse_size, render_outputs

    try:
        size = parse_size(args.size)
    except ValueError as exc:
        raise InputError(f"--{exc}") from None
    if size is not None and not args.gif and (size[0] % 2 or size[1] % 2):
        w, h = size
        _warn(
            f"--size {w}x{h}: an MP4 video needs even sides and is written {w - w % 2}x{h - h % 2}"
        )
    render = result.scenario.render
    duration = float(result.times[-1] - result.times[0]) if len(result.times) else 0.0
    budget.check_video(duration, args.fps or render.fps, render.speed)
    from swarm_pymunk.run.interrupts import sigterm_as_interrupt

    with sigterm_as_interrupt():  # SIGTERM (Slurm, `timeout`) like Ctrl-C: partial files removed
        paths = render_outputs(
            result,
            Path(args.result_dir),
            video="gif" if args.gif else "mp4",
            progress=not args.quiet,
            fps=args.fps,
            size=size,
            trails=args.trails,
            drawn=drawn,
        )
    if not args.quiet:
        for p in paths:
            print(p)
    return 0


def _shape(args: argparse.Namespace) -> int:
    from swarm_pymunk.render.shapeplot import plot_scenario_shapes, shape_target

    if args.out is not None:  # before the fit, which can take long
        try:
            _writable_file(shape_target(args.out, "scenario"), "--out")
        except ValueError as exc:
            raise InputError(str(exc)) from None
    scenario = _load(args)
    try:
        target = shape_target(args.out, scenario.name)
    except ValueError as exc:
        raise InputError(str(exc)) from None
    print(plot_scenario_shapes(scenario, target))
    return 0


def _writable_file(target: Path, flag: str) -> None:
    """Refuse an output file that cannot be written, before any work (exit 2).

    Raises:
        InputError: `target` is a directory, a device or another non-regular file, or lies
            under a file, or in a directory this user cannot write.
    """
    if target.is_dir():
        raise InputError(f"{flag} {target}: is a directory, expected a file")
    if target.exists() and not target.is_file():
        raise InputError(f"{flag} {target}: not a regular file (a device, FIFO or socket)")
    parent = target.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise InputError(f"{flag} {target}: {parent} is not a directory")
    if not os.access(parent, os.W_OK):
        raise InputError(f"{flag} {target}: cannot write in {parent} (permission denied)")


def _sweep(args: argparse.Namespace) -> int:
    from swarm_pymunk.input import budget
    from swarm_pymunk.run.interrupts import sigterm_as_interrupt
    from swarm_pymunk.sweep import SweepWarning, default_out, run_sweep

    limit = budget.memory_limit(args.memory_limit, machine=True)
    try:
        with sigterm_as_interrupt(), _warnings_as_lines(SweepWarning, ScenarioWarning):
            summary = run_sweep(
                args.sweep,
                out=args.out,
                workers=args.workers,
                scheduler=args.scheduler,
                progress=_SweepBar(args.quiet),
                memory_limit=limit,
            )
    except KeyboardInterrupt:
        where = args.out if args.out is not None else default_out(args.sweep)
        print(
            f"interrupted: finished runs are in {where}; run the same command again to resume",
            file=sys.stderr,
        )
        return 1
    if not args.quiet:
        print(
            f"{summary.total} runs ({summary.resumed} resumed, {summary.ran} run now): "
            f"{summary.succeeded} succeeded, {summary.failed} failed; "
            f"{summary.csv_path}, {summary.summary_path}",
            file=sys.stderr,
        )
    return 0


def _atlas(args: argparse.Namespace) -> int:
    from swarm_pymunk.atlas import default_out, run_atlas
    from swarm_pymunk.input import budget
    from swarm_pymunk.run.interrupts import sigterm_as_interrupt
    from swarm_pymunk.sweep import SweepWarning

    try:
        with sigterm_as_interrupt(), _warnings_as_lines(SweepWarning, ScenarioWarning):
            result = run_atlas(
                args.scenario,
                quick=args.quick,
                out=args.out,
                workers=args.workers,
                scheduler=args.scheduler,
                progress=_SweepBar(args.quiet, "atlas"),
                memory_limit=budget.memory_limit(args.memory_limit, machine=True),
                videos=not args.no_videos,
            )
    except KeyboardInterrupt:
        where = args.out if args.out is not None else default_out(args.scenario)
        print(f"interrupted: finished runs are in {where}; run it again to resume", file=sys.stderr)
        return 1
    if not args.quiet:
        for line in result.findings:
            print(f"  {line}")
        print(
            f"{result.total} runs ({result.resumed} resumed, {result.ran} run now) in "
            f"{result.wall_time:.0f} s: {result.html}, {result.png}",
            file=sys.stderr,
        )
    return 0


class _SweepBar:
    """A sweep's tqdm bar: done / failed / left in the postfix, tqdm's ETA."""

    def __init__(self, quiet: bool, desc: str = "sweep"):
        self.quiet, self.bar, self.done, self.failed, self.total = quiet, None, 0, 0, 0
        self.desc = desc

    def start(self, total: int, rows: list[dict[str, Any]]) -> None:
        from tqdm.auto import tqdm

        self.total, self.done = total, len(rows)
        self.failed = sum(r.get("status") != "completed" for r in rows)
        self.bar = tqdm(
            total=total,
            initial=self.done,
            unit="run",
            desc=self.desc,
            disable=self.quiet,
            dynamic_ncols=True,
            smoothing=0.05,
            file=sys.stderr,
        )
        self._postfix()

    def _postfix(self) -> None:
        if self.bar is not None:
            left = self.total - self.done
            self.bar.set_postfix(done=self.done, failed=self.failed, left=left, refresh=False)

    def add(self, row: dict[str, Any] | None) -> None:
        self.done += 1
        if row is not None and row.get("status") != "completed":
            self.failed += 1
        self._postfix()
        if self.bar is not None:
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _schema(args: argparse.Namespace) -> int:
    if args.markdown:
        from swarm_pymunk.input.docgen import scenario_reference

        print(scenario_reference(), end="")
        return 0
    from swarm_pymunk.schema.scenario import Scenario

    print(json.dumps(Scenario.model_json_schema(), indent=2))
    return 0


def _bench(args: argparse.Namespace) -> int:
    from swarm_pymunk.run.bench import bench_lines, memory_run, run_bench

    try:
        sizes = tuple(int(x) for x in args.sizes.split(",") if x.strip())
    except ValueError:
        raise InputError(
            f"--sizes: expected comma-separated integers, got {args.sizes!r}"
        ) from None
    if not sizes or min(sizes) < 2 or max(sizes) > 1_000_000:
        raise InputError(f"--sizes: expected robot counts from 2 to 1,000,000, got {args.sizes!r}")
    if args.json:  # before the bench, which takes minutes
        _writable_file(Path(args.json), "--json")
    report = run_bench(sizes)
    for line in bench_lines(report):
        print(line)
    if args.memory:
        report["memory"] = memory_run()
        print(f"memory: {report['memory']}")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(report, indent=2))
    return 0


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
