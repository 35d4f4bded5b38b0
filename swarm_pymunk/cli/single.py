"""The commands on one scenario or result: check, run, render, shape; schema and bench."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any

from swarm_pymunk.cli.lines import _warn, _warnings_as_lines
from swarm_pymunk.errors import InputError, ScenarioWarning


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

    limit = budget.memory_limit(args.memory_limit)
    with budget.limited(limit):  # a shape's fit (while loading: range auto) obeys it too
        scenario = _load(args)
        # after the load: a scenario refused there needs none of the simulator (~0.5 s)
        from swarm_pymunk.run.setup import preflight
        from swarm_pymunk.shapes.build import ShapeCache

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
    _save(result, out)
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


def _save(result: Any, out: Path) -> None:
    """Save the run; a save that fails (a full disk) ends the run `failed`, not `running`."""
    from swarm_pymunk.results.result import mark_ended

    try:
        result.save(out)
    except OSError as exc:
        where = f" ({exc.filename})" if exc.filename else ""
        try:
            mark_ended(out, "failed", f"saving failed: {exc.strerror or exc}{where}")
        except OSError:
            pass  # the manifest cannot be written either: a reader refuses it as unfinished
        raise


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
    from swarm_pymunk.results.summary import summary_lines

    lines = summary_lines(result.status, result.scenario.name, result.metrics, out, written)
    print("\n".join(lines))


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
