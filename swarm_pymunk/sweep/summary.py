"""summary.md and figures of a finished sweep (matplotlib Agg, no pyplot state).

Per swept parameter: success rate and median [IQR] of the main metrics per value (sampled
or many-valued parameters are binned into quantiles), one figure each; per pair of swept
parameters a heat map of the success rate; the best and worst runs by boundary_error_max.

Replicates that are copies: runs of one parameter cell whose trajectories are identical
(same `fingerprint`, or the same metrics for rows without one) although their seeds differ
— nothing in the scenario draws from the seed — are counted once, and summary.md says how
many distinct runs there are, so that n and the quantiles are not inflated by copies.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.sweep.effects import describe, factor_effect

__all__ = [
    "MAIN_METRICS",
    "distinct_runs",
    "effect_notes",
    "group_rows",
    "pick_best_worst",
    "ran_rows",
    "write_summary",
]

MAIN_METRICS = ("boundary_error_max", "min_separation", "converged_time", "contacts", "coverage")
"""Metrics summarised per parameter value."""

MAX_LEVELS = 8
"""A numeric parameter with more distinct values than this is binned into BINS quantile bins."""
BINS = 5


def _finite(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def pick_best_worst(
    rows: list[dict[str, Any]],
) -> tuple[dict[str, Any] | None, dict[str, Any] | None]:
    """Best: the successful run with the lowest boundary_error_max; worst: the highest of all."""
    scored = [r for r in rows if _finite(r.get("boundary_error_max"))]
    good = [r for r in scored if r.get("success")]
    best = min(good, key=lambda r: r["boundary_error_max"]) if good else None
    worst = max(scored, key=lambda r: r["boundary_error_max"]) if scored else None
    return best, worst


def _label(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, dict | list):
        return json.dumps(v, separators=(",", ":"))
    return str(v)


def group_rows(rows: list[dict[str, Any]], key: str) -> list[tuple[str, list[dict[str, Any]]]]:
    """Rows grouped by the value of `key`, in value order: (label, rows) per level.

    Numeric parameters with more than MAX_LEVELS distinct values (sampled ones) are cut
    into BINS quantile bins labelled `low–high`.
    """
    values = [r.get(key) for r in rows]
    numeric = all(_finite(v) for v in values)
    levels = sorted(set(values)) if numeric else list(dict.fromkeys(map(_label, values)))
    if not numeric:
        return [(lv, [r for r in rows if _label(r.get(key)) == lv]) for lv in levels]
    if len(levels) <= MAX_LEVELS:
        return [(_label(lv), [r for r in rows if r.get(key) == lv]) for lv in levels]
    edges = np.quantile(np.asarray(values, dtype=float), np.linspace(0, 1, BINS + 1))
    out = []
    for i in range(BINS):
        lo, hi = edges[i], edges[i + 1]
        inside = [r for r in rows if lo <= r[key] < hi or (i == BINS - 1 and r[key] == hi)]
        if inside:
            out.append((f"{lo:.3g}–{hi:.3g}", inside))
    return out


def _stats(rows: list[dict[str, Any]], metric: str) -> tuple[float, float, float, int]:
    """(median, q1, q3, count) of the finite values of `metric` (NaNs when none)."""
    v = np.array([r[metric] for r in rows if _finite(r.get(metric))], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan, math.nan, 0
    q1, med, q3 = np.quantile(v, [0.25, 0.5, 0.75])
    return float(med), float(q1), float(q3), len(v)


def _rate(rows: list[dict[str, Any]]) -> float:
    return sum(bool(r.get("success")) for r in rows) / len(rows) if rows else math.nan


def _fmt(med: float, q1: float, q3: float, n: int, total: int) -> str:
    if n == 0:
        return "–"
    text = f"{med:.3g} [{q1:.3g}, {q3:.3g}]"
    return text if n == total else f"{text} (n={n})"


def _slug(key: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "-", key).strip("-")


def _figure(width: float, height: float, *, constrained: bool = True) -> Any:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained" if constrained else None)
    FigureCanvasAgg(fig)
    return fig


def _parameter_figure(path: Path, key: str, groups: list[tuple[str, list[dict[str, Any]]]]) -> None:
    """Success rate and the main metrics per value: 2 × 3 panels, 1430 × 770 px."""
    # A fixed layout: the constrained solver doubles the cost of this, the largest figure.
    fig = _figure(13, 7, constrained=False)
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.12, top=0.93, wspace=0.28, hspace=0.5)
    axes = fig.subplots(2, 3).ravel()
    x = np.arange(len(groups))
    labels = [g for g, _ in groups]
    axes[0].plot(x, [_rate(rs) for _, rs in groups], "o-")
    axes[0].set_ylim(-0.05, 1.05)
    axes[0].set_title("success rate", fontsize=12)
    for ax, metric in zip(axes[1:], MAIN_METRICS, strict=True):
        st = [_stats(rs, metric) for _, rs in groups]
        med = np.array([s[0] for s in st])
        lo = med - np.array([s[1] for s in st])
        hi = np.array([s[2] for s in st]) - med
        ax.errorbar(x, med, yerr=[lo, hi], fmt="o-", capsize=3)
        if not np.isfinite(med).any():
            ax.text(0.5, 0.5, "no run has it", transform=ax.transAxes, ha="center", color="0.4")
            ax.set_yticks([])
        q1 = np.array([s[1] for s in st])
        finite = q1[np.isfinite(q1)]
        if len(finite) and finite.min() > 0 and np.nanmax(med + hi) / finite.min() > 100:
            ax.set_yscale("log")  # blow-ups next to converged runs span decades
        ax.set_title(f"{metric} (median, IQR)", fontsize=12)
    for ax in axes:
        ax.set_xticks(x, labels, rotation=30 if len(groups) > 4 else 0, fontsize=10)
        ax.tick_params(axis="y", labelsize=10)
        ax.set_xlabel(key, fontsize=10)
        ax.grid(alpha=0.3)
    fig.savefig(path, dpi=110)


def _heatmap(path: Path, rows: list[dict[str, Any]], a: str, b: str) -> None:
    ga, gb = group_rows(rows, a), group_rows(rows, b)
    ids_a = [{r["run_id"] for r in rs} for _, rs in ga]
    rate = np.full((len(gb), len(ga)), np.nan)
    for j, (_, rs_b) in enumerate(gb):
        for i, ids in enumerate(ids_a):
            cell = [r for r in rs_b if r["run_id"] in ids]
            if cell:
                rate[j, i] = _rate(cell)
    # at least 7 × 5 in at 130 dpi (910 × 650 px): cell labels at 11 pt read at any grid size
    fig = _figure(max(7.0, 1.6 + 1.0 * len(ga)), max(5.0, 1.4 + 0.7 * len(gb)))
    ax = fig.subplots()
    im = ax.imshow(rate, origin="lower", vmin=0, vmax=1, cmap="viridis", aspect="auto")
    for j in range(len(gb)):
        for i in range(len(ga)):
            if np.isfinite(rate[j, i]):
                ax.text(
                    i,
                    j,
                    f"{rate[j, i]:.2f}",
                    ha="center",
                    va="center",
                    color="w" if rate[j, i] < 0.6 else "k",
                    fontsize=11,
                )
    ax.set_xticks(
        range(len(ga)), [g for g, _ in ga], fontsize=10, rotation=30 if len(ga) > 5 else 0
    )
    ax.set_yticks(range(len(gb)), [g for g, _ in gb], fontsize=10)
    ax.set_xlabel(a, fontsize=11)
    ax.set_ylabel(b, fontsize=11)
    ax.set_title("success rate", fontsize=12)
    fig.colorbar(im, ax=ax)
    fig.savefig(path, dpi=130)


def _run_line(row: dict[str, Any], param_keys: list[str], videos: dict[str, str]) -> str:
    params = ", ".join(f"{k} = {_label(row.get(k))}" for k in param_keys)
    text = (
        f"`{row['run_id']}` (seed {row.get('seed')}{', ' + params if params else ''}): "
        f"boundary_error_max {row['boundary_error_max']:.3g}, status {row.get('status')}"
    )
    video = videos.get(row["run_id"])
    if video:
        text += f" — {video}" if video.startswith("(") else f" — [video]({video})"
    return text


def _outcome(row: dict[str, Any]) -> str:
    """What identifies a run's outcome: its trajectory fingerprint, else its final metrics."""
    if row.get("fingerprint"):
        return str(row["fingerprint"])
    volatile = {"run_id", "seed", "wall_time", "task_time", "traceback", "warnings", "host"}
    return json.dumps(
        {k: v for k, v in row.items() if k not in volatile}, sort_keys=True, default=str
    )


def distinct_runs(
    rows: list[dict[str, Any]], param_keys: list[str]
) -> tuple[list[dict[str, Any]], int]:
    """Rows with copies removed, and the number of parameter cells that had copies.

    A copy: a row with the same swept values and the same outcome as an earlier one (another
    seed that changed nothing).
    """
    cells: dict[str, set[str]] = {}
    kept: list[dict[str, Any]] = []
    copied: set[str] = set()
    for r in rows:
        cell = json.dumps([r.get(k) for k in param_keys], default=str)
        seen = cells.setdefault(cell, set())
        outcome = _outcome(r)
        if outcome in seen:
            copied.add(cell)
            continue
        seen.add(outcome)
        kept.append(r)
    return kept, len(copied)


def _header(
    title: str, rows: list[dict[str, Any]], total: int, param_keys: list[str]
) -> tuple[list[str], list[dict[str, Any]]]:
    """The opening lines, and the distinct runs that were simulated (what the tables count)."""
    n = len(rows)
    lines = [f"# Sweep {title}", ""]
    if not n:
        return lines + [f"0 of {total} runs finished."], []
    statuses: dict[str, int] = {}
    for r in rows:
        statuses[str(r.get("status"))] = statuses.get(str(r.get("status")), 0) + 1
    ok = sum(bool(r.get("success")) for r in rows)
    # Combinations the scenario rejected never ran: they are listed, not counted in rates.
    ran = [r for r in rows if r.get("status") != "invalid"]
    incomplete = "" if n == total else " (incomplete: run the sweep again to resume)"
    invalid = f" ({n - len(ran)} invalid, not run)" if len(ran) < n else ""
    rate = f" ({ok / len(ran):.0%})" if ran else ""
    lines.append(
        f"{n} of {total} runs finished{incomplete}; {ok} of {len(ran)} succeeded{rate}{invalid}."
    )
    lines.append("Status: " + ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())) + ".")
    distinct, cells = distinct_runs(ran, param_keys)
    if len(distinct) < len(ran):
        lines.append(
            f"**Replicates that are copies:** {len(distinct)} distinct runs of {len(ran)}: in "
            f"{cells} parameter cell(s) different seeds gave identical runs (nothing there "
            "draws from the seed: fixed start, no noise, dropout or spread). The tables count "
            "each distinct run once; draw the start from the seed (e.g. robots.start.jitter) "
            "for real replicates."
        )
    return lines, distinct


def ran_rows(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The rows that were simulated (not the combinations the scenario rejected)."""
    return [r for r in rows if r.get("status") != "invalid"]


def effect_notes(rows: list[dict[str, Any]], param_keys: list[str]) -> dict[str, str]:
    """Swept key -> a sentence when it did nothing in some matched groups (`sweep.effects`)."""
    notes = {}
    for key in param_keys:
        others = [k for k in param_keys if k != key]
        note = describe(key, factor_effect(rows, key, others), others)
        if note:
            notes[key] = note
    return notes


def _effect_lines(rows: list[dict[str, Any]], param_keys: list[str]) -> list[str]:
    notes = effect_notes(rows, param_keys)
    if not notes:
        return []
    return ["## Parameters that did not act", ""] + [f"- **{n}**" for n in notes.values()] + [""]


def _parameter_sections(
    out_dir: Path, ran: list[dict[str, Any]], param_keys: list[str]
) -> list[str]:
    """Per parameter: a table of success and metrics per value, and its figure."""
    lines: list[str] = []
    for key in param_keys:
        groups = group_rows(ran, key) if ran else []
        if not groups:
            continue
        lines += [
            f"## {key}",
            "",
            "| " + " | ".join([key, "runs", "success", *MAIN_METRICS]) + " |",
            "|" + "---|" * (3 + len(MAIN_METRICS)),
        ]
        for label, rs in groups:
            cells = [label, str(len(rs)), f"{_rate(rs):.0%}"]
            cells += [_fmt(*_stats(rs, m), len(rs)) for m in MAIN_METRICS]
            lines.append("| " + " | ".join(cells) + " |")
        png = out_dir / f"param-{_slug(key)}.png"
        _parameter_figure(png, key, groups)
        lines += ["", f"![{key}]({png.name})", ""]
    if len(param_keys) >= 2 and ran:
        lines += ["## Success rate by pairs of parameters", ""]
        for i, a in enumerate(param_keys):
            for b in param_keys[i + 1 :]:
                png = out_dir / f"heatmap-{_slug(a)}--{_slug(b)}.png"
                _heatmap(png, ran, a, b)
                lines += [f"![{a} × {b}]({png.name})", ""]
    return lines


def _runs_section(
    rows: list[dict[str, Any]],
    param_keys: list[str],
    best: dict[str, Any] | None,
    worst: dict[str, Any] | None,
    videos: dict[str, str],
) -> list[str]:
    """Best and worst runs, and the runs that did not complete."""
    lines = ["## Best and worst runs", ""]
    lines.append(
        "- best (lowest boundary_error_max among successful runs): "
        + (_run_line(best, param_keys, videos) if best else "none succeeded")
    )
    lines.append(
        "- worst (highest boundary_error_max of all runs): "
        + (_run_line(worst, param_keys, videos) if worst else "no run has the metric")
    )
    errors = [r for r in rows if r.get("status") != "completed"]
    if errors:
        lines += ["", "## Runs that did not complete", ""]
        for r in errors[:20]:
            params = ", ".join(f"{k} = {_label(r.get(k))}" for k in param_keys)
            lines.append(
                f"- `{r['run_id']}` (seed {r.get('seed')}, {params}): {r.get('status')}: "
                f"{r.get('error') or r.get('reason')}"
            )
        if len(errors) > 20:
            lines.append(f"- … and {len(errors) - 20} more (see results.csv)")
    return lines


def write_summary(
    out_dir: Path,
    rows: list[dict[str, Any]],
    param_keys: list[str],
    *,
    title: str,
    total: int,
    best: dict[str, Any] | None,
    worst: dict[str, Any] | None,
    videos: dict[str, str] | None = None,
) -> Path:
    """Write summary.md and its PNGs into out_dir; return the summary path."""
    lines, distinct = _header(title, rows, total, param_keys)
    lines += [
        "",
        "Table: `results.csv` (one row per run). Medians with [25 %, 75 %] quantiles;",
        "(n=k) when only k runs of the group have the metric (e.g. converged).",
        "",
    ]
    lines += _effect_lines(ran_rows(rows), param_keys)
    lines += _parameter_sections(out_dir, distinct, param_keys)
    lines += _runs_section(rows, param_keys, best, worst, videos or {})
    path = out_dir / "summary.md"
    path.write_text("\n".join(lines).rstrip() + "\n")
    return path
