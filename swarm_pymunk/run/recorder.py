"""Recorded frames: a small sink interface (append a frame, finish) and its two forms.

* `MemoryRecorder` keeps every frame in arrays allocated up front (short runs, the Python
  API without an output directory, the regression plugin);
* `StreamRecorder` keeps one chunk of frames (`ChunkWriter.frames_per_chunk`) and hands
  each full chunk to a writer (`store.StoreWriter`: a Zarr store on disk), so that its
  memory is bounded by that buffer, not by the run's length.

What a frame records is the table TRACKS: one `Track` per recorded array, saying how a frame
fills its row. A new per-frame array is one line there (and a field of `Result`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from swarm_pymunk.results.metrics import SERIES
from swarm_pymunk.results.result import Result
from swarm_pymunk.robots.localisation import Belief, localisation_tracks
from swarm_pymunk.schema.scenario import Scenario


@dataclass(frozen=True, slots=True)
class Frame:
    """One recorded instant.

    Attributes:
        t: time, s.
        q: (N, 2) positions, m; v: (N, 2) velocities, m/s; alive: (N,) bool.
        force: (N, 2) actuator force applied after this instant, N.
        theta: (N,) body headings, rad.
        series: this frame's value of each SERIES name.
        belief: the robots' estimates of their own poses (`robots.localisation`), or None.
    """

    t: float
    q: np.ndarray
    v: np.ndarray
    alive: np.ndarray
    force: np.ndarray
    theta: np.ndarray
    series: dict[str, float]
    belief: Belief | None = None


def _live(x: np.ndarray, alive: np.ndarray) -> np.ndarray:
    """The rows of x (N, ...) of removed robots set to NaN (float64)."""
    return np.where(alive.reshape(-1, *([1] * (x.ndim - 1))), x, np.nan)


def _heading(frame: Frame) -> np.ndarray:
    """Headings wrapped to [−π, π), NaN for removed robots."""
    return _live(np.remainder(frame.theta + np.pi, 2 * np.pi) - np.pi, frame.alive)


def _series_row(frame: Frame) -> np.ndarray:
    return np.array([frame.series.get(k, np.nan) for k in SERIES], dtype=np.float64)


def _believed(frame: Frame, name: str) -> np.ndarray:
    """The frame's belief `name` (q, theta, trace), NaN for removed robots (NaN: none)."""
    got = getattr(frame.belief, name, None) if frame.belief is not None else None
    if got is None:
        return np.full(len(frame.alive), np.nan)
    return _live(got, frame.alive)


@dataclass(frozen=True, slots=True)
class Track:
    """One recorded per-frame array.

    Attributes:
        name: its name (a `Result` field, the store's array).
        dtype: numpy dtype string of the stored values.
        row: shape of one frame given N (e.g. (N, 2)).
        dims: names of the row's axes (xarray dimensions in the store).
        take: the frame's row (any float dtype; cast to `dtype` when kept).
    """

    name: str
    dtype: str
    row: Callable[[int], tuple[int, ...]]
    dims: tuple[str, ...]
    take: Callable[[Frame], Any]


TRACKS = (
    Track("times", "<f8", lambda n: (), (), lambda f: f.t),
    Track("positions", "<f8", lambda n: (n, 2), ("robot", "xy"), lambda f: _live(f.q, f.alive)),
    Track("velocities", "<f4", lambda n: (n, 2), ("robot", "xy"), lambda f: _live(f.v, f.alive)),
    Track("forces", "<f4", lambda n: (n, 2), ("robot", "xy"), lambda f: f.force),
    Track("alive", "|b1", lambda n: (n,), ("robot",), lambda f: f.alive),
    Track("headings", "<f4", lambda n: (n,), ("robot",), _heading),
    Track("series", "<f8", lambda n: (len(SERIES),), ("series",), _series_row),
    Track("estimates", "<f8", lambda n: (n, 2), ("robot", "xy"), lambda f: _believed(f, "q")),
    Track("estimate_headings", "<f4", lambda n: (n,), ("robot",), lambda f: _believed(f, "theta")),
    Track("covariance_traces", "<f4", lambda n: (n,), ("robot",), lambda f: _believed(f, "trace")),
)
"""Every array a frame can record, in store order (`tracks` picks the recorded ones)."""
OPTIONAL = {
    "velocities": "velocities",
    "forces": "forces",
    "estimates": "estimates",
    "estimate_headings": "estimates",
    "covariance_traces": "covariance",
}
"""Tracks recorded only when their `record.<flag>` (or the localisation's kind) is on."""


def tracks(
    *, velocities: bool, forces: bool, estimates: bool = False, covariance: bool = False
) -> list[Track]:
    """The tracks a run records (`record.velocities`, `record.forces`, `localisation_tracks`)."""
    on = {"velocities": velocities, "forces": forces}
    on.update(estimates=estimates, covariance=covariance)
    return [t for t in TRACKS if on.get(OPTIONAL.get(t.name, ""), True)]


def scenario_tracks(scenario: Scenario) -> list[Track]:
    """The tracks of a scenario's run."""
    estimates, covariance = localisation_tracks(scenario)
    return tracks(
        velocities=scenario.record.velocities,
        forces=scenario.record.forces,
        estimates=estimates,
        covariance=covariance,
    )


@dataclass(frozen=True, slots=True)
class Recording:
    """The frames recorded, as arrays (numpy, or read lazily from a store).

    Attributes:
        times: (T,) float64, s.
        arrays: per-frame arrays by track name ((T, N, 2) positions, ...), without times
            and series.
        series: name -> (T,) float64 per-frame metric.
        n_robots: N.
    """

    times: np.ndarray
    arrays: Mapping[str, Any]
    series: Mapping[str, np.ndarray]
    n_robots: int

    def get(self, name: str) -> Any:
        """The array `name`, or an empty (0, N, 2) float32 array when it was not recorded."""
        got = self.arrays.get(name)
        return got if got is not None else np.zeros((0, self.n_robots, 2), dtype=np.float32)

    @property
    def positions(self) -> Any:
        """(T, N, 2) float64 positions, m."""
        return self.arrays["positions"]

    @property
    def alive(self) -> Any:
        """(T, N) bool."""
        return self.arrays["alive"]


class FrameSink(Protocol):
    """Where the loop puts its frames."""

    @property
    def last_time(self) -> float | None:
        """Time of the last frame kept, s, or None."""
        ...

    def append(self, frame: Frame) -> None:
        """Keep one frame."""
        ...

    def finish(self) -> Recording:
        """The frames kept so far, as arrays."""
        ...


def _split(arrays: dict[str, Any], n_robots: int) -> Recording:
    """A Recording from all tracks' (T, ...) arrays (times and series split off)."""
    table = arrays.pop("series")
    series = {k: np.ascontiguousarray(table[:, j]) for j, k in enumerate(SERIES)}
    return Recording(arrays.pop("times"), arrays, series, n_robots)


class MemoryRecorder:
    """Frames in arrays allocated up front (see TRACKS for dtypes).

    Args:
        n_frames: most frames the run can record.
        n_robots: N.
        velocities, forces: keep those per frame (`record.velocities`, `record.forces`).
        estimates, covariance: keep the robots' estimates and their covariance traces
            (`localisation_tracks`).
    """

    def __init__(
        self,
        n_frames: int,
        n_robots: int,
        *,
        velocities: bool,
        forces: bool,
        estimates: bool = False,
        covariance: bool = False,
    ):
        self.n_robots = n_robots
        self.tracks = tracks(
            velocities=velocities, forces=forces, estimates=estimates, covariance=covariance
        )
        self.buffers = {t.name: _empty(t, n_frames, n_robots) for t in self.tracks}
        self.count = 0

    @property
    def last_time(self) -> float | None:
        """Time of the last frame kept, s, or None."""
        return float(self.buffers["times"][self.count - 1]) if self.count else None

    def append(self, frame: Frame) -> None:
        """Keep a frame (removed robots stay NaN); frames beyond the capacity are dropped."""
        f = self.count
        if f >= len(self.buffers["times"]):
            return
        for t in self.tracks:
            self.buffers[t.name][f] = t.take(frame)
        self.count += 1

    def finish(self) -> Recording:
        """Views of the buffers up to the last frame (no second copy of a long run)."""
        return _split({k: v[: self.count] for k, v in self.buffers.items()}, self.n_robots)


def _empty(track: Track, frames: int, n_robots: int) -> np.ndarray:
    dtype = np.dtype(track.dtype)
    fill = np.nan if dtype.kind == "f" else 0
    return np.full((frames, *track.row(n_robots)), fill, dtype=dtype)


class ChunkWriter(Protocol):
    """Where a StreamRecorder sends full chunks (`store.StoreWriter`)."""

    frames_per_chunk: int
    root: Any  # where the store is (a Path)

    def submit(self, chunk: int, blocks: dict[str, np.ndarray], count: int) -> None:
        """Write chunk `chunk` of every array ((C, *row) blocks; `count` frames used)."""

    def close(self, frames: int) -> None:
        """Finish the store at `frames` frames."""

    def open(self) -> tuple[dict[str, Any], Mapping[str, np.ndarray]]:
        """Every track's (T, ...) array but the series, read lazily; the series by name."""
        ...

    def abandon(self) -> None:
        """Stop writing (a run that ends without `close`), keeping what was written."""


class StreamRecorder:
    """Frames streamed to a ChunkWriter, one chunk of C frames held at a time.

    Memory: the chunk being filled plus, with a threaded writer, the one being written and
    one waiting (three chunks of every track; see `budget.recorder_bytes`).

    Args:
        writer: where full chunks go.
        tracks: what each frame records.
        n_frames: most frames the run can record (later ones are dropped).
        n_robots: N.
    """

    def __init__(self, writer: ChunkWriter, tracks: list[Track], n_frames: int, n_robots: int):
        self.writer, self.tracks = writer, tracks
        self.n_frames, self.n_robots = n_frames, n_robots
        self.size = writer.frames_per_chunk
        self.count = 0
        self._last: float | None = None
        self._fresh()

    def _fresh(self) -> None:
        self.buffers = {t.name: _empty(t, self.size, self.n_robots) for t in self.tracks}

    @property
    def last_time(self) -> float | None:
        """Time of the last frame kept, s, or None."""
        return self._last

    def append(self, frame: Frame) -> None:
        """Keep a frame; a full chunk goes to the writer."""
        if self.count >= self.n_frames:
            return
        i = self.count % self.size
        for t in self.tracks:
            self.buffers[t.name][i] = t.take(frame)
        self.count += 1
        self._last = float(frame.t)
        if i == self.size - 1:
            self._submit(self.size)

    def _submit(self, used: int) -> None:
        self.writer.submit((self.count - 1) // self.size, self.buffers, used)
        self._fresh()  # the writer may still be reading the old buffers

    def finish(self) -> Recording:
        """Write the last, partial chunk, finish the store; its arrays, read lazily."""
        used = self.count % self.size
        if used:
            self._submit(used)
        self.writer.close(self.count)
        arrays, series = self.writer.open()
        times = np.asarray(arrays.pop("times"))
        return Recording(times, arrays, series, self.n_robots)


def build_result(
    scenario: Scenario,
    recording: Recording,
    *,
    edges: np.ndarray,
    radii: np.ndarray,
    masses: np.ndarray,
    metrics: dict[str, Any],
    status: str,
    reason: str,
    events: list[dict[str, Any]],
    manifest: dict[str, Any],
    store: Any = None,
) -> Result:
    """The Result of a run from its recording and what the run knew besides."""
    return Result(
        scenario=scenario,
        times=recording.times,
        positions=recording.positions,
        velocities=recording.get("velocities"),
        forces=recording.get("forces"),
        alive=recording.alive,
        headings=recording.arrays.get("headings"),
        estimates=recording.arrays.get("estimates"),
        estimate_headings=recording.arrays.get("estimate_headings"),
        covariance_traces=recording.arrays.get("covariance_traces"),
        edges=edges,
        series=recording.series,
        metrics=metrics,
        status=status,
        reason=reason,
        events=events,
        manifest=manifest,
        radii=radii,
        masses=masses,
        store=store,
    )
