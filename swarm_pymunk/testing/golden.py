"""Golden files of final formations: what is stored, how it is compared, with what tolerance.

A golden is readable YAML::

    # swarm_pymunk formation golden, written by the formation_regression fixture.
    # Regenerate: pytest tests/test_foo.py --force-regen   (then review the diff)
    format: 1
    scenario: fig4c-repulsion-circle
    seed: 0
    duration: 30.0
    final_time: 30.0
    status: completed
    robots: 40              # alive in the last frame
    removed: []             # start-order indices of robots removed by events
    metrics: {boundary_error_max: 0.0123, ...}   # final metrics, wall_time left out
    positions:              # alive robots at the end, start order, m, rounded to 1e-6
    - [6.999912, 0.012345]

Positions are compared permutation-invariantly (`compare_formations`, max displacement
<= `tolerance`); metrics with the per-metric tolerances of `METRIC_TOLERANCES`.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from swarm_pymunk.input.files import InputFileError, read_regular
from swarm_pymunk.testing.compare import compare_formations

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result

__all__ = [
    "DEFAULT_TOLERANCE",
    "FORMAT",
    "METRIC_TOLERANCES",
    "POSITION_DECIMALS",
    "SKIPPED_METRICS",
    "compare_golden",
    "dump_golden",
    "formation_record",
    "load_golden",
]

FORMAT = 1
"""Version of the golden layout; a golden with another version must be regenerated."""

POSITION_DECIMALS = 6
"""Positions are stored rounded to 1e-6 m (rounding moves a robot by at most 7.1e-7 m)."""

METRIC_DIGITS = 10
"""Metrics are stored with 10 significant digits."""

DEFAULT_TOLERANCE = 1e-6
"""Default largest allowed displacement of a robot from its golden position, m.

Runs are bit-exact on one machine; across machines floating point may differ slightly.
1e-6 m covers the storage rounding (<= 7.1e-7 m); pass a larger `tolerance` for a
scenario whose contacts amplify last-bit differences.
"""

SKIPPED_METRICS = frozenset({"wall_time"})
"""Metrics never stored: they measure the machine, not the formation."""

POSITION = "position"
"""Marker in METRIC_TOLERANCES: the absolute tolerance is the position tolerance, m."""

FRAME = "frame"
"""Marker in METRIC_TOLERANCES: the absolute tolerance is one recorded frame, s."""

METRIC_TOLERANCES: dict[str, tuple[float, float | str]] = {
    # name: (rtol, atol); |obtained - golden| <= atol + rtol * |golden|
    "boundary_error_mean": (0.0, POSITION),  # metres, moves with the positions
    "boundary_error_max": (0.0, POSITION),
    "min_separation": (0.0, POSITION),
    "max_edge_length": (0.0, POSITION),
    "on_boundary_fraction": (0.0, 1e-9),  # a fraction of robots: exact
    "edges_kept": (0.0, 1e-9),  # a fraction of edges: exact
    "spacing_cv": (1e-5, 1e-6),  # dimensionless
    "energy_final": (1e-5, 1e-6),
    "energy_increase_max": (1e-3, 1e-6),  # a max of frame-to-frame rises: sensitive
    "converged_time": (0.0, FRAME),  # quantised to recorded frames
    "contacts": (0.05, 2.0),  # contact begins are chaotic across machines
    "contacts_robot_robot": (0.05, 2.0),
    "contacts_robot_obstacle": (0.05, 2.0),
    "repulsion_clips": (0.05, 2.0),  # counts of clipped pairs, as chaotic as contacts
    "proximity_clips": (0.05, 2.0),
    "phi_S": (1e-5, 1e-6),
}
"""Per-metric (rtol, atol). A metric not listed gets DEFAULT_METRIC_TOLERANCE."""

DEFAULT_METRIC_TOLERANCE: tuple[float, float] = (1e-6, 1e-6)
"""(rtol, atol) of a numeric metric not in METRIC_TOLERANCES."""


def _sig(x: float, digits: int = METRIC_DIGITS) -> float:
    return float(f"{x:.{digits}g}") if math.isfinite(x) else x


def _plain(v: Any) -> Any:
    """A metric value as a YAML-friendly builtin (numpy scalars unwrapped, floats rounded)."""
    if isinstance(v, np.generic):
        v = v.item()
    if isinstance(v, bool) or v is None or isinstance(v, str | int):
        return v
    if isinstance(v, float):
        return _sig(v)
    if isinstance(v, list | tuple | np.ndarray):
        return [_plain(x) for x in v]
    if isinstance(v, Mapping):
        return {str(k): _plain(x) for k, x in v.items()}
    return str(v)


def formation_record(result: Result, *, rounded: bool = True) -> dict[str, Any]:
    """What a golden stores about `result` (see the module docstring), as builtins.

    `rounded=False` keeps the positions at full precision: the record a run is compared
    with, so that the golden's own rounding (<= 7.1e-7 m) is the only one in the comparison
    (rounding both sides can turn a 1e-12 m change into a 1e-6 m step).
    """
    alive = np.asarray(result.alive[-1], dtype=bool)
    pos = np.asarray(result.positions[-1], dtype=np.float64)[alive]
    if rounded:
        pos = np.round(pos, POSITION_DECIMALS)
    pos = pos + 0.0  # no -0.0 in the file
    metrics = {k: _plain(v) for k, v in sorted(result.metrics.items()) if k not in SKIPPED_METRICS}
    scenario = result.scenario
    return {
        "format": FORMAT,
        "scenario": scenario.name,
        "seed": int(scenario.seed),
        "duration": float(scenario.duration),
        "final_time": _sig(float(result.times[-1])) if len(result.times) else None,
        "status": result.status,
        "robots": int(alive.sum()),
        "removed": [int(i) for i in np.flatnonzero(~alive)],
        "metrics": metrics,
        "positions": [[float(x), float(y)] for x, y in pos],
    }


def dump_golden(
    path: str | os.PathLike[str], record: Mapping[str, Any], test_file: str | None = None
) -> Path:
    """Write `record` as a golden YAML file (directories created); return its path.

    `test_file` (the test module, as the user would pass it to pytest) goes into the
    header comment that says how to regenerate the file.
    """
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    body = {k: v for k, v in record.items() if k not in ("metrics", "positions")}
    header = (
        "# swarm_pymunk formation golden, written by the formation_regression fixture.\n"
        f"# Regenerate: pytest {test_file or '<test file>'} --force-regen"
        "   (then review the diff)\n"
    )
    text = header + yaml.safe_dump(body, sort_keys=False, width=100)
    text += yaml.safe_dump({"metrics": dict(record["metrics"])}, sort_keys=False, width=100)
    text += yaml.safe_dump(
        {"positions": list(record["positions"])}, sort_keys=False, default_flow_style=None
    )
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, out)
    return out


MAX_GOLDEN_BYTES = 256 * 2**20
"""Largest golden file read, bytes (100,000 robots take about 5 MB)."""


class GoldenError(ValueError):
    """A golden file that cannot be read or is not a formation golden; says why."""


def load_golden(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read a golden file written by `dump_golden`.

    Raises:
        GoldenError: unreadable (not a regular file, too large), not YAML, or not a
            formation golden (a mapping whose `positions` are [x, y] pairs of numbers and
            whose `metrics` are a mapping).
    """
    try:
        data = yaml.safe_load(read_regular(path, MAX_GOLDEN_BYTES))
    except InputFileError as exc:
        raise GoldenError(f"cannot read the golden: {exc}") from None
    except yaml.YAMLError as exc:
        where = getattr(exc, "problem_mark", None)
        line = f" at line {where.line + 1}" if where is not None else ""
        raise GoldenError(f"damaged golden (not YAML{line})") from None
    if not isinstance(data, dict):
        raise GoldenError(f"not a formation golden (a YAML {type(data).__name__})")
    positions = data.get("positions")
    if not isinstance(positions, list) or not all(_is_pair(p) for p in positions):
        raise GoldenError("damaged golden: `positions` is not a list of [x, y] numbers")
    if not isinstance(data.get("metrics", {}), dict):
        raise GoldenError("damaged golden: `metrics` is not a mapping")
    return data


def _is_pair(p: object) -> bool:
    return (
        isinstance(p, list)
        and len(p) == 2
        and all(isinstance(x, int | float) and not isinstance(x, bool) for x in p)
    )


def _resolve(
    name: str,
    position_tolerance: float,
    frame: float,
    overrides: Mapping[str, tuple[float, float] | None],
) -> tuple[float, float] | None:
    if name in overrides:
        tol = overrides[name]
        return None if tol is None else (float(tol[0]), float(tol[1]))
    rtol, atol = METRIC_TOLERANCES.get(name, DEFAULT_METRIC_TOLERANCE)
    if atol == POSITION:
        atol = position_tolerance
    elif atol == FRAME:
        atol = frame + 1e-9
    return float(rtol), float(atol)


def _same_number(a: float, b: float, rtol: float, atol: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= atol + rtol * abs(b)


def compare_golden(
    obtained: Mapping[str, Any],
    golden: Mapping[str, Any],
    *,
    tolerance: float = DEFAULT_TOLERANCE,
    frame: float = 0.0,
    metric_tolerances: Mapping[str, tuple[float, float] | None] | None = None,
    robot_ids: np.ndarray | None = None,
) -> list[str]:
    """Differences between an obtained record and a golden, one message line each.

    Args:
        obtained: `formation_record` of the run under test.
        golden: the loaded golden.
        tolerance: largest allowed displacement of any robot after optimal assignment, m.
        frame: seconds between recorded frames (the tolerance of `converged_time`).
        metric_tolerances: per-metric (rtol, atol) replacing the defaults; None skips one.
        robot_ids: start-order index of each obtained position, for the message.

    Returns:
        Empty when everything matches.
    """
    if golden.get("format") != FORMAT:
        return [f"golden format {golden.get('format')!r}, expected {FORMAT}: regenerate it"]
    problems = _header_problems(obtained, golden)
    problems += _position_problems(obtained, golden, tolerance, robot_ids)
    mo, mg = dict(obtained.get("metrics", {})), dict(golden.get("metrics", {}))
    overrides = dict(metric_tolerances or {})
    for name in sorted(set(mo) | set(mg)):
        tol = _resolve(name, tolerance, frame, overrides)
        if tol is not None:
            problems += _metric_problems(name, mo, mg, tol)
    return problems


def _header_problems(obtained: Mapping[str, Any], golden: Mapping[str, Any]) -> list[str]:
    """Status, seed, duration, robot counts and the final time."""
    problems = [
        f"{key}: obtained {obtained.get(key)!r}, golden {golden.get(key)!r}"
        for key in ("status", "seed", "duration", "robots", "removed")
        if obtained.get(key) != golden.get(key)
    ]
    ft_o, ft_g = obtained.get("final_time"), golden.get("final_time")
    if (ft_o is None) != (ft_g is None) or (
        ft_o is not None and not _same_number(float(ft_o), float(ft_g), 0.0, 1e-9)
    ):
        problems.append(f"final_time: obtained {ft_o!r} s, golden {ft_g!r} s")
    return problems


def _position_problems(
    obtained: Mapping[str, Any],
    golden: Mapping[str, Any],
    tolerance: float,
    robot_ids: np.ndarray | None,
) -> list[str]:
    """The formation against the golden's, up to relabelling, and the robots that moved."""
    a = np.asarray(obtained["positions"], dtype=np.float64).reshape(-1, 2)
    b = np.asarray(golden["positions"], dtype=np.float64).reshape(-1, 2)
    diff = compare_formations(a, b)
    if diff.within(tolerance):
        return []
    ids = robot_ids if robot_ids is not None else np.arange(len(a))
    line = (
        f"positions: max displacement {diff.max_displacement:.3g} m > tolerance "
        f"{tolerance:.3g} m (mean {diff.mean_displacement:.3g} m, Hausdorff "
        f"{diff.hausdorff:.3g} m, Chamfer {diff.chamfer:.3g} m, "
        f"{int(np.count_nonzero(diff.displacements > tolerance))} of {diff.n_a} robots moved)"
    )
    if diff.count_mismatch:
        line += f"; {diff.n_a} robots obtained, {diff.n_b} in the golden"
    problems = [line]
    for p in diff.worst_pairs:
        if p.distance <= tolerance:
            break
        problems.append(
            f"  robot {int(ids[p.i])} at ({p.a[0]:.6f}, {p.a[1]:.6f}), golden "
            f"#{p.j} at ({p.b[0]:.6f}, {p.b[1]:.6f}): displacement {p.distance:.3g} m"
        )
    return problems


def _metric_problems(
    name: str, mo: dict[str, Any], mg: dict[str, Any], tol: tuple[float, float]
) -> list[str]:
    """One metric against the golden's, within (rtol, atol)."""
    if name not in mg:
        return [f"metric {name}: {mo[name]!r} is new (not in the golden)"]
    if name not in mo:
        return [f"metric {name}: missing (golden {mg[name]!r})"]
    vo, vg = mo[name], mg[name]
    numeric = all(isinstance(v, int | float) and not isinstance(v, bool) for v in (vo, vg))
    if numeric and not _same_number(float(vo), float(vg), *tol):
        return [
            f"metric {name}: obtained {vo!r}, golden {vg!r} "
            f"(|diff| {abs(float(vo) - float(vg)):.3g} > {tol[1]:.3g} + {tol[0]:.3g}·|golden|)"
        ]
    if not numeric and vo != vg:
        return [f"metric {name}: obtained {vo!r}, golden {vg!r}"]
    return []
