"""The pre-run checks of `robots.localisation` that span blocks (part of `setup.preflight`).

The schema checks each key alone (non-negative noise, a non-empty list of [x, y] anchors);
these need the rest of the scenario: a beacon rate at most the control rate, no beacon inside
an obstacle's body (a moving one's anywhere on its path during the run), and the deprecated
`sensing.self_noise_std` not set beside a localisation of its own.
"""

from __future__ import annotations

from swarm_pymunk.errors import ScenarioError
from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.robots.localisation_beacons import inside_obstacle
from swarm_pymunk.run.motions import posed
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.build import obstacle_centre
from swarm_pymunk.shapes.paths import make_path

KEY = "robots.localisation"


def check_localisation(scenario: Scenario) -> None:
    """Raise ScenarioError (one line, naming the key and the value) for a bad localisation."""
    spec = scenario.robots.localisation
    if scenario.sensing.self_noise_std > 0 and spec.kind != "perfect":
        raise ScenarioError(
            "sensing.self_noise_std",
            f"expected 0 beside {KEY} of kind {spec.kind} (it is the deprecated spelling of "
            f"{{kind: noisy, std}}), got {scenario.sensing.self_noise_std}",
        )
    if spec.kind != "beacons":
        return
    control_rate = 1.0 / scenario.control_period
    if spec.rate > control_rate * (1 + 1e-9):
        raise ScenarioError(
            f"{KEY}.rate",
            f"expected at most the control rate 1 / control.period = {control_rate:.6g} Hz, "
            f"got {spec.rate}",
        )
    static = [i for i, ob in enumerate(scenario.obstacles) if ob.motion is None]
    bodies = [(static, "", [scenario.obstacles[i] for i in static])]
    for i, ob in enumerate(scenario.obstacles):
        if ob.motion is not None:
            path = make_path(ob.motion, obstacle_centre(ob))
            bodies += [
                ([i], f" at t = {t:.4g} s of its motion", [posed(ob, path.frame(float(t)))])
                for t in path.knots(scenario.duration)
            ]
    for index, when, obstacles in bodies:
        if not obstacles:
            continue
        surfaces = Surfaces.from_scenario(obstacles, None)
        order = _surface_order(obstacles)
        for k, anchor in enumerate(spec.anchors):
            hit = inside_obstacle(anchor, surfaces)
            if hit is not None:
                raise ScenarioError(
                    f"{KEY}.anchors.{k}",
                    f"beacon [{anchor[0]:g}, {anchor[1]:g}] lies inside "
                    f"obstacles.{index[order[hit]]}{when}: move it out (a beacon is mounted "
                    "in free space)",
                )


def _surface_order(obstacles: list) -> list[int]:
    """Position in `obstacles` of each body of `Surfaces.from_scenario`, in its order.

    Circles first, then segments, then boxes and polygons.
    """
    kinds = [ob.kind for ob in obstacles]
    order = [i for i, k in enumerate(kinds) if k == "circle"]
    order += [i for i, k in enumerate(kinds) if k == "segment"]
    order += [i for i, k in enumerate(kinds) if k in ("box", "polygon")]
    return order
