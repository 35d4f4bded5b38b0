"""Did a swept factor change anything? A general test on the runs, not a list of special cases.

Runs are compared in matched groups: the same seed and the same values of every other swept
key, one run per level of the factor. In a group the factor

* changed nothing when every level gave the identical run (same trajectory fingerprint, or
  the same final metrics for rows without one);
* had no measurable effect when success agrees and every metric of EFFECT_METRICS agrees
  to RTOL (relative) across the levels;
* acted otherwise.

`describe` turns that into one sentence for summary.md and the atlas, with the reason where
the runs show one: a counter of EXPLAINERS (contacts, clipped pairs, kicks, ...) that is 0 in
every run where the factor did nothing, but not in every run where it acted ("0 contacts in
every run" for a contact friction that never meets a contact).
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = ["EFFECT_METRICS", "EXPLAINERS", "RTOL", "Effect", "describe", "factor_effect"]

EFFECT_METRICS = (
    "boundary_error_max",
    "boundary_error_mean",
    "min_separation",
    "converged_time",
    "spacing_cv",
    "coverage",
    "energy_final",
    "contacts",
)
"""Final metrics two runs must share to be indistinguishable."""

RTOL = 1e-3
"""Relative agreement below which two metric values are indistinguishable."""

EXPLAINERS = (
    ("contacts", "contacts"),
    ("contacts_robot_robot", "robot-robot contacts"),
    ("contacts_robot_obstacle", "robot-obstacle contacts"),
    ("max_penetration", "overlap"),
    ("repulsion_clips", "clipped repulsion pairs"),
    ("proximity_clips", "clipped proximity edges"),
    ("obstacle_clips", "clipped obstacle distances"),
    ("exploration_kicks", "exploration kicks"),
)
"""Counters that explain a factor doing nothing when they are 0 (metric, words)."""

_CONTACT_KEY = re.compile(r"(?:^|\.)(?:friction|elasticity|collisions)$")
"""Keys that act through contacts: a body's or an obstacle's friction and elasticity, or
collisions on or off (not `floor_friction`, nor a diff-drive's `wheel_friction`)."""


def _contact(key: str) -> bool:
    return _CONTACT_KEY.search(key) is not None


_EXPLAINS: dict[str, Callable[[str], bool]] = {
    "contacts": _contact,
    "contacts_robot_robot": _contact,
    "contacts_robot_obstacle": _contact,
    "max_penetration": _contact,
    "repulsion_clips": lambda k: k.startswith("control."),
    "proximity_clips": lambda k: k.startswith("control."),
    "obstacle_clips": lambda k: k.startswith(("control.", "obstacles", "arena")),
    "exploration_kicks": lambda k: k.startswith("control."),
}


def explains(metric: str, key: str) -> bool:
    """Whether a zero `metric` can explain why the factor `key` did nothing.

    A `key` that is not a dotted scenario key (a label, or '') is explained by any.
    """
    if not re.fullmatch(r"[a-z_][a-z0-9_]*(?:\.[A-Za-z0-9_-]+)*", key):
        return True
    return bool(_EXPLAINS.get(metric, lambda _: True)(key))


_VOLATILE = {"run_id", "seed", "wall_time", "task_time", "traceback", "warnings", "host"}


@dataclass(frozen=True, slots=True)
class Effect:
    """What a factor did over matched groups of runs.

    Attributes:
        groups: matched groups with at least two levels.
        identical: groups where every level gave the identical run.
        negligible: further groups where the metrics agree to RTOL.
        idle: rows of the groups where the factor did nothing (identical or negligible).
        active: rows of the other groups.
    """

    groups: int
    identical: int
    negligible: int
    idle: list[dict[str, Any]]
    active: list[dict[str, Any]]

    @property
    def none(self) -> bool:
        """True when the factor did nothing in any group (and there was a group)."""
        return self.groups > 0 and self.identical + self.negligible == self.groups

    @property
    def partial(self) -> bool:
        """True when it did nothing in some groups but acted in others."""
        return 0 < self.identical + self.negligible < self.groups


def _outcome(row: dict[str, Any], key: str) -> str:
    if row.get("fingerprint"):
        return str(row["fingerprint"])
    return json.dumps(
        {k: v for k, v in row.items() if k not in _VOLATILE and k != key},
        sort_keys=True,
        default=str,
    )


def _close(a: Any, b: Any) -> bool:
    fa = isinstance(a, int | float) and not isinstance(a, bool) and math.isfinite(a)
    fb = isinstance(b, int | float) and not isinstance(b, bool) and math.isfinite(b)
    if not (fa and fb):
        return (a is None or not fa) and (b is None or not fb)
    return abs(a - b) <= RTOL * max(abs(a), abs(b)) + 1e-12


def _indistinguishable(rows: Sequence[dict[str, Any]]) -> bool:
    first = rows[0]
    return all(
        bool(r.get("success")) == bool(first.get("success"))
        and r.get("status") == first.get("status")
        and all(_close(r.get(m), first.get(m)) for m in EFFECT_METRICS)
        for r in rows[1:]
    )


def factor_effect(rows: Sequence[dict[str, Any]], key: str, others: Sequence[str] = ()) -> Effect:
    """Group rows by seed and the values of `others`; judge `key`'s effect in each group.

    Rows that did not run (status 'invalid') are left out.
    """
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in rows:
        if r.get("status") == "invalid":
            continue
        cell = json.dumps([r.get("seed"), *(r.get(k) for k in others)], default=str)
        groups.setdefault(cell, []).append(r)
    n = identical = negligible = 0
    idle: list[dict[str, Any]] = []
    active: list[dict[str, Any]] = []
    for group in groups.values():
        levels = {json.dumps(r.get(key), sort_keys=True, default=str) for r in group}
        if len(levels) < 2:
            continue
        n += 1
        if len({_outcome(r, key) for r in group}) == 1:
            identical += 1
            idle += group
        elif _indistinguishable(group):
            negligible += 1
            idle += group
        else:
            active += group
    return Effect(n, identical, negligible, idle, active)


def _warned(effect: Effect, key: str) -> str:
    """A warning naming `key` that the idle runs gave (those off its default: most of them).

    A setting the loop accepts but ignores warns in every run that sets it; the runs at the
    default level do not, so at least half of the idle runs must carry a common warning.
    """
    leaf = key.rsplit(".", 1)[-1]
    said = [{str(w) for w in r.get("warnings") or () if leaf in str(w)} for r in effect.idle]
    said = [s for s in said if s]
    if not said or 2 * len(said) < len(effect.idle):
        return ""
    text = min(min(said, key=len), key=len).split(":", 1)
    clause = (text[1] if len(text) > 1 else text[0]).split("(")[0].split(":")[0].strip(" .,")
    return "the runs warned: " + clause


def _reason(effect: Effect, key: str = "") -> str:
    """Why the idle groups changed nothing, where the runs say: a warning, or a 0 counter."""
    warned = _warned(effect, key) if key else ""
    if warned:
        return warned
    for metric, words in EXPLAINERS:
        if not explains(metric, key):
            continue
        idle = [r.get(metric) for r in effect.idle]
        if not idle or any(v not in (0, 0.0) for v in idle):
            continue
        if effect.active and all(r.get(metric) in (0, 0.0) for r in effect.active):
            continue  # zero everywhere: it does not tell the idle groups apart
        where = "every run" if not effect.active else "every run where it did nothing"
        return f"0 {words} in {where}"
    return ""


def _where_active(effect: Effect, others: Sequence[str]) -> str:
    """'; it acted only where k = a, b' when one other key separates active from idle groups."""
    for k in others:
        act = {json.dumps(r.get(k), default=str) for r in effect.active}
        idle = {json.dumps(r.get(k), default=str) for r in effect.idle}
        if act and not act & idle:
            vals = sorted({r.get(k) for r in effect.active}, key=lambda v: (str(type(v)), v))
            return f"; it acted only where {k} = {', '.join(_short(v) for v in vals)}"
    return ""


def _short(v: Any) -> str:
    return f"{v:.4g}" if isinstance(v, float) else json.dumps(v) if isinstance(v, dict) else str(v)


def describe(label: str, effect: Effect, others: Sequence[str] = (), key: str = "") -> str | None:
    """One sentence when `label` did nothing somewhere; None when it acted in every group.

    `others`: the other swept keys (to say where the factor acted, when one key tells);
    `key`: the factor's scenario key (warnings of the runs that name it explain it).
    """
    if effect.groups == 0 or not (effect.none or effect.partial):
        return None
    reason = _reason(effect, key or label)
    how = (
        "identical runs at every value"
        if effect.identical == effect.groups
        else "indistinguishable metrics at every value"
    )
    if effect.none:
        return f"{label} had no effect: {how}" + (f" ({reason})" if reason else "") + "."
    idle = effect.identical + effect.negligible
    return (
        f"{label} had no effect in {idle} of {effect.groups} matched groups of runs "
        f"(same seed and other parameters{'; ' + reason if reason else ''})"
        + _where_active(effect, others)
        + "."
    )
