"""The trajectory store's names and encoding, shared by its writer and its reader.

The store and its ledger's file names, the Blosc codec of every chunk, a chunk's file name
and the sha256 the ledger records (`store` writes with these, `storeread` reads).
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

STORE = "trajectory.zarr"
LEDGER = "trajectory.chunks.jsonl"
"""The store's ledger, beside it in the result directory (the store stays plain Zarr)."""


def ledger_of(root: Path) -> Path:
    """The ledger of the store at `root`."""
    return root.parent / LEDGER


COMPRESSOR = {"id": "blosc", "cname": "lz4", "clevel": 5, "shuffle": 1, "blocksize": 0}
"""Blosc lz4 with byte shuffle: > 2 GB/s each way here, positions to ~80 % (measured)."""


def chunk_key(c: int, ndim: int) -> str:
    """The file name of chunk c along the frame axis ('3', '3.0', '3.0.0')."""
    return ".".join([str(c)] + ["0"] * (ndim - 1))


def codec() -> Any:
    """The numcodecs Blosc codec of COMPRESSOR."""
    from numcodecs import Blosc

    c = COMPRESSOR
    return Blosc(cname=c["cname"], clevel=c["clevel"], shuffle=c["shuffle"])


def digest(data: bytes) -> str:
    """sha256 hex digest of `data`."""
    return hashlib.sha256(data).hexdigest()
