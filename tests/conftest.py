"""Shared helpers for the test suite."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"


def star_block_start(n_cols: int = 4, n_rows: int = 10, x0: float = 17.5, spacing: float = 1.5):
    """A serpentine grid beside the fig4 star (path order keeps neighbours close)."""
    xy = []
    for c in range(n_cols):
        rows = range(n_rows) if c % 2 == 0 else range(n_rows - 1, -1, -1)
        for r in rows:
            xy.append([x0 + spacing * c, -spacing * (n_rows - 1) / 2 + spacing * r])
    return xy


@pytest.fixture
def root() -> Path:
    return ROOT
