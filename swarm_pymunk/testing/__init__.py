"""Testing helpers: compare formations, assert on them, and the pytest plugin's goldens.

The pytest fixtures (`run_scenario`, `formation_regression`) live in
`swarm_pymunk.testing.plugin`, which pytest loads through the `pytest11` entry point.
"""

from swarm_pymunk.testing.compare import (
    FormationDiff,
    Pair,
    assert_formation,
    compare_formations,
    final_boundary_distance,
    formation_points,
)
from swarm_pymunk.testing.golden import (
    DEFAULT_TOLERANCE,
    METRIC_TOLERANCES,
    compare_golden,
    dump_golden,
    formation_record,
    load_golden,
)

__all__ = [
    "DEFAULT_TOLERANCE",
    "METRIC_TOLERANCES",
    "FormationDiff",
    "Pair",
    "assert_formation",
    "compare_formations",
    "compare_golden",
    "dump_golden",
    "final_boundary_distance",
    "formation_points",
    "formation_record",
    "load_golden",
]
