"""Pre-run report: the scenario's numbers and the paper's §4.1 assumptions."""

from __future__ import annotations

from swarm_pymunk.schema.scenario import ObstacleRepulsion, Proximity, Repulsion, Scenario

__all__ = ["assumption_report"]


def assumption_report(scenario: Scenario) -> tuple[list[str], list[str]]:
    """Return (report lines, warnings) for `swarm-pymunk check` and the pre-run warning."""
    lines = [
        f"robots: {scenario.robots.count}, radius {_fmt(scenario.robots.radius)} m, "
        f"mass {_fmt(scenario.robots.mass)} kg",
        f"time: {scenario.duration} s, dt {scenario.physics.dt} s, control every "
        f"{scenario.substeps} step(s), {scenario.n_steps} steps",
        f"sensing range: {scenario.sensing_range} m, noise {scenario.sensing.noise_std} m, "
        f"dropout {scenario.sensing.dropout}",
    ]
    problems: list[str] = []
    rep, prox = scenario.control.repulsion, scenario.control.proximity
    delta = rep.range if rep is not None else None
    eps = prox.range if prox is not None else None
    for ix in scenario.control.interactions:
        lines.append(_law_line(ix))
    lines.append(_drive_line(scenario))
    lines.append(_localisation_line(scenario))
    pair_ranges = (ix.range for ix in scenario.control.interactions if ix.kind != "obstacle")
    if scenario.sensing_range < max(pair_ranges, default=0):
        problems.append(
            f"sensing.range = {scenario.sensing_range} m is below an interaction range: "
            "robots cannot sense every neighbour the law needs"
        )
    from swarm_pymunk.laws.autorange import is_auto_law, spacing_line
    from swarm_pymunk.shapes.build import scenario_shapes
    from swarm_pymunk.shapes.capacity import assess

    n = scenario.robots.count
    auto = rep is not None and is_auto_law(rep, scenario)
    from swarm_pymunk.shapes.moving import scale_extremes

    targets = [
        (("shape" if k == 0 else f"schedule.{k - 1}.shape") + when, posed)
        for k, moving in enumerate(scenario_shapes(scenario))
        for when, posed in scale_extremes(moving, scenario.duration)
    ]
    for label, shape in targets:
        try:  # the auto law is sized by its own rule, not assumption 1's circles of radius δ
            report = assess(shape, delta=delta, epsilon=eps, n_robots=None if auto else n)
        except ValueError as exc:  # e.g. a zero set too thin for the sampling grid
            lines.append(f"{label}: capacity not assessed: {exc}")
            problems.append(f"{label}: capacity and the §4.1 assumptions not assessed: {exc}")
            continue
        lines += [f"{label}: {line}" for line in report.lines()]
        problems += [f"{label}: {w}" for w in report.warnings()]
        if auto:
            line, warn = spacing_line(shape, float(delta), n)
            lines.append(f"{label}: {line}")
            problems += [f"{label}: {warn}"] if warn else []
    return lines, problems


def _law_line(ix: object) -> str:
    if isinstance(ix, Repulsion):
        return f"repulsion: δ = {ix.range} m, k1 = {ix.exponent}, cutoff {ix.cutoff}"
    if isinstance(ix, Proximity):
        graph = ix.graph if isinstance(ix.graph, str) else f"{len(ix.graph.edges)} edges"
        return (
            f"proximity: ε = {ix.range} m, ε' = {ix.band_width} m, k2 = {ix.exponent}, "
            f"graph {graph}"
        )
    if isinstance(ix, ObstacleRepulsion):
        return (
            f"obstacles sensed within {ix.range} m: k = {ix.exponent}, gain {ix.gain}, "
            f"cutoff {ix.cutoff}"
        )
    return f"{getattr(ix, 'kind', 'interaction')}: {ix}"


def _fmt(v: object) -> str:
    mean = getattr(v, "mean", None)
    return f"{mean} ± {v.spread}" if mean is not None else f"{v}"  # type: ignore[attr-defined]


def _drive_line(scenario: Scenario) -> str:
    """The robot model and its drive limits, one line."""
    model = scenario.robots.model
    if model.kind == "diffdrive":
        return (
            f"robots.model: diffdrive, wheel base {model.wheel_base} m, offset {model.offset} m, "
            f"wheels {model.max_wheel_force} N / {model.max_wheel_speed} m/s, "
            f"μ = {model.wheel_friction}"
        )
    speed, mu = scenario.point_drive
    if speed is None and mu is None:
        return "robots.model: point, the paper's double integrator (no drive limits)"
    top = f"top speed {speed} m/s" if speed is not None else "no top speed"
    grip = f"traction μ = {mu}" if mu is not None else "no traction limit"
    return f"robots.model: point, {top}, {grip}"


def _localisation_line(scenario: Scenario) -> str:
    """`robots.localisation`: what each robot knows of its own pose."""
    spec = scenario.robots.localisation
    if spec.kind == "perfect":
        if scenario.sensing.self_noise_std > 0:
            return f"robots.localisation: noisy, σ = {scenario.sensing.self_noise_std} m per tick"
        return "robots.localisation: perfect (the true pose, the paper's assumption)"
    if spec.kind == "noisy":
        return f"robots.localisation: noisy, σ = {spec.std} m per tick"
    odometry = f"encoders σ_e = {spec.encoder_std} m/√s, heading σ_θ = {spec.heading_std} rad/√s"
    if spec.kind == "odometry":
        return f"robots.localisation: odometry only, {odometry}"
    ticks = max(1, round(1.0 / (spec.rate * scenario.control_period)))
    rate = 1.0 / (ticks * scenario.control_period)
    return (
        f"robots.localisation: EKF, {len(spec.anchors)} beacon(s) at {rate:.4g} Hz "
        f"(every {ticks} control ticks), σ_r = {spec.range_std} m; {odometry}"
    )
