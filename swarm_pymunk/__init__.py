"""swarm_pymunk: the decentralized shape controllers of Hsieh, Kumar & Chaimowicz (2008) on pymunk robots."""

from swarm_pymunk.result import Result
from swarm_pymunk.scenario import ScenarioError, ScenarioWarning, load_scenario
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.sim import simulate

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
