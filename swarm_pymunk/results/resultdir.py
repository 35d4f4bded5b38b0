"""A result directory on disk: atomic files, a manifest that vouches for them, whose files.

Every file is written under a temporary name, flushed to disk (fsync) and renamed into
place; `manifest.json` is written last and lists each file it vouches for with its size
and sha256. A reader trusts only a directory whose files match its manifest, so a run that
was killed (or a disk that filled) while saving can never pass for complete, and a
directory holding files of two runs is refused rather than mixed.

The manifest also says which files are ours: writing a run into a directory that holds an
earlier run first removes the files that run's manifest lists (never anything else), so a
stale `video.gif` cannot sit beside a new `video.mp4`. A non-empty directory without a
swarm_pymunk manifest is not ours to write into.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import warnings
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import IO, Any

from swarm_pymunk.errors import ResultDirError, ScenarioWarning
from swarm_pymunk.input.files import InputFileError, read_regular, regular_file_problem
from swarm_pymunk.results.dirlock import lock, release
from swarm_pymunk.results.kinds import (
    MANIFEST,
    MAX_JSON_BYTES,
    claim_kind,
    directory_kind,
    is_ours,
)
from swarm_pymunk.schema.scenario import Scenario

__all__ = [
    "DATA_FILES",
    "MANIFEST",
    "OUTPUT_FILES",
    "add_files",
    "check_files",
    "claim",
    "claim_kind",
    "directory_kind",
    "drawn_from",
    "file_record",
    "read_manifest",
    "verify",
    "write_atomic",
    "write_manifest",
]

DATA_FILES = ("scenario.yaml", "metrics.json", "events.json")
"""The plain files `Result.save` writes and `Result.load` reads (checked against the manifest)."""
STORE = "trajectory.zarr"
"""The trajectory store (a directory; its ledger vouches for its chunks, `store.py`)."""
LEGACY = ("trajectory.npz",)
"""What 0.1 wrote instead of the store (still read, and replaced by a new run)."""
LEDGER = "trajectory.chunks.jsonl"
"""The store's ledger (`store.LEDGER`)."""
OUTPUT_FILES = (
    *DATA_FILES,
    STORE,
    LEDGER,
    *LEGACY,
    "video.mp4",
    "video.gif",
    "final.png",
    "metrics.png",
)
"""Every file a run may write besides the manifest (0.1 manifests list none: these are ours)."""

_SAFE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,200}")
_CHUNK = 1 << 20


def _partial(path: Path) -> Path:
    return path.with_name(f".{path.name}.partial")


def write_atomic(path: Path, content: bytes | str | Callable[[IO[bytes]], None]) -> dict[str, Any]:
    """Write a file under a temporary name, fsync it, rename it into place; its record.

    Args:
        path: the final file.
        content: bytes, text (UTF-8), or a function writing to the open binary file.

    Returns:
        {"size": bytes, "sha256": hex} of what was written.
    """
    tmp = _partial(path)
    try:
        with open(tmp, "wb") as fh:
            if callable(content):
                content(fh)
            else:
                fh.write(content.encode() if isinstance(content, str) else content)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:  # a full disk, a quota: no partial file left, the path named
        tmp.unlink(missing_ok=True)
        if exc.filename:
            raise
        raise OSError(exc.errno, exc.strerror or str(exc), str(path)) from None
    return file_record(path)


def file_record(path: Path) -> dict[str, Any]:
    """{"size": bytes, "sha256": hex digest} of a file."""
    digest = hashlib.sha256()
    size = 0
    with open(path, "rb") as fh:
        while chunk := fh.read(_CHUNK):
            digest.update(chunk)
            size += len(chunk)
    return {"size": size, "sha256": digest.hexdigest()}


def fsync_dir(directory: Path) -> None:
    """Make the renames in `directory` durable (no-op where directories cannot be opened)."""
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def write_manifest(directory: Path, manifest: dict[str, Any]) -> None:
    """Write manifest.json atomically, after fsyncing the directory's earlier renames."""
    fsync_dir(directory)
    text = json.dumps(manifest, indent=2, sort_keys=True, default=json_default) + "\n"
    write_atomic(directory / MANIFEST, text)
    fsync_dir(directory)
    if manifest.get("status") != "running":  # the run has ended: others may claim it
        release(directory)


def read_manifest(directory: Path) -> dict[str, Any]:
    """The manifest of a result directory, a mapping.

    Raises:
        ResultDirError: no manifest.json, not JSON, or not a mapping.
    """
    path = directory / MANIFEST
    if not directory.is_dir():
        raise ResultDirError(directory, "not a directory: expected a result directory")
    try:
        text = read_regular(path, MAX_JSON_BYTES).decode("utf-8")
    except InputFileError as exc:
        if str(exc) == "file not found":
            raise ResultDirError(
                directory, f"not a result directory (no {MANIFEST}): run a scenario into it first"
            ) from None
        raise ResultDirError(path, f"cannot read: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ResultDirError(path, f"cannot read: {exc}") from None
    try:
        manifest = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ResultDirError(
            path, f"damaged (not JSON: {exc.msg} at line {exc.lineno}): run the scenario again"
        ) from None
    if not isinstance(manifest, dict):
        raise ResultDirError(
            path, f"damaged (a JSON {type(manifest).__name__}, not a mapping): run it again"
        )
    return manifest


def verify(directory: Path, manifest: dict[str, Any], names: Iterable[str]) -> None:
    """Check that the files `names` are the ones the manifest vouches for.

    Raises:
        ResultDirError: the run did not finish saving, a file is missing or not listed, or
            its size or sha256 differs from the manifest's (a damaged file, or a directory
            mixing two runs); the message names the file and what to do.
    """
    status = manifest.get("status")
    again = "run the scenario again (swarm-pymunk run ... --out DIR)"
    if status == "running":
        raise ResultDirError(directory, f"the run did not finish (status 'running'): {again}")
    files = manifest.get("files")
    if not isinstance(files, dict):
        raise ResultDirError(
            directory / MANIFEST,
            f"lists no files (written by swarm_pymunk 0.1, or a save that did not finish): {again}",
        )
    recorded = STORE in files or any(n in files for n in LEGACY)
    if not recorded and status in ("interrupted", "failed"):
        reason = manifest.get("reason") or status
        raise ResultDirError(
            directory, f"nothing was recorded (the run {status}: {reason}): {again}"
        )
    check_files(directory, files, names)


def check_files(directory: Path, files: dict[str, Any], names: Iterable[str]) -> None:
    """Check that the files `names` match their records in a manifest's `files`.

    Raises:
        ResultDirError: a file is missing or not listed, or its size or sha256 differs.
    """
    again = "run the scenario again (swarm-pymunk run ... --out DIR)"
    for name in names:
        entry = files.get(name)
        path = directory / name
        if not isinstance(entry, dict):
            raise ResultDirError(path, f"not vouched for by {MANIFEST}: {again}")
        problem = regular_file_problem(path, max_bytes=1 << 62)
        if problem == "file not found":
            raise ResultDirError(path, f"missing (listed in {MANIFEST}): {again}")
        if problem is not None:
            raise ResultDirError(path, f"{problem}, listed in {MANIFEST} as a file: {again}")
        if path.stat().st_size != entry.get("size") or file_record(path) != {
            "size": entry.get("size"),
            "sha256": entry.get("sha256"),
        }:
            raise ResultDirError(
                path,
                f"does not match {MANIFEST} (size or sha256 differs: damaged, or from another "
                f"run): {again}",
            )


def _ours(manifest: dict[str, Any] | None) -> list[str]:
    """File names the manifest says a run wrote (safe plain names only)."""
    if manifest is None:
        return []
    files = manifest.get("files")
    names = list(files) if isinstance(files, dict) else list(OUTPUT_FILES)  # 0.1: no list
    writing = manifest.get("writing")
    names += list(writing) if isinstance(writing, list) else []
    return [n for n in dict.fromkeys(map(str, names)) if _SAFE_NAME.fullmatch(n)]


def claim(directory: Path) -> Path | None:
    """Make `directory` ready for a new run; return the topmost directory created, if any.

    An empty or missing directory is used as it is; one holding an earlier run has that
    run's files (those its manifest lists) removed, and nothing else.

    The directory stays locked (`lock`) until the run's final manifest is written.

    Raises:
        ResultDirError: `directory` is a file, a directory another live run is writing
            into, or a non-empty directory that is not a result directory (or whose
            manifest is damaged, so that what is ours is unknown).
    """
    if directory.exists() and not directory.is_dir():
        raise ResultDirError(directory, "is a file, not a directory: choose another --out")
    claim_kind(directory, "run")
    created = None
    if not directory.exists():
        created = directory
        while not created.parent.exists():
            created = created.parent
        directory.mkdir(parents=True, exist_ok=True)
    lock(directory)
    if created is not None:
        return created
    try:
        _clear(directory)
    except BaseException:
        release(directory)  # refused: not ours to hold
        raise
    return None


def _clear(directory: Path) -> None:
    """Remove an earlier run's files from a non-empty `directory` (see `claim`)."""
    if not any(directory.iterdir()):
        return
    try:
        manifest = json.loads(read_regular(directory / MANIFEST, MAX_JSON_BYTES))
    except (InputFileError, UnicodeDecodeError, json.JSONDecodeError):
        manifest = None
    if not is_ours(manifest):
        raise ResultDirError(
            directory,
            f"is not empty and not a result directory (no swarm_pymunk {MANIFEST}): "
            "choose another --out, or empty it",
        )
    # The manifest itself stays until the new one replaces it (atomically): a crash in
    # between leaves a directory that is still ours, and refused by readers (files missing).
    for name in [n for n in _ours(manifest) if n != MANIFEST]:
        if name == STORE:  # a directory: removed only when it is a store of ours
            from swarm_pymunk.results.store import remove_store

            remove_store(directory / name)
            continue
        for path in (directory / name, _partial(directory / name)):
            if path.is_file() or path.is_symlink():
                path.unlink()
    _partial(directory / MANIFEST).unlink(missing_ok=True)


def add_files(directory: Path, paths: Iterable[Path], drawn: str | None = None) -> None:
    """Add files written after the run (videos, figures) to the manifest's list.

    A directory without a readable swarm_pymunk manifest is left alone (plain outputs).

    Args:
        directory: the result directory.
        paths: the files written (those outside `directory` are not listed).
        drawn: `drawn_from` of the run the files were drawn from (a render), or None (the
            run that wrote the manifest). Each file's record keeps it as `drawn_from`.

    Raises:
        ResultDirError: `drawn` is not the run the directory now holds (another run was
            written into it while the files were drawn); the files are removed.
    """
    paths = [Path(p) for p in paths]
    try:
        manifest = read_manifest(directory)
    except ResultDirError:
        return
    if not is_ours(manifest) or not isinstance(manifest.get("files"), dict):
        return
    now = drawn_from(manifest)
    if drawn is not None and drawn != now:
        for p in paths:
            p.unlink(missing_ok=True)
        raise ResultDirError(
            directory,
            "another run was written into it while rendering: the render of the earlier run "
            "is removed; render again",
        )
    files = dict(manifest["files"])
    for p in paths:
        if p.parent.resolve() == directory.resolve() and p.is_file():
            files[p.name] = dict(file_record(p), drawn_from=now)
    write_manifest(directory, dict(manifest, files=files))


def drawn_from(manifest: dict[str, Any]) -> str:
    """The identity of the run a manifest describes: sha256 of its scenario and ledger records.

    A render records it beside each file it draws; a render whose run was since replaced is
    known by a different value.
    """
    files = manifest.get("files") if isinstance(manifest.get("files"), dict) else {}
    parts = [json.dumps(files.get(n), sort_keys=True) for n in ("scenario.yaml", LEDGER, *LEGACY)]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:16]


def json_default(o: Any) -> Any:
    """`json.dumps` default for numpy scalars and arrays (result files)."""
    import numpy as np

    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def read_scenario(src: Path) -> Scenario:
    """The saved scenario.yaml of a result directory (the run's warnings silenced)."""
    from swarm_pymunk.input.scenario import load_scenario

    with warnings.catch_warnings():  # the run gave its warnings when it ran
        warnings.simplefilter("ignore", ScenarioWarning)
        return load_scenario(src / "scenario.yaml")


def read_json(path: Path, kind: type) -> Any:
    """A JSON file holding a `kind` (dict or list); ResultDirError otherwise."""
    try:
        value = json.loads(read_regular(path, MAX_JSON_BYTES))
    except (InputFileError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ResultDirError(path, f"damaged ({exc}): run the scenario again") from None
    if not isinstance(value, kind):
        raise ResultDirError(path, f"damaged (expected a JSON {kind.__name__}): run it again")
    return value
