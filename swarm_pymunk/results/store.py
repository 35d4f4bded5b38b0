"""The trajectory on disk: a Zarr (format 2) store written chunk by chunk as the run goes.

    trajectory.zarr/
        .zgroup, .zattrs          the group; .zattrs names the format and the series
        times/      (T,)          float64, s          chunks of C frames
        positions/  (T, N, 2)     float64, m          chunks (C, N, 2)
        velocities/ (T, N, 2)     float32, m/s        (when recorded)
        forces/     (T, N, 2)     float32, N          (when recorded)
        alive/      (T, N)        bool
        series/     (T, S)        float64             one column per per-frame metric
        edges/ radii/ masses/     static arrays, one chunk each
    trajectory.chunks.jsonl       beside it, the ledger: one line per chunk group written

Each array is a plain Zarr v2 array (Blosc lz4 with byte shuffle, C order, `.` separated
chunk keys, `_ARRAY_DIMENSIONS` for xarray), so `zarr.open`, `xarray.open_zarr`, Julia's
Zarr.jl, R's Rarr and MATLAB's `zarrread` read it as it is.

Durability: every file is written under a temporary name, fsynced and renamed; a chunk is
written once, when its C frames are complete (the last one at the end of the run). After
each group of chunks (the same C frames of every array) one line is appended to the
ledger and fsynced, naming each chunk file with its size and sha256. A run killed at any
instant (SIGKILL, a crash, power loss) leaves every chunk its ledger names intact: a
reader trusts the ledger's lines and nothing else, so a chunk being written when the run
died (or a ledger line cut short) is simply not there. The writer holds an exclusive
`flock` on the ledger while it runs, so a reader can tell a live run from a dead one.
A finished store's ledger ends with an `end` line (the frame count); `.zarray` shapes then
say that count (before, they say the most frames the run could record, the unwritten tail
reading as the fill value).
"""

from __future__ import annotations

import fcntl
import json
import os
import queue
import shutil
import threading
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.results.storeformat import (
    COMPRESSOR,
    LEDGER,
    STORE,
    chunk_key,
    codec,
    digest,
    ledger_of,
)

__all__ = [
    "CHUNK_BYTES",
    "COMPRESSOR",
    "LEDGER",
    "ledger_of",
    "STORE",
    "ArraySpec",
    "StoreWriter",
    "chunk_frames",
    "is_store",
]

FORMAT = 1
"""Version of this layout (the `.zattrs` key `swarm_pymunk.format`)."""
CHUNK_BYTES = 4 * 2**20
"""Target size of one chunk of the widest per-frame array (positions), bytes."""
MAX_CHUNK_FRAMES = 1024
"""Most frames in one chunk (small swarms): a killed run loses at most this many frames."""


@dataclass(frozen=True, slots=True)
class ArraySpec:
    """One recorded per-frame array: its name, element type and the shape of one frame.

    Attributes:
        name: the array's name in the store and on `Result`.
        dtype: numpy dtype string, little-endian ('<f8', '<f4', '|b1').
        row: shape of one frame, e.g. (N, 2); () for a scalar per frame.
        dims: xarray dimension names of the row's axes (the frame axis is 'frame').
    """

    name: str
    dtype: str
    row: tuple[int, ...]
    dims: tuple[str, ...]

    @property
    def row_bytes(self) -> int:
        """Bytes of one frame."""
        return int(np.prod(self.row, dtype=np.int64)) * np.dtype(self.dtype).itemsize

    @property
    def fill(self) -> Any:
        """Value of frames not (yet) written: NaN for floats, False / 0 otherwise."""
        kind = np.dtype(self.dtype).kind
        return np.nan if kind == "f" else (False if kind == "b" else 0)


def chunk_frames(specs: Iterable[ArraySpec]) -> int:
    """Frames per chunk C: about CHUNK_BYTES of the widest array, 1 to MAX_CHUNK_FRAMES."""
    widest = max((s.row_bytes for s in specs), default=1)
    return int(min(MAX_CHUNK_FRAMES, max(1, CHUNK_BYTES // max(widest, 1))))


def zarray(shape: tuple[int, ...], chunks: tuple[int, ...], dtype: str, fill: Any) -> dict:
    """The `.zarray` document of a Zarr v2 array."""
    fill_value: Any = "NaN" if isinstance(fill, float) and np.isnan(fill) else fill
    return {
        "zarr_format": 2,
        "shape": list(shape),
        "chunks": [max(1, c) for c in chunks],
        "dtype": dtype,
        "compressor": dict(COMPRESSOR),
        "fill_value": fill_value,
        "order": "C",
        "filters": None,
        "dimension_separator": ".",
    }


def put(path: Path, data: bytes) -> list[Any]:
    """Write `data` to `path` durably (temporary name, fsync, rename); [size, sha256]."""
    tmp = path.with_name(f".{path.name}.partial")
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    return [len(data), digest(data)]


def _json_bytes(obj: Any) -> bytes:
    return (json.dumps(obj, indent=2, sort_keys=True) + "\n").encode()


def is_store(path: Path) -> bool:
    """True for a directory that holds a swarm_pymunk trajectory store (its ledger)."""
    return path.is_dir() and ledger_of(path).is_file()


def remove_store(path: Path) -> None:
    """Remove the store at `path` and its ledger (only a store: a directory with .zgroup)."""
    if path.is_symlink() or path.is_file():
        path.unlink()
    elif is_store(path) or (path.is_dir() and (path / ".zgroup").is_file()):
        shutil.rmtree(path)
    ledger_of(path).unlink(missing_ok=True)


class StoreWriter:  # long: one durable writer (layout, chunk groups, its thread, the end)
    """Creates a store and appends chunk groups to it; `close` finishes it.

    Args:
        root: the store directory (`<result dir>/trajectory.zarr`); an earlier store
            there is removed first.
        specs: the per-frame arrays.
        max_frames: the most frames the run can record (the arrays' shape until `close`).
        static: arrays written whole now (edges, radii, masses).
        series: names of the columns of the `series` array, if any.
        bound_to: what the store belongs to (the sha256 of the run's scenario.yaml),
            kept in the ledger's first line so that a store is never read with another
            run's scenario.
        threaded: encode and write chunk groups in a background thread (the loop goes on).
    """

    def __init__(
        self,
        root: Path,
        specs: list[ArraySpec],
        max_frames: int,
        *,
        static: dict[str, np.ndarray],
        series: list[str],
        bound_to: str,
        threaded: bool = True,
    ):
        self.root, self.specs, self.max_frames = root, specs, max_frames
        self.frames_per_chunk = chunk_frames(specs)
        self.codec = codec()
        remove_store(root)
        root.mkdir(parents=True)
        self._ledger = open(ledger_of(root), "ab")  # held open: the run's lock
        fcntl.flock(self._ledger.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        meta = self._layout(static, series)
        self._line(
            {
                "store": "swarm_pymunk",
                "format": FORMAT,
                "frames_per_chunk": self.frames_per_chunk,
                "max_frames": max_frames,
                "bound_to": bound_to,
                "arrays": {s.name: {"dtype": s.dtype, "row": list(s.row)} for s in specs},
                "meta": meta,
            }
        )
        self._queue: queue.Queue[Any] | None = None
        self._error: BaseException | None = None
        if threaded:
            self._queue = queue.Queue(maxsize=1)
            self._thread = threading.Thread(target=self._work, name="store-writer", daemon=True)
            self._thread.start()

    def _layout(self, static: dict[str, np.ndarray], series: list[str]) -> dict[str, Any]:
        """Write the group's and arrays' metadata and the static arrays; their records."""
        files: dict[str, Any] = {}
        attrs = {"swarm_pymunk": {"format": FORMAT, "series": series}}
        files[".zgroup"] = put(self.root / ".zgroup", _json_bytes({"zarr_format": 2}))
        files[".zattrs"] = put(self.root / ".zattrs", _json_bytes(attrs))
        for s in self.specs:  # not in the header: rewritten by `close` (listed in its line)
            self._array_meta(s, self.max_frames)
        for name, value in static.items():
            a = np.ascontiguousarray(value)
            dtype = a.dtype.newbyteorder("<").str if a.dtype.kind in "iuf" else a.dtype.str
            spec = ArraySpec(name, dtype, a.shape, tuple(f"{name}_{i}" for i in range(a.ndim)))
            (self.root / name).mkdir()
            doc = zarray(a.shape, a.shape, dtype, spec.fill)
            files[f"{name}/.zarray"] = put(self.root / name / ".zarray", _json_bytes(doc))
            dims = {"_ARRAY_DIMENSIONS": list(spec.dims)}
            files[f"{name}/.zattrs"] = put(self.root / name / ".zattrs", _json_bytes(dims))
            if a.size:
                key = f"{name}/{chunk_key(0, a.ndim)}"
                files[key] = put(self.root / key, self.codec.encode(a.astype(dtype)))
        return files

    def _array_meta(self, s: ArraySpec, frames: int) -> dict[str, Any]:
        """Write `.zarray` and `.zattrs` of a per-frame array holding `frames` frames."""
        d = self.root / s.name
        d.mkdir(exist_ok=True)
        doc = zarray((frames, *s.row), (self.frames_per_chunk, *s.row), s.dtype, s.fill)
        dims = {"_ARRAY_DIMENSIONS": ["frame", *s.dims]}
        return {
            f"{s.name}/.zarray": put(d / ".zarray", _json_bytes(doc)),
            f"{s.name}/.zattrs": put(d / ".zattrs", _json_bytes(dims)),
        }

    def _line(self, record: dict[str, Any]) -> None:
        """Append one ledger line and make it durable."""
        self._ledger.write(json.dumps(record, sort_keys=True).encode() + b"\n")
        self._ledger.flush()
        os.fsync(self._ledger.fileno())

    def submit(self, chunk: int, blocks: dict[str, np.ndarray], count: int) -> None:
        """Hand over chunk `chunk`: (C, *row) blocks, of which the first `count` frames count.

        The blocks must not be changed afterwards (the thread may still be writing them).
        """
        self._raise()
        if self._queue is None:
            self._write(chunk, blocks, count)
        else:
            self._queue.put((chunk, blocks, count))

    def _work(self) -> None:
        assert self._queue is not None
        while (item := self._queue.get()) is not None:
            try:
                if self._error is None:
                    self._write(*item)
            except BaseException as exc:  # re-raised in the loop's thread by `_raise`
                self._error = exc
            finally:
                self._queue.task_done()
        self._queue.task_done()

    def _raise(self) -> None:
        if self._error is not None:
            error, self._error = self._error, None
            raise error

    def _write(self, chunk: int, blocks: dict[str, np.ndarray], count: int) -> None:
        """Encode and write one chunk of every array, then its ledger line."""
        files = {}
        for s in self.specs:
            key = f"{s.name}/{chunk_key(chunk, 1 + len(s.row))}"
            block = np.ascontiguousarray(blocks[s.name], dtype=s.dtype)
            files[key] = put(self.root / key, self.codec.encode(block))
        for s in self.specs:
            _fsync_dir(self.root / s.name)
        k0 = chunk * self.frames_per_chunk
        self._line({"chunk": chunk, "frames": [k0, k0 + count], "files": files})

    def drain(self) -> None:
        """Wait until every submitted chunk is written (re-raising a writer error)."""
        if self._queue is not None:
            self._queue.join()
        self._raise()

    def close(self, frames: int) -> None:
        """Finish the store: shapes of `frames` frames, an `end` ledger line, the lock freed."""
        try:
            self.drain()
            meta = {}
            for s in self.specs:
                meta.update(self._array_meta(s, frames))
            _fsync_dir(self.root)
            self._line({"end": frames, "meta": meta})
        finally:
            self.abandon()

    def open(self) -> tuple[dict[str, Any], Any]:
        """The finished store's per-frame arrays (lazy) but the series; the series by name."""
        from swarm_pymunk.results.storeread import StoreReader

        reader = StoreReader(self.root)
        arrays = {s.name: reader.frames_of(s.name) for s in self.specs if s.name != "series"}
        return arrays, reader.series()

    def abandon(self) -> None:
        """Stop the thread and free the lock, leaving what was written (a failed save)."""
        if self._queue is not None:
            self._queue.put(None)
            self._thread.join()
            self._queue = None
        if not self._ledger.closed:
            self._ledger.close()


def _fsync_dir(directory: Path) -> None:
    fd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
