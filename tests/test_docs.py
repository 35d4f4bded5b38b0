from pathlib import Path

from swarm_pymunk.input.docgen import scenario_reference
from swarm_pymunk.schema.scenario import Scenario

DOC = Path(__file__).resolve().parent.parent / "docs" / "scenarios.md"


def test_scenario_reference_is_current():
    assert DOC.read_text() == scenario_reference(), (
        "run: swarm-pymunk schema --markdown > docs/scenarios.md"
    )


def test_reference_lists_every_top_level_and_block_key():
    text = DOC.read_text()
    for name in Scenario.model_fields:
        assert f"| `{name}` |" in text
    for key in (
        "dt",
        "ground_drag",
        "collision_slop",
        "damping",
        "shape_gain",
        "max_force",
        "noise_std",
        "dropout",
        "nominal_mass",
        "exponent",
        "cutoff",
        "band",
        "every",
        "tolerance",
        "fps",
    ):
        assert f"| `{key}` |" in text, key
