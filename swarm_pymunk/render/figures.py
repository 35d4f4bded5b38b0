"""Static figures with matplotlib Agg: `final.png` (paper Fig. 4 style) and `metrics.png`."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from swarm_pymunk.render.data import (
    ShapeCache,
    ring_radius,
    robot_radii,
    scene_bounds,
    shape_indices,
)
from swarm_pymunk.render.static import boundary_lines
from swarm_pymunk.render.style import Style
from swarm_pymunk.render.view import fit_view
from swarm_pymunk.shapes.base import boundary_distance

_BLUE = np.asarray(Style().on_boundary) / 255.0
_ORANGE = np.asarray(Style().off_boundary) / 255.0


def _figure(width_in: float, height_in: float, dpi: float):  # noqa: ANN202 - (Figure, Canvas)
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width_in, height_in), dpi=dpi)
    return fig, FigureCanvasAgg(fig)


def render_final(
    result,  # noqa: ANN001 - Result
    path: str | os.PathLike[str],
    *,
    dpi: float = 110.0,
    trajectories: bool = True,
) -> Path:
    """Draw the run as in the paper's Fig. 4 and save it as PNG.

    × initial positions (with a schedule: positions at the last target switch, from where
    the trajectories start), trajectories as thin lines, final robots as solid circles at their
    true radius (blue within `metrics.tolerance` of ∂S, orange otherwise), each with an
    empty circle of radius δ (the repulsion range; else the sensing range), the final
    target's boundary as a black line (earlier targets of a schedule dashed grey),
    obstacles and arena in grey; equal aspect.

    Args:
        result: the run (only read).
        path: output .png.
        dpi: resolution; the figure is 6.4 × 6 in.
        trajectories: draw the trajectories.

    Returns:
        The path written.
    """
    from matplotlib.collections import EllipseCollection, LineCollection
    from matplotlib.lines import Line2D

    scenario = result.scenario
    shapes = ShapeCache(scenario)
    fig, canvas = _figure(6.4, 6.0, dpi)
    ax = fig.add_axes((0.11, 0.09, 0.86, 0.80))
    pos = np.asarray(result.positions, dtype=float)
    alive = np.asarray(result.alive, dtype=bool)
    radii = robot_radii(result)
    last = int(shape_indices(result)[-1])
    final_shape = shapes[last]

    for k in sorted({int(i) for i in shape_indices(result)} - {last}):  # earlier targets
        for line in boundary_lines(shapes[k]):
            ax.plot(line[:, 0], line[:, 1], color="0.6", lw=1.0, ls="--", zorder=1)
    for line in boundary_lines(final_shape):
        ax.plot(line[:, 0], line[:, 1], color="black", lw=1.6, zorder=2)
    _draw_world(ax, scenario)

    # With a schedule, the story of the final target starts at the last switch.
    idx = shape_indices(result)
    first = int(np.flatnonzero(idx != last)[-1]) + 1 if np.any(idx != last) else 0
    if trajectories:
        seg = pos[first:]
        stride = max(1, len(seg) // 5000)  # coarser sampling would alias oscillations
        paths = [p[np.isfinite(p).all(axis=1)] for p in seg[::stride].transpose(1, 0, 2)]
        paths = [
            np.vstack([p, pos[-1, i][None]]) if alive[-1, i] else p for i, p in enumerate(paths)
        ]
        lw = 0.7 if result.n_robots <= 200 else 0.35
        ax.add_collection(
            LineCollection([p for p in paths if len(p) > 1], colors="0.35", linewidths=lw, zorder=3)
        )
    start = pos[first][np.isfinite(pos[first]).all(axis=1)]
    ms = 5.0 if result.n_robots <= 200 else 2.5
    ax.plot(start[:, 0], start[:, 1], "x", color="black", ms=ms, mew=0.9, zorder=4)

    end_ok = alive[-1] & np.isfinite(pos[-1]).all(axis=1)
    q = pos[-1][end_ok]
    on = (
        boundary_distance(final_shape, q) <= scenario.metrics.tolerance
        if len(q)
        else np.zeros(0, bool)
    )
    colours = np.where(on[:, None], _BLUE, _ORANGE)
    delta = ring_radius(scenario)
    if delta > 0 and len(q):
        ax.add_collection(
            EllipseCollection(
                np.full(len(q), 2 * delta),
                np.full(len(q), 2 * delta),
                np.zeros(len(q)),
                units="xy",
                offsets=q,
                offset_transform=ax.transData,
                facecolors="none",
                edgecolors="0.55",
                linewidths=0.5,
                zorder=5,
            )
        )
    if len(q):
        d = 2 * radii[end_ok]
        ax.add_collection(
            EllipseCollection(
                d,
                d,
                np.zeros(len(q)),
                units="xy",
                offsets=q,
                offset_transform=ax.transData,
                facecolors=colours,
                edgecolors="black",
                linewidths=0.4,
                zorder=6,
            )
        )

    x0, y0, x1, y1 = fit_view(scene_bounds(result, shapes), 640, 600, margin=0.03).box
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.tick_params(labelsize=8)
    handles = [
        Line2D(
            [],
            [],
            ls="none",
            marker="x",
            color="black",
            label="start" if first == 0 else f"at switch, t = {result.times[first]:.3g} s",
        ),
        Line2D([], [], color="0.35", lw=0.8, label="trajectory"),
        Line2D([], [], ls="none", marker="o", mfc=_BLUE, mec="black", label="on ∂S"),
        Line2D([], [], ls="none", marker="o", mfc=_ORANGE, mec="black", label="off ∂S"),
        Line2D([], [], color="black", lw=1.6, label="∂S"),
    ]
    if delta > 0:
        has_delta = any(ix.kind == "repulsion" for ix in scenario.control.interactions)
        label = f"δ = {delta:g} m" if has_delta else f"sensing {delta:g} m"
        ring = Line2D([], [], ls="none", marker="o", mfc="none", mec="0.55", ms=10, label=label)
        handles.insert(4, ring)
    fig.legend(
        handles=handles,
        loc="upper right",
        bbox_to_anchor=(0.985, 0.995),
        fontsize=7,
        ncols=3,
        frameon=False,
    )
    n_on, n_end = int(on.sum()), int(end_ok.sum())
    err = result.metrics.get("boundary_error_max")
    if err is None and len(q):
        err = float(boundary_distance(final_shape, q).max())
    sub = f"t = {result.times[-1]:.1f} s   on ∂S {n_on}/{n_end}"
    if err is not None:
        sub += f"   max ∂S error {err:.3g} m"
    if result.status != "completed":
        sub += f"   [{result.status}]"
    fig.suptitle(scenario.name, x=0.11, ha="left", y=0.975, fontsize=11, weight="bold")
    fig.text(0.11, 0.915, sub, fontsize=8.5, color="0.25")
    return _save(fig, canvas, path)


def render_metrics(
    result,  # noqa: ANN001 - Result
    path: str | os.PathLike[str],
    *,
    dpi: float = 100.0,
) -> Path:
    """Plot φ_S, E, boundary error and minimum separation over time; save as PNG.

    Series come from `result.series` (`phi_S`, `energy`, `boundary_error_max`,
    `boundary_error_mean`, `min_distance`); φ_S and the boundary errors are recomputed from
    positions and the targets when missing. Log scales where the values span decades;
    dashed vertical lines mark target switches, dotted ones events.

    Args:
        result: the run (only read).
        path: output .png.
        dpi: resolution; the figure is 9 × 6 in.

    Returns:
        The path written.
    """
    scenario = result.scenario
    t = np.asarray(result.times, dtype=float)
    series = dict(result.series or {})
    _fill_missing(result, series)
    fig, canvas = _figure(9.0, 6.0, dpi)
    axes = fig.subplots(2, 2, sharex=True)
    tol = scenario.metrics.tolerance
    r = robot_radii(result)
    contact = 2 * float(np.min(r)) if len(r) else None

    panels = [
        (axes[0, 0], "shape discrepancy φ_S", "φ_S (m²)", [("phi_S", "φ_S", "C0")], None),
        (axes[0, 1], "energy E (eq. 8)", "E", [("energy", "E", "C2")], None),
        (
            axes[1, 0],
            "distance to ∂S",
            "m",
            [("boundary_error_max", "max", "C3"), ("boundary_error_mean", "mean", "C1")],
            (tol, f"tolerance {tol:g} m"),
        ),
        (
            axes[1, 1],
            "minimum separation",
            "m",
            [("min_distance", "min ‖q_i − q_j‖", "C4")],
            (contact, f"contact 2r = {contact:g} m") if contact else None,
        ),
    ]
    for ax, title, ylabel, lines, ref in panels:
        ax.set_title(title, fontsize=10)
        ax.set_ylabel(ylabel)
        drawn = []
        for key, label, colour in lines:
            y = series.get(key)
            if y is None or len(y) != len(t):
                continue
            y = np.asarray(y, dtype=float)
            ax.plot(t, y, color=colour, lw=1.3, label=label)
            drawn.append(y)
        if ref is not None:
            ax.axhline(ref[0], color="0.4", lw=0.9, ls=":", label=ref[1])
        if not drawn:
            ax.text(0.5, 0.5, "not recorded", transform=ax.transAxes, ha="center", color="0.5")
            continue
        if _wants_log(np.concatenate(drawn)) and ax is not axes[1, 1]:
            ax.set_yscale("log")
        if len(lines) > 1 or ref is not None:
            ax.legend(fontsize=8, loc="best")
        ax.grid(alpha=0.3, which="both")
    _mark_changes(axes.ravel(), result, t)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    fig.suptitle(f"{scenario.name}: metrics", fontsize=11)
    fig.tight_layout()
    return _save(fig, canvas, path)


def _wants_log(y: np.ndarray) -> bool:
    """True when the positive, finite values span more than two decades."""
    y = y[np.isfinite(y)]
    if y.size == 0 or np.any(y <= 0):
        return False
    return float(y.max() / y.min()) > 100.0


def _fill_missing(result, series: dict[str, np.ndarray]) -> None:  # noqa: ANN001
    """Recompute φ_S and the boundary errors from positions when the engine did not save them."""
    need = [k for k in ("phi_S", "boundary_error_max", "boundary_error_mean") if k not in series]
    if not need:
        return
    shapes = ShapeCache(result.scenario)
    idx = shape_indices(result)
    pos = np.asarray(result.positions, dtype=float)
    phi = np.full(len(pos), np.nan)
    emax = np.full(len(pos), np.nan)
    emean = np.full(len(pos), np.nan)
    for k in np.unique(idx):
        frames = np.flatnonzero(idx == k)
        q = pos[frames].reshape(-1, 2)
        ok = np.isfinite(q).all(axis=1)
        s = np.full(len(q), np.nan)
        e = np.full(len(q), np.nan)
        s[ok] = shapes[k].value(q[ok])
        e[ok] = boundary_distance(shapes[k], q[ok])
        s, e = s.reshape(len(frames), -1), e.reshape(len(frames), -1)
        phi[frames] = np.nansum(s**2, axis=1)
        emax[frames] = np.nanmax(e, axis=1)
        emean[frames] = np.nanmean(e, axis=1)
    for key, value in (
        ("phi_S", phi),
        ("boundary_error_max", emax),
        ("boundary_error_mean", emean),
    ):
        series.setdefault(key, value)


def _mark_changes(axes, result, t: np.ndarray) -> None:  # noqa: ANN001
    idx = shape_indices(result)
    switches = t[1:][np.diff(idx) != 0]
    events = [(float(e.at), e.kind.replace("_", " ")) for e in result.scenario.events]
    for n, ax in enumerate(axes):
        for x in switches:
            ax.axvline(x, color="0.3", lw=0.8, ls="--")
        for x, kind in events:
            ax.axvline(x, color="0.5", lw=0.8, ls=":")
            if n == 0:
                ax.annotate(
                    kind,
                    (x, 1.0),
                    xycoords=("data", "axes fraction"),
                    xytext=(2, -2),
                    textcoords="offset points",
                    va="top",
                    fontsize=7,
                    color="0.35",
                )


def _draw_world(ax, scenario) -> None:  # noqa: ANN001 - Axes, Scenario
    """Obstacles and arena walls in grey."""
    import matplotlib.patches as mpatches

    if scenario.arena is not None:
        x0, y0, x1, y1 = scenario.arena.box
        th = scenario.arena.thickness
        ax.add_patch(
            mpatches.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="0.35", lw=1.5, zorder=1)
        )
        ax.add_patch(
            mpatches.Rectangle(
                (x0 - th, y0 - th),
                x1 - x0 + 2 * th,
                y1 - y0 + 2 * th,
                fill=False,
                ec="0.35",
                lw=1.5,
            )
        )
    for ob in scenario.obstacles:
        kw = dict(fc="0.6", ec="0.3", lw=0.8, zorder=1)
        match ob.kind:
            case "box":
                w, h = ob.size
                c, s = np.cos(ob.angle), np.sin(ob.angle)
                corners = np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) * 0.5
                pts = corners @ np.array([[c, s], [-s, c]]) + np.asarray(ob.center)
                ax.add_patch(mpatches.Polygon(pts, closed=True, **kw))
            case "circle":
                ax.add_patch(mpatches.Circle(ob.center, ob.radius, **kw))
            case "segment":
                (ax_, ay), (bx, by) = ob.a, ob.b
                ax.plot([ax_, bx], [ay, by], color="0.45", lw=2.0, solid_capstyle="round", zorder=1)
            case _:
                from scipy.spatial import ConvexHull

                pts = np.asarray(ob.points, dtype=float)
                ax.add_patch(mpatches.Polygon(pts[ConvexHull(pts).vertices], closed=True, **kw))


def _save(fig, canvas, path: str | os.PathLike[str]) -> Path:  # noqa: ANN001
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.stem}.partial.png")
    canvas.print_png(str(tmp))
    os.replace(tmp, out)
    return out
