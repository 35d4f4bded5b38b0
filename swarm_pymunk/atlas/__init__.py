"""The robustness atlas: a designed study of where a scenario's controller breaks.

    result = run_atlas("scenarios/paper/fig4c-star-repulsion.yaml", quick=True, workers=2)
    result.html, result.png   # renders/atlas/<name>/atlas.html and atlas.png

`design` chooses the factors and their ladders, `study` runs the three stages on the sweep
machinery (resumable, local processes or Dask), `analysis` defines the breaking point and
the interaction, `text` writes the findings, `page` and `figures` the page, and `records`
holds what the study found.
"""

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from swarm_pymunk.atlas.design import Factor, Plan, factors_for, plan_for
    from swarm_pymunk.atlas.records import AtlasResult
    from swarm_pymunk.atlas.study import default_out, run_atlas

__all__ = ["AtlasResult", "Factor", "Plan", "default_out", "factors_for", "plan_for", "run_atlas"]

_HOME = {
    "AtlasResult": "records",
    "Factor": "design",
    "Plan": "design",
    "default_out": "study",
    "factors_for": "design",
    "plan_for": "design",
    "run_atlas": "study",
}


def __getattr__(name: str) -> Any:
    # imported on first use: the command's parser reads `atlas.options` for every command,
    # and the study pulls in scipy.optimize, numba and the sweep machinery (~1 s of CPU)
    if name in _HOME:
        return getattr(importlib.import_module(f"swarm_pymunk.atlas.{_HOME[name]}"), name)
    raise AttributeError(f"module 'swarm_pymunk.atlas' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_HOME])
