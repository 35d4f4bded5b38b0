"""What an output directory holds (a run's, a sweep's, an atlas's) and who may write into it.

A command refuses to write its output into a directory that holds another kind's
(`claim_kind`): a run's result directory is recognised by its manifest, an atlas's by its
mark or page, a sweep's by its store or sweep file.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from swarm_pymunk.errors import ResultDirError
from swarm_pymunk.input.files import InputFileError, read_regular

__all__ = [
    "ATLAS_MARK",
    "KINDS",
    "MANIFEST",
    "MAX_JSON_BYTES",
    "claim_kind",
    "directory_kind",
    "is_ours",
]

MANIFEST = "manifest.json"
MAX_JSON_BYTES = 1 << 30
"""Largest JSON file of a result directory read (manifest, metrics, events), bytes."""
_STATUSES = ("running", "completed", "interrupted", "failed")


def is_ours(manifest: Any) -> bool:
    """Whether `manifest` (parsed JSON) is a swarm_pymunk run's."""
    return isinstance(manifest, dict) and (
        manifest.get("package") == "swarm_pymunk" or manifest.get("status") in _STATUSES
    )


ATLAS_MARK = ".swarm-pymunk-atlas"
"""The empty file that marks an atlas's directory from its start (`claim_kind`)."""
KINDS = ("run", "sweep", "atlas")
"""The kinds of output directory the commands write: a result directory, a sweep's, an atlas's."""


def directory_kind(directory: Path) -> str | None:
    """What `directory` holds: 'run', 'sweep', 'atlas', 'empty', 'other', or None (missing).

    A run's has a swarm_pymunk manifest; an atlas's its mark (ATLAS_MARK, written before
    its first run) or its page; a sweep's its store (`results.sqlite`) or `sweep.yaml`.
    """
    if not directory.is_dir():
        return None
    names = {p.name for p in directory.iterdir()}
    if not names:
        return "empty"
    if MANIFEST in names:
        try:
            if is_ours(json.loads(read_regular(directory / MANIFEST, MAX_JSON_BYTES))):
                return "run"
        except (InputFileError, UnicodeDecodeError, json.JSONDecodeError):
            return "other"
    if names & {ATLAS_MARK, "atlas.html", "atlas.png"}:
        return "atlas"
    if names & {"results.sqlite", "sweep.yaml"}:
        return "sweep"
    return "other"


def claim_kind(directory: Path, kind: str, flag: str = "--out") -> None:
    """Refuse to write output of `kind` into a directory holding another kind's.

    Raises:
        ResultDirError: `directory` holds a run, a sweep or an atlas, and `kind` is another.
    """
    found = directory_kind(directory)
    if found in KINDS and found != kind:
        article = "an" if found == "atlas" else "a"
        raise ResultDirError(
            directory,
            f"holds {article} {found} (not {'an' if kind == 'atlas' else 'a'} {kind}): "
            f"choose another {flag}",
        )
    if kind == "atlas" and directory.is_dir():
        (directory / ATLAS_MARK).touch()
