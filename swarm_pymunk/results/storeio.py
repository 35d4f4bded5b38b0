"""Between a Result and its trajectory store: write one, vouch for one, load one.

* `write_store(root, result)` writes a Result's arrays (numpy or lazy) chunk by chunk;
* `store_record(root)` is what the manifest says of a finished store (its ledger's size and
  sha256, its frame count): the ledger names every chunk's sha256, so the manifest vouches
  for every byte without hashing gigabytes at the end;
* `load_stored` and `load_killed` build a lazy Result from a saved directory, or from one
  whose run was killed before it saved (SIGKILL, a crash: manifest still 'running').
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, Protocol, TypeVar

import numpy as np

from swarm_pymunk.errors import ResultDirError
from swarm_pymunk.results import resultdir
from swarm_pymunk.results.store import (
    LEDGER,
    STORE,
    ArraySpec,
    StoreWriter,
    chunk_frames,
    ledger_of,
)
from swarm_pymunk.results.storeread import StoreReader

__all__ = [
    "FRAME_ARRAYS",
    "Recorded",
    "load_killed",
    "load_stored",
    "open_writer",
    "store_records",
    "write_store",
]

_AGAIN = "run the scenario again (swarm-pymunk run ... --out DIR)"
_DIMS = {1: ("robot",), 2: ("robot", "xy")}

BELIEF_ARRAYS = ("estimates", "estimate_headings", "covariance_traces")
"""Per-frame arrays of the robots' own pose estimates (recorded when they localise)."""
FRAME_ARRAYS = ("positions", "velocities", "forces", "alive", "headings", *BELIEF_ARRAYS)
"""Per-frame (T, N, ...) fields of Result, saved as arrays of the store (empty ones are not)."""

R = TypeVar("R")


class Recorded(Protocol):
    """What the store writes of a Result (`results.result.Result` is one).

    A protocol, and Results are built through the class the caller gives, so that `result`
    imports this module and not the reverse. Besides these, the per-frame arrays named in
    FRAME_ARRAYS are read as attributes.
    """

    times: np.ndarray
    series: Mapping[str, np.ndarray]
    edges: np.ndarray
    radii: np.ndarray | None
    masses: np.ndarray | None


def open_writer(
    root: Path,
    tracks: list[Any],
    n_robots: int,
    max_frames: int,
    *,
    static: dict[str, np.ndarray],
    bound_to: str,
) -> StoreWriter:
    """A threaded StoreWriter for a run recording `tracks` (`recorder.Track`s)."""
    from swarm_pymunk.results.metrics import SERIES

    specs = [ArraySpec(t.name, t.dtype, t.row(n_robots), t.dims) for t in tracks]
    return StoreWriter(
        root, specs, max_frames, static=static, series=list(SERIES), bound_to=bound_to
    )


def _specs(result: Recorded) -> tuple[list[ArraySpec], dict[str, Any], list[str]]:
    """The store layout of a Result's arrays: specs, the arrays by name, series names."""
    t = len(result.times)
    arrays: dict[str, Any] = {"times": np.asarray(result.times, dtype=np.float64)}
    specs = [ArraySpec("times", "<f8", (), ())]
    for name in FRAME_ARRAYS:
        a = getattr(result, name, None)
        if a is None or len(a) != t or (t == 0 and name in ("velocities", "forces")):
            continue
        dtype = np.dtype(a.dtype)
        dtype_str = "|b1" if dtype.kind == "b" else dtype.newbyteorder("<").str
        row = tuple(int(x) for x in a.shape[1:])
        specs.append(ArraySpec(name, dtype_str, row, _DIMS.get(len(row), ("robot", "component"))))
        arrays[name] = a
    names = list(result.series)
    if names:
        specs.append(ArraySpec("series", "<f8", (len(names),), ("series",)))
        arrays["series"] = _SeriesTable(result.series, names, t)
    return specs, arrays, names


class _SeriesTable:
    """The series mapping seen as a (T, S) array, sliced by frames."""

    def __init__(self, series: Any, names: list[str], frames: int):
        self.columns = [series[k] for k in names]
        self.frames = frames

    def __len__(self) -> int:
        return self.frames

    def __getitem__(self, key: slice) -> np.ndarray:
        return np.stack([np.asarray(c[key], dtype=np.float64) for c in self.columns], axis=1)


def write_store(root: Path, result: Recorded, *, bound_to: str) -> None:
    """Write a Result's trajectory as a finished store at `root` (an earlier one replaced)."""
    specs, arrays, names = _specs(result)
    static = {k: getattr(result, k) for k in ("edges", "radii", "masses")}
    static = {k: np.asarray(v) for k, v in static.items() if v is not None}
    writer = StoreWriter(
        root,
        specs,
        len(result.times),
        static=static,
        series=names,
        bound_to=bound_to,
        threaded=False,
    )
    try:
        size = chunk_frames(specs)
        frames = len(result.times)
        for c, k0 in enumerate(range(0, frames, size)):
            k1 = min(frames, k0 + size)
            writer.submit(
                c, {s.name: _padded(arrays[s.name], k0, k1, size, s) for s in specs}, k1 - k0
            )
        writer.close(frames)
    finally:
        writer.abandon()


def _padded(a: Any, k0: int, k1: int, size: int, spec: ArraySpec) -> np.ndarray:
    """Frames k0..k1 of `a` as a (size, *row) block, the tail filled."""
    block = np.full((size, *spec.row), spec.fill, dtype=spec.dtype)
    block[: k1 - k0] = np.asarray(a[k0:k1])
    return block


def store_records(root: Path) -> dict[str, Any]:
    """The manifest's entries for a finished store: its ledger's record; kind, frames, bytes.

    The ledger names every chunk with its sha256, so its record vouches for the chunks.
    """
    reader = StoreReader(root)
    if not reader.complete:
        raise ResultDirError(root, f"the store was not finished: {_AGAIN}")
    return {
        LEDGER: resultdir.file_record(ledger_of(root)),
        STORE: {
            "kind": "zarr",
            "frames": reader.frames,
            "size": sum(int(size) for size, _ in reader.files.values()),
        },
    }


def _reader(src: Path, manifest: dict[str, Any]) -> StoreReader:
    """The finished store of a saved directory, checked against its manifest entry.

    The ledger itself is checked already, as one of the manifest's files.
    """
    root = src / STORE
    entry = manifest["files"].get(STORE)
    if not isinstance(entry, dict) or not root.is_dir():
        raise ResultDirError(root, f"missing (listed in {resultdir.MANIFEST}): {_AGAIN}")
    reader = StoreReader(root)
    if not reader.complete or reader.frames != entry.get("frames"):
        raise ResultDirError(root, f"does not match {resultdir.MANIFEST} (frames): {_AGAIN}")
    scenario = manifest["files"].get("scenario.yaml", {})
    if reader.header.get("bound_to") != scenario.get("sha256"):
        raise ResultDirError(root, f"belongs to another run than scenario.yaml: {_AGAIN}")
    return reader


def _build(
    cls: Callable[..., R], src: Path, reader: StoreReader, manifest: dict[str, Any], **extra: Any
) -> R:
    """A lazy Result (made by `cls`) over a store's arrays."""
    n = int(reader.arrays["alive"]["row"][0]) if "alive" in reader.arrays else 0
    empty = np.zeros((0, n, 2), dtype=np.float32)
    get = {name: reader.frames_of(name) for name in reader.arrays}
    return cls(
        scenario=resultdir.read_scenario(src),
        times=np.asarray(get.pop("times")),
        positions=get["positions"],
        velocities=get.get("velocities", empty),
        forces=get.get("forces", empty),
        alive=get["alive"],
        edges=_static(reader, "edges", np.zeros((0, 2), dtype=np.int64)),
        series=reader.series(),
        manifest=manifest,
        radii=reader.static("radii"),
        masses=reader.static("masses"),
        headings=get.get("headings"),
        **{name: get[name] for name in BELIEF_ARRAYS if name in get},
        store=reader.root,
        **extra,
    )


def _static(reader: StoreReader, name: str, default: np.ndarray) -> np.ndarray:
    got = reader.static(name)
    return default if got is None else got


def load_stored(cls: Callable[..., R], src: Path, manifest: dict[str, Any]) -> R:
    """A saved directory's Result, made by `cls` (the other data files already verified)."""
    reader = _reader(src, manifest)
    return _build(
        cls,
        src,
        reader,
        manifest,
        metrics=resultdir.read_json(src / "metrics.json", dict),
        status=str(manifest.get("status", "completed")),
        reason=str(manifest.get("reason", "")),
        events=resultdir.read_json(src / "events.json", list),
    )


def load_killed(cls: Callable[..., R], src: Path, manifest: dict[str, Any]) -> R:
    """The frames a run killed before it saved kept (status 'interrupted'), or a refusal."""
    again = _AGAIN
    root = src / STORE
    if not (ledger_of(root)).is_file():
        raise ResultDirError(src, f"the run did not finish (status 'running'): {again}")
    reader = StoreReader(root)
    if reader.writer_alive():
        raise ResultDirError(
            src, "the run is still running (its store is locked by it): wait for it to end"
        )
    files = manifest.get("files")
    resultdir.check_files(src, files if isinstance(files, dict) else {}, ("scenario.yaml",))
    if reader.header.get("bound_to") != files["scenario.yaml"].get("sha256"):
        raise ResultDirError(root, f"belongs to another run than scenario.yaml: {again}")
    if reader.frames == 0:
        raise ResultDirError(
            src, f"the run stopped before it saved and before its first chunk: {again}"
        )
    times = np.asarray(reader.frames_of("times"))
    reason = (
        f"killed: the run stopped without saving; kept {reader.frames} frames "
        f"(t = {times[0]:g} to {times[-1]:g} s) of its store"
    )
    return _build(cls, src, reader, manifest, status="interrupted", reason=reason)
