"""Draw renders/showcase/grasp-auto.png: the final formation of each grasp-*.yaml, in a row.

    python scenarios/showcase/make_picture.py     # runs the five letters (about 20 s), draws

Each panel: the letter's outline ∂S (grey), the 55 robots at t = 60 s (dots), the part of ∂S
within 0.75 L/N of a robot (blue: what `coverage` counts), and the metric.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.errors import ScenarioWarning
from swarm_pymunk.results.metrics import COVERAGE_RADIUS
from swarm_pymunk.shapes.build import scenario_shapes
from swarm_pymunk.shapes.distance import BoundaryCurves

HERE = Path(__file__).resolve().parent
OUT = HERE.parent.parent / "renders" / "showcase" / "grasp-auto.png"


def main() -> None:
    """Run the five letters and draw their final formations into OUT."""
    fig = Figure(figsize=(15, 4.2))
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 5)
    for ax, letter in zip(axes, "GRASP", strict=True):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ScenarioWarning)
            sc = load_scenario(HERE / f"grasp-{letter}.yaml")
            result = simulate(sc)
        q = result.final_positions
        curves = BoundaryCurves.of(scenario_shapes(sc)[0])
        mid = 0.5 * (curves.a + curves.b)
        length = np.hypot(*(curves.b - curves.a).T).sum()
        r = COVERAGE_RADIUS * length / len(q)
        near = np.min(np.hypot(*(mid[:, None, :] - q[None, :, :]).transpose(2, 0, 1)), axis=1) <= r
        ax.plot(*np.column_stack([curves.a[:, 0], curves.a[:, 1]]).T, ",", color="0.75")
        ax.scatter(mid[near, 0], mid[near, 1], s=1, color="#1f77b4", lw=0)
        ax.scatter(q[:, 0], q[:, 1], s=22, color="#d62728", zorder=3, lw=0)
        m = result.metrics
        ax.set_title(
            f"{letter}: coverage {m['coverage']:.2f}, on ∂S {m['on_boundary_fraction']:.0%}\n"
            f"δ = {sc.control.repulsion.range:.2f} m (auto)",
            fontsize=11,
        )
        ax.set_aspect("equal")
        ax.set_axis_off()
    fig.suptitle("55 robots draw every stroke of GRASP (repulsion range: auto, 60 s each)")
    for ax in axes:
        ax.margins(0.05)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.03, top=0.8, wspace=0.05)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=80)
    print(OUT)


if __name__ == "__main__":
    main()
