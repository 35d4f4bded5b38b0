"""The robustness atlas: a designed study of where a scenario's controller breaks.

    result = run_atlas("scenarios/paper/fig4c-star-repulsion.yaml", quick=True, workers=2)
    result.html, result.png   # renders/atlas/<name>/atlas.html and atlas.png

`design` chooses the factors and their ladders, `study` runs the three stages on the sweep
machinery (resumable, local processes or Dask), `analysis` defines the breaking point and
the interaction, `text` writes the findings, `page` and `figures` the page, and `records`
holds what the study found.
"""

from swarm_pymunk.atlas.design import Factor, Plan, factors_for, plan_for
from swarm_pymunk.atlas.records import AtlasResult
from swarm_pymunk.atlas.study import default_out, run_atlas

__all__ = ["AtlasResult", "Factor", "Plan", "default_out", "factors_for", "plan_for", "run_atlas"]
