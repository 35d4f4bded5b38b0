"""The atlas's generated sentences: one per factor, one per interaction grid.

"true mass: fails when > 2.1 kg (2.1 × nominal) at μ = 0.5" — each breaking point (see
`analysis`) with the nominal of the factor it interacts with most (or of contact friction);
"holds over 0-4" for a factor that acted but never broke; the no-effect sentence of
`sweep.effects` for one that did nothing.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from swarm_pymunk.atlas.analysis import Level, breaking_points

if TYPE_CHECKING:
    from swarm_pymunk.atlas.design import Factor
    from swarm_pymunk.atlas.records import AtlasResult, FactorResult, Grid

__all__ = ["factor_sentence", "findings", "grid_sentence", "short"]


def short(f: Factor) -> str:
    """The factor's label without its unit."""
    return f.label.split(" (")[0]


def _value(f: Factor, v: float) -> str:
    unit = f.label.rsplit("(", 1)[1].rstrip(")") if "(" in f.label else ""
    unit = "" if not unit or unit in ("collisions on", "control ticks") else f" {unit}"
    text = f"{v:.3g}{unit}"
    if f.scale:
        text += f" ({v / f.scale:.2g} × nominal)"
    return text


def _context(f: Factor, result: AtlasResult) -> str:
    """' at μ = 0.5': the nominal of the factor `f` interacts with most, or of friction.

    Contact friction is named only where it is in play at the nominal: it acted on its
    ladder, and its ladder did not have to switch collisions on (ideal points have none).
    """
    partner = None
    for p in result.pairs:
        if p.interaction > 0 and f.name in (p.a.name, p.b.name):
            partner = p.b if p.a.name == f.name else p.a
            break
    if partner is None:
        partner = next(
            (
                fr.factor
                for fr in result.factors
                if fr.factor.name == "friction" and not fr.no_effect and not fr.factor.context
            ),
            None,
        )
    if partner is None or partner.name == f.name:
        return ""
    return f" at {short(partner)} = {partner.level_name(partner.nominal)}"


def factor_sentence(fr: FactorResult, result: AtlasResult) -> str:
    """One sentence on a factor's ladder."""
    f, levels = fr.factor, fr.levels
    nominal = levels[f.nominal_index]
    if nominal.rate < 0.5:
        return (
            f"{short(f)}: the scenario fails as given ({nominal.rate:.0%} of its nominal runs "
            "succeed), so no breaking point is defined"
        )
    if fr.no_effect and "had no effect:" in fr.no_effect:
        return fr.no_effect.rstrip(".")
    if not f.numeric:
        bad = [lv for lv in levels if lv.rate < 0.5]
        if not bad:
            return (
                f"{short(f)}: every level tried succeeds ({', '.join(map(f.level_name, f.levels))})"
            )
        return f"{short(f)}: fails with " + ", ".join(
            f"{f.level_name(lv.value)} ({lv.rate:.0%} succeed)" for lv in bad
        )
    parts = [
        f"fails when {'>' if b.side == 'above' else '<'} {_value(f, b.value)}" for b in fr.breaks
    ]
    if parts:
        text = f"{short(f)}: " + " or ".join(parts) + _context(f, result)
    else:
        lo, hi = f.level_name(f.levels[0]), f.level_name(f.levels[-1])
        text = f"{short(f)}: holds over its whole range, {lo} to {hi}"
        conv = [lv.converged for lv in levels if math.isfinite(lv.converged)]
        if conv and max(conv) > 1.2 * min(conv):
            text += f" (convergence time {min(conv):.3g}–{max(conv):.3g} s)"
    if fr.no_effect:
        text += f"; {fr.no_effect[0].lower()}{fr.no_effect[1:].rstrip('.')}"
    return text


def _row_breaks(grid: Grid, j: int) -> list[Any]:
    levels = [
        Level(v, 1, r, math.nan, math.nan, math.nan)
        for v, r in zip(grid.a.levels, grid.rates[j], strict=True)
    ]
    return breaking_points(grid.a, levels)


def grid_sentence(grid: Grid) -> str:
    """Where b moves a's breaking point the most, or that the pair fails together."""
    a, b = grid.a, grid.b
    jn = b.nominal_index
    base = [br for br in _row_breaks(grid, jn) if br.side == "above"]
    best: tuple[float, str] | None = None
    for j, vb in enumerate(b.levels):
        if j == jn:
            continue
        row = grid.rates[j]
        if not row[a.nominal_index] >= 0.5:  # b alone fails there: nothing to shift
            continue
        above = [br for br in _row_breaks(grid, j) if br.side == "above"]
        if above and base:
            shift = base[0].position - above[0].position
            text = (
                f"at {short(b)} = {b.level_name(vb)} it fails when {short(a)} > "
                f"{_value(a, above[0].value)} (at nominal {short(b)}: > {_value(a, base[0].value)})"
            )
        elif above:
            shift, text = (
                math.inf,
                (
                    f"at {short(b)} = {b.level_name(vb)} it fails when {short(a)} > "
                    f"{_value(a, above[0].value)} (at nominal {short(b)} it holds)"
                ),
            )
        else:
            continue
        if shift > 0 and (best is None or shift > best[0]):
            best = (shift, text)
    if best is None:
        return f"{short(a)} × {short(b)}: no shift of the breaking point across the grid"
    return f"{short(a)} × {short(b)}: {best[1]}"


def findings(result: AtlasResult) -> list[str]:
    """Every sentence of the page, in order: the factors, the checks, then the grids.

    A factor with refined breaking points (`points`) is said by `cite.points_sentence`
    (estimate, interval, the mode that breaks first, the duration check) instead of the
    ladder's interpolation.
    """
    from swarm_pymunk.atlas.cite import check_sentence, points_sentence

    out = []
    for fr in result.factors:
        mine = [p for p in result.points if p.factor.name == fr.factor.name]
        refined = points_sentence(short(fr.factor), mine) if mine else None
        out.append(refined or factor_sentence(fr, result))
    alone = [p for p in result.points if p.factor.name == "ground_friction_alone"]
    if alone:
        out.append(points_sentence("floor friction without interactions", alone) or "")
    out += [check_sentence(c) for c in result.checks]
    out += [grid_sentence(g) for g in result.grids]
    return [s for s in out if s]
