"""swarm_pymunk: Hsieh, Kumar & Chaimowicz (2008) shape controllers on pymunk robots.

from swarm_pymunk import load_scenario, simulate
result = simulate(load_scenario("scenarios/paper/fig4e-star-both.yaml"))
result.save("renders/fig4e")
"""

from typing import TYPE_CHECKING, Any

from swarm_pymunk.input.scenario import ScenarioError, ScenarioWarning, load_scenario
from swarm_pymunk.results.result import Result, show_html_with
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.version import __version__

if TYPE_CHECKING:
    from swarm_pymunk.run.sim import simulate

__all__ = [
    "Result",
    "Scenario",
    "ScenarioError",
    "ScenarioWarning",
    "__version__",
    "load_scenario",
    "simulate",
]


def _result_html(result: Result) -> str:
    # render reads results, not the reverse: the face registers the notebook view, whose
    # matplotlib loads on the first view rather than on `import swarm_pymunk`
    from swarm_pymunk.render.notebook import result_html

    return result_html(result)


show_html_with(_result_html)


def __getattr__(name: str) -> Any:
    # simulate pulls in scipy and pymunk; import it on first use so the CLI starts fast
    if name == "simulate":
        from swarm_pymunk.run.sim import simulate

        return simulate
    raise AttributeError(f"module 'swarm_pymunk' has no attribute {name!r}")
