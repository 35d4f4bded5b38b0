"""What a run or a sweep will hold in memory, estimated before it starts, against a limit.

    estimate = run_estimate(scenario)          # bytes, by term
    check(estimate, memory_limit(None), ...)   # BudgetError above the limit

The terms of one run:

* `recorder` — the recorded trajectory. Held in memory (`simulate` without `out`, sweeps
  that keep no trajectories): allocated up front for the whole run, frames × robots × bytes
  per recorded array (positions float64 ×2, velocities float32 ×2 unless
  `record.velocities: false`, forces float32 ×2 with `record.forces`, alive 1) plus the
  per-frame series. Streamed to disk (`swarm-pymunk run`, `simulate(..., out=DIR)`): the
  chunk buffer, STREAM_CHUNKS chunks of C frames of every array (C = `store.chunk_frames`,
  about 4 MiB of positions: 256 frames at 1,000 robots, 2 at 100,000), plus the per-frame
  series and times read back for the final metrics (8 bytes per frame each).
  `recorder_bytes` is this term alone.
* `robots` — bodies, shapes and buffers per robot (4 KiB, measured: 4.2 KB per robot in
  the peak resident memory of a 100,000-robot run).
* `images` — the mask images of image shapes, by pixels (8 bytes of grey per pixel, four
  copies while contouring); `shapes.image` refuses a mask above MAX_IMAGE_PIXELS anyway.
* `shape fit` — a thin-plate-spline fit holds TPS_COPIES dense (m+3)² float64 matrices for
  m constraints (1 GiB at m = 6,000); m is known only once the outline is read, so the fit
  checks it against the limit in force (`limited`, `check_fit`) before allocating.
* `video` — one frame buffer per pixel of `render.size` (RGBA, a few copies) when a video
  is made.

A sweep holds one run per worker at a time, each local worker a process of its own
(PER_PROCESS), plus its expanded runs (their resolved YAML).

Disk: a streamed run writes at most `disk_bytes` (the raw bytes of every recorded array,
before compression, which takes positions to about 80 %, plus a block per chunk file);
`check_disk` refuses a run whose bound exceeds the free space where it writes.

The limit: MEMORY_LIMIT_ENV (`SWARM_PYMUNK_MEMORY_LIMIT`, e.g. `16G`, `500M`, `none`) or the
commands' `--memory-limit`, which wins; by default the smaller of 4 GiB and half of this
machine's physical memory for a run, and half the physical memory for a sweep or an atlas.
Videos are also capped at MAX_VIDEO_FRAMES frames.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field

from swarm_pymunk.errors import InputError
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.schema.shapes import ImageShape, UnionShape
from swarm_pymunk.shapes.fitlimit import (
    MEMORY_LIMIT_ENV,
    check_fit,
    limited,
    tps_fit_bytes,
)

__all__ = [
    "DEFAULT_LIMIT",
    "MAX_VIDEO_FRAMES",
    "MEMORY_LIMIT_ENV",
    "PER_PROCESS",
    "BudgetError",
    "Estimate",
    "check",
    "check_disk",
    "check_fit",
    "limited",
    "tps_fit_bytes",
    "check_video",
    "disk_bytes",
    "expansion_estimate",
    "format_bytes",
    "memory_limit",
    "parse_size",
    "recorder_bytes",
    "run_estimate",
    "sweep_estimate",
    "video_frames",
]

DEFAULT_LIMIT = 4 * 2**30
"""Default limit, bytes (4 GiB; half the physical memory where that is less)."""
PER_ROBOT = 4096
"""Bytes per robot besides the recorded trajectory (measured, see the module docstring)."""
PER_SERIES_FRAME = 8
"""Bytes per recorded frame of each per-frame series (float64)."""
N_SERIES = 24
"""Per-frame series the recorder keeps (an upper bound on `sim.SERIES`)."""
MAX_VIDEO_FRAMES = 100_000
"""Most frames of one video (55 minutes at 30 fps)."""
PER_PROCESS = 190 * 2**20
"""Bytes of one local worker process besides its run: Python, numpy, scipy, numba's compiled
kernels, pymunk (measured: peak RSS 187 MiB of a fresh process running fig4e for 5 s)."""
PER_RUN_SPEC = 8192
"""Bytes a sweep holds per expanded run (resolved YAML, overrides, row)."""


class BudgetError(InputError):
    """A run, sweep or video that would exceed the memory limit or a size cap."""


@dataclass(frozen=True, slots=True)
class Estimate:
    """Bytes a run (or sweep) will hold, by term; `advice` says what would shrink it."""

    terms: dict[str, int] = field(default_factory=dict)
    advice: str = ""

    @property
    def total(self) -> int:
        """All terms, bytes."""
        return sum(self.terms.values())

    def describe(self) -> str:
        """'recorder 1.2 GiB + robots 4 MiB', largest first."""
        parts = sorted(self.terms.items(), key=lambda kv: -kv[1])
        return " + ".join(f"{k} {format_bytes(v)}" for k, v in parts if v)


def format_bytes(n: float) -> str:
    """1536 -> '1.5 KiB'."""
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if abs(n) < 1024 or unit == "PiB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.3g} {unit}"
        n /= 1024
    return f"{n:.3g} PiB"  # pragma: no cover


def parse_size(text: str) -> int | None:
    """'16G', '500M', '2GiB', '123456' (bytes) -> bytes; 'none' / 'off' -> None (no limit).

    Raises:
        BudgetError: anything else.
    """
    t = text.strip().lower()
    if t in ("none", "off", "unlimited"):
        return None
    m = re.fullmatch(r"(\d+(?:\.\d*)?)\s*([kmgt]?)(i?b)?", t)
    if not m:
        raise BudgetError(f"memory limit: expected a size such as 16G, 500M or none, got {text!r}")
    value = float(m.group(1)) * 1024 ** "_kmgt".index(m.group(2) or "_")
    if not math.isfinite(value) or value < 1:
        raise BudgetError(f"memory limit: expected a positive size, got {text!r}")
    return int(value)


def _physical_memory() -> int | None:
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return None


def memory_limit(flag: str | None = None, *, machine: bool = False) -> int | None:
    """The limit in bytes (None: no limit): `flag`, else MEMORY_LIMIT_ENV, else the default.

    The default is the smaller of DEFAULT_LIMIT and half the physical memory for a run, and
    half the physical memory for a sweep or an atlas (`machine`), which uses the machine.
    """
    if flag is not None:
        return parse_size(flag)
    env = os.environ.get(MEMORY_LIMIT_ENV)
    if env:
        try:
            return parse_size(env)
        except BudgetError as exc:
            raise BudgetError(f"{MEMORY_LIMIT_ENV}: {exc}") from None
    physical = _physical_memory()
    if not physical:
        return DEFAULT_LIMIT
    return physical // 2 if machine else min(DEFAULT_LIMIT, physical // 2)


STREAM_CHUNKS = 4
"""Chunks of every array a streamed run holds at most: the one filling, the one written by
the writer's thread, one waiting for it, and the compressed copy of one."""
FILE_BLOCK = 4096
"""Bytes a chunk file may take beyond its content (the file system's block)."""


def n_frames(scenario: Scenario) -> int:
    """Frames the recorder allocates: one per record stride, plus the start."""
    return -(-scenario.n_steps // scenario.record_stride) + 1


def _frame_bytes(scenario: Scenario) -> int:
    """Bytes of one recorded frame, every array (series counted at N_SERIES)."""
    per_robot = 16 + 1  # positions float64 (x, y), alive bool
    per_robot += 8 if scenario.record.velocities else 0  # float32 (vx, vy)
    per_robot += 8 if scenario.record.forces else 0
    kind = scenario.robots.localisation.kind  # estimates float64 (x, y) + float32 heading, trace
    per_robot += {"odometry": 20, "beacons": 24}.get(kind, 0)
    per_frame = 8 + N_SERIES * PER_SERIES_FRAME  # times + series
    return scenario.robots.count * per_robot + per_frame


def chunk_frames(scenario: Scenario) -> int:
    """C, frames per chunk of a streamed run (`store.chunk_frames`)."""
    from swarm_pymunk.results.store import ArraySpec
    from swarm_pymunk.results.store import chunk_frames as frames_of

    return frames_of([ArraySpec("positions", "<f8", (scenario.robots.count, 2), ())])


def recorder_bytes(scenario: Scenario, *, streamed: bool = False) -> int:
    """The recorder's term: the whole trajectory in memory, or a streamed run's buffer."""
    if not streamed:
        return n_frames(scenario) * _frame_bytes(scenario)
    buffer = STREAM_CHUNKS * chunk_frames(scenario) * _frame_bytes(scenario)
    return buffer + n_frames(scenario) * 8 * (1 + N_SERIES)


def disk_bytes(scenario: Scenario) -> int:
    """At most the bytes a streamed run writes: its raw arrays plus a block per chunk file."""
    frames = n_frames(scenario)
    files = -(-frames // chunk_frames(scenario)) * 6  # times, positions, ..., series
    return frames * _frame_bytes(scenario) + files * FILE_BLOCK


METADATA_BYTES = 4 * 2**20
"""Bound on a result directory's files besides the trajectory and the video: manifest,
scenario.yaml, metrics.json, events.json, the store's ledger, final.png and metrics.png
(each figure a few hundred KiB at most)."""


def metadata_bytes(scenario: Scenario) -> int:
    """Bytes of a result directory's files besides the trajectory and the video.

    METADATA_BYTES, plus the input files copied in (mask images, font files).
    """
    from swarm_pymunk.results.inputs import directory_scenario

    copies = directory_scenario(scenario)[1]
    return METADATA_BYTES + sum(p.stat().st_size for p in copies.values())


def check_disk(scenario: Scenario, directory: os.PathLike[str] | str) -> int:
    """Raise BudgetError when the run's files exceed the free space at `directory`; the bound.

    The files: `disk_bytes` of trajectory and `metadata_bytes` of everything else.

    The nearest existing parent is asked (the directory may not exist yet); a file system
    that reports no size at all (/proc, some network mounts) is not judged.
    """
    import shutil
    from pathlib import Path

    need = disk_bytes(scenario) + metadata_bytes(scenario)
    where = Path(directory).absolute()
    while not where.exists() and where != where.parent:
        where = where.parent
    usage = shutil.disk_usage(where)
    free = usage.free
    if usage.total and need > free:
        raise BudgetError(
            f"the run would write up to {format_bytes(need)} to {directory} (trajectory before "
            f"compression, figures and metadata), more than the {format_bytes(free)} free "
            "there: record fewer frames "
            f"(record.every, now {scenario.record.every:g} s), "
            + ("drop velocities (record.velocities: false), " if scenario.record.velocities else "")
            + ("drop forces (record.forces: false), " if scenario.record.forces else "")
            + "shorten duration, or write to another disk (--out DIR)"
        )
    return need


def _image_specs(shapes: list[object]) -> list[ImageShape]:
    out: list[ImageShape] = []
    for spec in shapes:
        if isinstance(spec, ImageShape):
            out.append(spec)
        elif isinstance(spec, UnionShape):
            out += _image_specs(list(spec.shapes))
    return out


def run_estimate(scenario: Scenario, *, video: bool = False, streamed: bool = False) -> Estimate:
    """What one run holds, by term (see the module docstring); `streamed`: to disk."""
    from swarm_pymunk.shapes.image import MAX_IMAGE_PIXELS, image_pixels

    terms = {
        "recorder": recorder_bytes(scenario, streamed=streamed),
        "robots": scenario.robots.count * PER_ROBOT,
    }
    specs = [scenario.shape] + [e.shape for e in scenario.schedule]
    pixels = [image_pixels(spec.path) or 0 for spec in _image_specs(specs)]
    terms["images"] = sum(min(n, MAX_IMAGE_PIXELS) for n in pixels) * 8 * 4
    if video:  # a fitted frame (render.size null) is at most 1920 × 1080 px
        w, h = scenario.render.size or (1920, 1080)
        terms["video"] = w * h * 4 * 8
    advice = (
        f"record fewer frames (record.every, now {scenario.record.every:g} s), "
        + ("drop velocities (record.velocities: false), " if scenario.record.velocities else "")
        + ("drop forces (record.forces: false), " if scenario.record.forces else "")
        + "shorten duration or use fewer robots"
    )
    return Estimate(terms, advice)


def expansion_estimate(n_runs: int) -> Estimate:
    """What expanding a sweep of `n_runs` runs holds, before any run (checked first)."""
    return Estimate(
        {f"{n_runs:,} expanded runs": n_runs * PER_RUN_SPEC},
        "fewer runs (fewer values, sampled points or seeds)",
    )


def sweep_estimate(
    n_runs: int, per_run: Estimate, workers: int, *, processes: bool = True
) -> Estimate:
    """A sweep: `workers` runs at a time plus its `n_runs` expanded runs.

    `processes`: the workers are processes on this machine (a local pool or LocalCluster),
    each holding PER_PROCESS besides its run.
    """
    terms = {f"{k} × {workers} workers": v * workers for k, v in per_run.terms.items()}
    if processes:
        terms[f"{workers} worker processes"] = workers * PER_PROCESS
    terms[f"{n_runs:,} expanded runs"] = n_runs * PER_RUN_SPEC
    advice = f"fewer parallel runs (--workers), fewer runs, or per run: {per_run.advice}"
    return Estimate(terms, advice)


def check(estimate: Estimate, limit: int | None, what: str = "the run") -> None:
    """Raise BudgetError when `estimate` exceeds `limit` bytes (None: no limit)."""
    if limit is None or estimate.total <= limit:
        return
    raise BudgetError(
        f"{what} would hold about {format_bytes(estimate.total)} in memory "
        f"({estimate.describe()}), above the limit of {format_bytes(limit)}: "
        f"{estimate.advice}; or raise the limit with --memory-limit SIZE or "
        f"{MEMORY_LIMIT_ENV}=SIZE (e.g. 32G, or none)"
    )


def video_frames(duration: float, fps: float, speed: float) -> float:
    """Frames of a video of `duration` simulated seconds at `fps`, `speed` sim-s per video-s."""
    return duration * fps / speed + 1


def check_video(duration: float, fps: float, speed: float) -> None:
    """Raise BudgetError for a video of more than MAX_VIDEO_FRAMES frames (or a bad rate)."""
    if not (math.isfinite(fps) and 0 < fps <= 240):
        raise BudgetError(f"fps: expected a number in (0, 240], got {fps:g}")
    frames = video_frames(duration, fps, speed)
    if frames > MAX_VIDEO_FRAMES:
        raise BudgetError(
            f"the video would have {frames:.3g} frames ({duration:g} s × {fps:g} fps / "
            f"render.speed {speed:g}), at most {MAX_VIDEO_FRAMES:,}: raise render.speed, "
            "lower render.fps, or write no video (--video none)"
        )
