"""Reading a trajectory store (`store.py`) lazily: arrays that read the chunks they are asked.

    reader = StoreReader(path)                  # parses the ledger, stats the chunk files
    positions = reader.frames("positions")      # FrameArray (T, N, 2): nothing read yet
    positions[k]                                # reads (and verifies) one chunk
    for k0, block in positions.blocks(): ...    # the whole run, one chunk at a time

Every chunk is checked against the sha256 its ledger line names when it is read, so a
damaged chunk, or one copied from another run, is refused (ResultDirError) rather than
used. Only the ledger is trusted: a store whose run was killed reads as the frames of its
complete ledger lines.
"""

from __future__ import annotations

import fcntl
import json
import os
from collections import OrderedDict
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.errors import ResultDirError
from swarm_pymunk.input.files import InputFileError, read_regular
from swarm_pymunk.results.storeformat import LEDGER, chunk_key, codec, digest, ledger_of

__all__ = [
    "FrameArray",
    "RobotSubset",
    "SeriesColumns",
    "StoreReader",
    "frame_blocks",
    "robots_of",
    "take",
]

_AGAIN = "run the scenario again (swarm-pymunk run ... --out DIR)"
CACHED_CHUNKS = 4
"""Decoded chunks a FrameArray keeps (a video's trails read a window's head and tail)."""
MAX_LEDGER_BYTES = 1 << 30
"""Largest ledger read, bytes (a line per chunk of frames: far below this)."""


class StoreReader:
    """A store's ledger, parsed and checked against the files on disk (sizes only).

    Attributes:
        frames: T, frames of the complete chunk groups.
        complete: the store was finished (its ledger has an `end` line).
        header: the ledger's first line (layout, `bound_to`, ...).

    Raises:
        ResultDirError: no store, a damaged ledger, a chunk file missing or of the wrong size.
    """

    def __init__(self, root: Path):
        self.root = Path(root)
        lines = _ledger_lines(self.root)
        self.header = lines[0]
        self.frames_per_chunk = int(self.header["frames_per_chunk"])
        self.arrays: dict[str, dict[str, Any]] = dict(self.header["arrays"])
        self.files: dict[str, list[Any]] = dict(self.header.get("meta", {}))
        self.frames, self.complete = 0, False
        for n, line in enumerate(lines[1:], start=2):
            if "end" in line:
                self.complete = True
                self.files.update(line["meta"])
                if int(line["end"]) != self.frames:
                    raise self._damaged(f"line {n} ends at {line['end']} frames, not {self.frames}")
                continue
            k0, k1 = (int(x) for x in line["frames"])
            if k0 != self.frames or int(line["chunk"]) * self.frames_per_chunk != k0:
                raise self._damaged(f"line {n} starts at frame {k0}, expected {self.frames}")
            self.files.update(line["files"])
            self.frames = k1
        self._check_sizes()
        self.codec = codec()

    def _damaged(self, what: str) -> ResultDirError:
        return ResultDirError(ledger_of(self.root), f"damaged ({what}): {_AGAIN}")

    def _check_sizes(self) -> None:
        for key, (size, _) in self.files.items():
            path = self.root / key
            try:
                actual = path.stat().st_size
            except OSError:
                raise ResultDirError(path, f"missing (listed in {LEDGER}): {_AGAIN}") from None
            if actual != size:
                raise ResultDirError(
                    path,
                    f"does not match {LEDGER} (size {actual}, expected {size}: damaged, "
                    f"or from another run): {_AGAIN}",
                )

    def writer_alive(self) -> bool:
        """True while the run writing this store still holds its lock (it is running)."""
        with open(ledger_of(self.root), "rb", opener=_nonblocking) as fh:
            try:
                fcntl.flock(fh.fileno(), fcntl.LOCK_SH | fcntl.LOCK_NB)
            except BlockingIOError:
                return True
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)
        return False

    def chunk(self, name: str, c: int) -> np.ndarray:
        """Chunk c of per-frame array `name`, (C, *row), verified against the ledger."""
        spec = self.arrays[name]
        row = tuple(spec["row"])
        key = f"{name}/{chunk_key(c, 1 + len(row))}"
        raw = self._read(key)
        out = np.frombuffer(self.codec.decode(raw), dtype=spec["dtype"])
        return out.reshape(self.frames_per_chunk, *row)

    def _read(self, key: str) -> bytes:
        path = self.root / key
        size, sha = self.files[key]
        try:
            raw = read_regular(path, size)
        except InputFileError as exc:
            raise ResultDirError(path, f"cannot read ({exc}): {_AGAIN}") from None
        if len(raw) != size or digest(raw) != sha:
            raise ResultDirError(
                path,
                f"does not match {LEDGER} (sha256 differs: damaged, or from another run): {_AGAIN}",
            )
        return raw

    def static(self, name: str) -> np.ndarray | None:
        """A static array (edges, radii, masses) read whole, or None when the store has none."""
        meta = f"{name}/.zarray"
        if meta not in self.files:
            return None
        doc = json.loads(self._read(meta))
        shape = tuple(doc["shape"])
        if not int(np.prod(shape, dtype=np.int64)):
            return np.zeros(shape, dtype=doc["dtype"])
        raw = self._read(f"{name}/{chunk_key(0, len(shape))}")
        return np.frombuffer(self.codec.decode(raw), dtype=doc["dtype"]).reshape(shape).copy()

    def frames_of(self, name: str) -> FrameArray:
        """Per-frame array `name`, lazily read."""
        return FrameArray(self, name)

    def series(self) -> SeriesColumns:
        """The per-frame series, column by column, each read on first use."""
        names = list(json.loads(self._read(".zattrs"))["swarm_pymunk"]["series"])
        return SeriesColumns(self.frames_of("series") if "series" in self.arrays else None, names)


def _nonblocking(path: str, flags: int) -> int:
    return os.open(path, flags | os.O_NONBLOCK)  # the ledger was read (a regular file) first


def _ledger_lines(root: Path) -> list[dict[str, Any]]:
    """The ledger's complete lines (a last line cut short by a kill is dropped)."""
    path = ledger_of(root)
    try:
        data = read_regular(path, MAX_LEDGER_BYTES)
    except InputFileError as exc:
        if str(exc) == "file not found":
            raise ResultDirError(root, f"not a trajectory store (no {LEDGER}): {_AGAIN}") from None
        raise ResultDirError(path, f"cannot read ({exc}): {_AGAIN}") from None
    chunks = data.split(b"\n")
    whole = chunks[:-1]  # after the last newline: a line being written when the run died
    lines = []
    for n, raw in enumerate(whole, start=1):
        try:
            line = json.loads(raw)
        except (json.JSONDecodeError, UnicodeDecodeError):
            raise ResultDirError(path, f"damaged (line {n} is not JSON): {_AGAIN}") from None
        if not isinstance(line, dict):
            raise ResultDirError(path, f"damaged (line {n} is not a mapping): {_AGAIN}")
        lines.append(line)
    if not lines or lines[0].get("store") != "swarm_pymunk":
        raise ResultDirError(path, f"damaged (no swarm_pymunk header line): {_AGAIN}")
    return lines


class FrameArray:
    """A (T, *row) array on disk, read a chunk at a time; indexes like a numpy array.

    `a[k]`, `a[i:j:s]`, `a[[k, ...]]`, `a[k, ids]`, `a[-1]` read only the chunks those frames
    are in (the CACHED_CHUNKS most recent chunks are kept decoded, so reading frames in
    order reads each chunk once); `np.asarray(a)` reads the whole run; `blocks()` walks it
    chunk by chunk.
    """

    def __init__(self, reader: StoreReader, name: str):
        self.reader, self.name = reader, name
        spec = reader.arrays[name]
        self.dtype = np.dtype(spec["dtype"])
        self.shape = (reader.frames, *(int(x) for x in spec["row"]))
        self._cache: OrderedDict[int, np.ndarray] = OrderedDict()

    @property
    def ndim(self) -> int:
        """Number of axes."""
        return len(self.shape)

    @property
    def size(self) -> int:
        """Number of elements."""
        return int(np.prod(self.shape, dtype=np.int64))

    def __len__(self) -> int:
        return self.shape[0]

    def __repr__(self) -> str:
        return f"FrameArray({self.name!r}, shape={self.shape}, dtype={self.dtype})"

    def _chunk(self, c: int) -> np.ndarray:
        got = self._cache.get(c)
        if got is None:
            got = self.reader.chunk(self.name, c)
            self._cache[c] = got
            while len(self._cache) > CACHED_CHUNKS:
                self._cache.popitem(last=False)
        else:
            self._cache.move_to_end(c)
        return got

    def __getitem__(self, key: Any) -> Any:
        first, rest = (key[0], key[1:]) if isinstance(key, tuple) else (key, ())
        if first is Ellipsis or first is None:
            return np.asarray(self)[key]
        if isinstance(first, int | np.integer):
            k = int(first)
            if not -len(self) <= k < len(self):
                raise IndexError(f"frame {k} out of range for {len(self)} frames")
            c, r = divmod(k % len(self), self.reader.frames_per_chunk)
            return self._chunk(c)[r][rest].copy()
        frames = np.arange(len(self))[first]
        return self.take(frames)[(slice(None), *rest)]

    def take(self, frames: np.ndarray, robots: np.ndarray | None = None) -> np.ndarray:
        """Frames `frames` (int array) of robots `robots` (all: None), each chunk read once.

        Returns:
            (len(frames), len(robots) or N, ...) array.
        """
        frames = np.asarray(frames, dtype=np.int64).reshape(-1) % max(len(self), 1)
        row = self.shape[1:]
        if robots is not None:
            robots = np.asarray(robots, dtype=np.int64).reshape(-1)
            row = (len(robots), *row[1:])
        out = np.empty((len(frames), *row), dtype=self.dtype)
        if not len(frames):
            return out
        chunks, rows = np.divmod(frames, self.reader.frames_per_chunk)
        for c in np.unique(chunks):
            where = np.flatnonzero(chunks == c)
            block = self._chunk(int(c))[rows[where]]
            out[where] = block if robots is None else block[:, robots]
        return out

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        out = self.take(np.arange(len(self)))
        return out if dtype is None else out.astype(dtype, copy=False)

    def tobytes(self) -> bytes:
        """The whole array's bytes, C order (reads the whole run)."""
        return np.asarray(self).tobytes()

    def tolist(self) -> list[Any]:
        """The whole array as nested lists (reads the whole run)."""
        return np.asarray(self).tolist()

    def blocks(self, start: int = 0, stop: int | None = None) -> Iterator[tuple[int, np.ndarray]]:
        """(k0, frames k0.. of one chunk) over frames start..stop, in order."""
        yield from frame_blocks(self, start, stop)


def take(array: Any, frames: np.ndarray, robots: np.ndarray | None = None) -> np.ndarray:
    """Frames `frames` of robots `robots` of a (T, N, ...) numpy array or FrameArray."""
    if isinstance(array, FrameArray):
        return array.take(frames, robots)
    got = np.asarray(array)[np.asarray(frames, dtype=np.int64)]
    return got if robots is None else got[:, robots]


class RobotSubset:
    """Robots `ids` of a (T, N, ...) array, read a frame at a time (`sub[k]`: (M, ...))."""

    def __init__(self, array: Any, ids: np.ndarray):
        self.array, self.ids = array, np.asarray(ids, dtype=np.int64)
        self.shape = (len(array), len(self.ids), *array.shape[2:])
        self.dtype = array.dtype

    def __len__(self) -> int:
        return self.shape[0]

    def __getitem__(self, k: int) -> np.ndarray:
        return np.asarray(self.array[k])[self.ids]


def robots_of(array: Any, ids: np.ndarray) -> Any:
    """Robots `ids` of a (T, N, ...) array: a numpy array, or a lazy RobotSubset."""
    if isinstance(array, FrameArray):
        return RobotSubset(array, ids)
    return array[:, ids]


def frame_blocks(
    array: Any, start: int = 0, stop: int | None = None, size: int | None = None
) -> Iterator[tuple[int, np.ndarray]]:
    """Walk a (T, ...) array (numpy or FrameArray) in blocks of frames: (k0, block).

    A FrameArray is walked chunk by chunk (each read once); a numpy array in `size` frames.
    """
    n = len(array)
    stop = n if stop is None else min(stop, n)
    step = array.reader.frames_per_chunk if isinstance(array, FrameArray) else (size or 1024)
    k = start
    while k < stop:
        k1 = min(stop, (k // step + 1) * step)
        yield k, np.asarray(array[k:k1])
        k = k1


class SeriesColumns(Mapping[str, np.ndarray]):
    """The per-frame series of a store as a mapping name -> (T,) float64, read on first use."""

    def __init__(self, table: FrameArray | None, names: list[str]):
        self.table, self.names = table, names
        self._columns: dict[str, np.ndarray] = {}

    def __getitem__(self, name: str) -> np.ndarray:
        got = self._columns.get(name)
        if got is None:
            if self.table is None or name not in self.names:
                raise KeyError(name)
            j = self.names.index(name)
            got = np.empty(len(self.table))
            for k0, block in self.table.blocks():
                got[k0 : k0 + len(block)] = block[:, j]
            self._columns[name] = got
        return got

    def __iter__(self) -> Iterator[str]:
        return iter(self.names if self.table is not None else [])

    def __len__(self) -> int:
        return len(self.names) if self.table is not None else 0
