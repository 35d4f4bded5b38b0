"""Does contact hold? `max_penetration` of every shipped scenario and of dense 500-robot runs.

    python benchmarks/contact_holds.py                 # shipped scenarios + dense runs
    python benchmarks/contact_holds.py --dense-only
    python benchmarks/contact_holds.py --set physics.dt=0.005 --only paper/fig7-GRASP.yaml

Runs each through `simulate` (the real loop: drive stage, Chipmunk, the per-step contact
depth) and prints the deepest overlap against the limit, 2 % of the smallest diameter, with
the run's wall time. Shipped scenarios run for the duration their regression golden uses
(`tests/test_regression_scenarios.py`), or in full with `--full`.

Dense runs: 500 robots of r = 0.2 m (limit 8 mm) onto a circle of radius 10 m that holds 157
side by side (N > N_max), from a crowded start (a hexagonal cluster at the centre, 0.5 m
apart) or a uniform one; without interactions, with the paper's repulsion (δ = 2 m, k1 = 4)
and with a smooth short-range repulsion (δ = 0.6 m); under the defaults.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from swarm_pymunk import ScenarioWarning, load_scenario, simulate  # noqa: E402
from swarm_pymunk.input.scenario import parse_set  # noqa: E402

CROWDED = {"kind": "cluster", "center": [0.0, 0.0], "spacing": 0.5}
UNIFORM = {"kind": "uniform", "box": [-12.0, -12.0, 12.0, 12.0]}
INTERACTIONS = {
    "none": [],
    "repulsion": [{"kind": "repulsion", "range": 2.0, "exponent": 4}],
    "short": [
        {"kind": "repulsion", "range": 0.6, "exponent": 4, "cutoff": "smooth", "gain": 0.001}
    ],
}


def dense(start: dict, interactions: str, duration: float = 40.0) -> dict:
    """A dense 500-robot run (see the module docstring)."""
    return {
        "name": f"dense-500-{start['kind']}-{interactions}",
        "seed": 1,
        "duration": duration,
        "robots": {"count": 500, "radius": 0.2, "start": start},
        "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 10.0},
        "control": {"interactions": INTERACTIONS[interactions]},
        "record": {"every": 0.05},
    }


def shipped(full: bool) -> list[tuple[str, object, dict]]:
    """(label, path, overrides) of every shipped scenario."""
    from test_regression_scenarios import FILES, SCENARIOS, overrides_for

    return [(rel, SCENARIOS / rel, {} if full else (overrides_for(rel) or {})) for rel in FILES]


def measure(label: str, source: object, overrides: dict) -> dict:
    """Run one scenario; its deepest overlap, the limit and the wall time."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ScenarioWarning)
        sc = load_scenario(source, overrides)
        t0 = time.perf_counter()
        r = simulate(sc)
    wall = time.perf_counter() - t0
    depth = r.metrics.get("max_penetration", float("nan"))
    limit = 0.04 * float(np.min(r.radii))
    return {
        "label": label,
        "status": r.status,
        "depth_mm": 1e3 * depth,
        "limit_mm": 1e3 * limit,
        "ok": depth <= limit,
        "contacts": r.metrics.get("contacts"),
        "on_boundary": r.metrics.get("on_boundary_fraction"),
        "wall_s": wall,
        "sim_s": sc.duration,
    }


def main() -> None:
    """Measure and print a table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true", help="shipped scenarios at full length")
    ap.add_argument("--dense-only", action="store_true")
    ap.add_argument("--shipped-only", action="store_true")
    ap.add_argument("--only", action="append", default=[], help="a label to run (repeatable)")
    ap.add_argument("--set", action="append", default=[], help="KEY=VALUE for every run")
    args = ap.parse_args()
    extra = dict(parse_set(s) for s in args.set)
    cases: list[tuple[str, object, dict]] = []
    if not args.dense_only:
        cases += shipped(args.full)
    if not args.shipped_only:
        for start in (CROWDED, UNIFORM):
            for name in INTERACTIONS:
                d = dense(start, name)
                cases.append((d["name"], d, {}))
    if args.only:
        cases = [c for c in cases if c[0] in args.only]
    print(f"{'run':44} {'depth mm':>9} {'limit':>6} {'ok':>3} {'contacts':>9} {'on dS':>6} wall s")
    for label, source, overrides in cases:
        m = measure(label, source, {**overrides, **extra})
        on = m["on_boundary"]
        print(
            f"{label:44} {m['depth_mm']:9.2f} {m['limit_mm']:6.1f} {'yes' if m['ok'] else 'NO':>3} "
            f"{m['contacts']!s:>9} {on if on is None else round(on, 3)!s:>6} {m['wall_s']:.1f}"
            f"{'' if m['status'] == 'completed' else '  ' + m['status']}",
            flush=True,
        )


if __name__ == "__main__":
    main()
