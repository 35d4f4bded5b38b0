"""swarm_pymunk: Hsieh, Kumar & Chaimowicz (2008) shape controllers on pymunk robots.

from swarm_pymunk import load_scenario, simulate
result = simulate(load_scenario("scenarios/paper/fig4e-star-both.yaml"))
result.save("renders/fig4e")
"""

from typing import TYPE_CHECKING, Any

from swarm_pymunk.input.scenario import ScenarioError, ScenarioWarning, load_scenario
from swarm_pymunk.results.result import Result
from swarm_pymunk.schema.scenario import Scenario

if TYPE_CHECKING:
    from swarm_pymunk.run.sim import simulate

__version__ = "0.1.0"

__all__ = [
    "Result",
    "Scenario",
    "ScenarioError",
    "ScenarioWarning",
    "__version__",
    "load_scenario",
    "simulate",
]


def __getattr__(name: str) -> Any:
    # simulate pulls in scipy and pymunk; import it on first use so the CLI starts fast
    if name == "simulate":
        from swarm_pymunk.run.sim import simulate

        return simulate
    raise AttributeError(f"module 'swarm_pymunk' has no attribute {name!r}")
