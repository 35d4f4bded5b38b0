"""Pure expansion of a sweep spec into runs: `expand(spec) -> list[RunSpec]`.

Nothing is simulated here. Every combination is applied to the base scenario with
`load_scenario` up front, so a bad key or value is an error before any run starts.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import types
import typing
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pydantic import BaseModel

from swarm_pymunk.scenario import ScenarioError, dump_scenario, load_scenario
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.sweep.spec import Linspace, Logspace, Sample, SweepSpec, load_sweep

__all__ = [
    "SUBSTEPS_KEY",
    "RunSpec",
    "SweepWarning",
    "check_key",
    "expand",
    "parameter_values",
    "run_id_of",
    "sample_points",
]

SUBSTEPS_KEY = "control.substeps"
"""Sweep-only key: control.period = substeps × physics.dt of the same run (always valid)."""


class SweepWarning(UserWarning):
    """Something about a sweep that does not stop it (skipped combinations, scenario warnings)."""


@dataclass(frozen=True, slots=True)
class RunSpec:
    """One run of a sweep, fully resolved and self-contained (picklable).

    Attributes:
        run_id: sha256 hex prefix (16) of the package version and the resolved scenario.
        seed: the run's scenario seed.
        overrides: swept key -> value of this run (the table's parameter columns).
        scenario_yaml: the fully resolved scenario (seed and duration included); '' when the
            combination is invalid.
        version: swarm_pymunk version the run was expanded with (workers must match).
        error: why the combination is invalid (policy `invalid: record`), else ''.
    """

    run_id: str
    seed: int
    overrides: dict[str, Any] = field(hash=False)
    scenario_yaml: str
    version: str
    error: str = ""

    @property
    def invalid(self) -> bool:
        """True for a combination the scenario rejected (never simulated)."""
        return bool(self.error)


def _version() -> str:
    from swarm_pymunk import __version__

    return __version__


def run_id_of(scenario_yaml: str, version: str | None = None) -> str:
    """The run id: sha256 of version and resolved scenario text, first 16 hex digits."""
    text = f"swarm_pymunk {version or _version()}\n{scenario_yaml}"
    return hashlib.sha256(text.encode()).hexdigest()[:16]


# ---------------------------------------------------------------- values


def _clean(x: float) -> float:
    """Round away float noise (0.30000000000000004 -> 0.3): 12 significant digits."""
    return float(f"{x:.12g}")


def parameter_values(values: list[Any] | Linspace | Logspace) -> list[Any]:
    """The concrete values of one gridded key.

    linspace and logspace follow numpy (logspace is in decades: 10**a .. 10**b). A linspace
    between integers whose points are all integers yields ints (`[2, 8, 4]` -> 2, 4, 6, 8).
    """
    if isinstance(values, Linspace):
        a, b, n = values.linspace
        pts = [_clean(v) for v in np.linspace(a, b, n)]
        if float(a).is_integer() and float(b).is_integer() and all(p.is_integer() for p in pts):
            return [int(p) for p in pts]
        return pts
    if isinstance(values, Logspace):
        a, b, n = values.logspace
        return [_clean(v) for v in np.logspace(a, b, n)]
    return list(values)


def sample_points(sample: Sample) -> list[dict[str, float]]:
    """`sample.n` points in `sample.ranges`, reproducible from `sample.seed`.

    latin: for each key independently, the unit interval is cut into n strata and each
    stratum holds exactly one point (a random permutation pairs the strata across keys).
    """
    rng = np.random.default_rng(sample.seed)
    n = sample.n
    columns: dict[str, np.ndarray] = {}
    for key, (lo, hi) in sample.ranges.items():
        if sample.method == "latin":
            u = (rng.permutation(n) + rng.random(n)) / n
        else:
            u = rng.random(n)
        if key in sample.log:
            a, b = np.log10(lo), np.log10(hi)
            columns[key] = 10.0 ** (a + u * (b - a))
        else:
            columns[key] = lo + u * (hi - lo)
    return [{k: _clean(float(c[i])) for k, c in columns.items()} for i in range(n)]


# ---------------------------------------------------------------- keys


def _unwrap(annotation: Any) -> list[Any]:
    """The alternatives of an annotation (Annotated and unions flattened, None dropped)."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _unwrap(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType):
        return [a for arg in typing.get_args(annotation) for a in _unwrap(arg)]
    return [] if annotation is type(None) else [annotation]


def _kind(model: type[BaseModel]) -> Any:
    f = model.model_fields.get("kind")
    args = typing.get_args(f.annotation) if f is not None else ()
    return args[0] if args else None


def check_key(key: str, base: dict[str, Any]) -> None:
    """Raise ScenarioError unless `key` is a settable dotted path of the scenario schema.

    Args:
        key: dotted key with list indices, e.g. `control.interactions.0.range`.
        base: the resolved base scenario as plain data (selects tagged-union members by
            their `kind` and bounds list indices).
    """
    parts = key.split(".")
    alternatives: list[Any] = [Scenario]
    node: Any = base
    for depth, part in enumerate(parts):
        here = ".".join(parts[: depth + 1])
        models = [a for a in alternatives if isinstance(a, type) and issubclass(a, BaseModel)]
        if isinstance(node, dict) and "kind" in node and len(models) > 1:
            models = [m for m in models if _kind(m) == node["kind"]] or models
        lists = [a for a in alternatives if typing.get_origin(a) in (list, tuple)]
        dicts = [a for a in alternatives if typing.get_origin(a) is dict]
        if models:
            owners = [m for m in models if part in m.model_fields]
            if not owners:
                valid = sorted({f for m in models for f in m.model_fields})
                close = difflib.get_close_matches(part, valid, n=1, cutoff=0.5)
                hint = (
                    f"; did you mean '{close[0]}'?"
                    if close
                    else f"; valid keys: {', '.join(valid)}"
                )
                raise ScenarioError(here, f"not a key of the base scenario{hint}")
            alternatives = [a for m in owners for a in _unwrap(m.model_fields[part].annotation)]
            node = node.get(part) if isinstance(node, dict) else None
        elif lists:
            if not part.lstrip("-").isdigit():
                raise ScenarioError(here, f"expected a list index, got {part!r}")
            idx = int(part)
            length = len(node) if isinstance(node, list) else 0
            if not -length <= idx < length:
                raise ScenarioError(
                    here, f"list index out of range (the base scenario's list has {length})"
                )
            args = typing.get_args(lists[0])
            alternatives = _unwrap(args[0]) if args else [Any]
            node = node[idx]
        elif dicts:
            args = typing.get_args(dicts[0])
            alternatives = _unwrap(args[1]) if len(args) == 2 else [Any]
            node = node.get(part) if isinstance(node, dict) else None
        elif Any in alternatives:
            return
        else:
            parent = ".".join(parts[:depth]) or "<root>"
            raise ScenarioError(here, f"{parent} is a plain value: it has no key {part!r}")


# ---------------------------------------------------------------- expansion


def expand(spec: SweepSpec | dict[str, Any] | str) -> list[RunSpec]:
    """All runs of a sweep: grid × samples (× seeds, outermost), each validated.

    Args:
        spec: a SweepSpec, or a sweep file path / dict (loaded with `load_sweep`).

    Returns:
        RunSpecs in table order; invalid combinations are included only under
        `invalid: record` (with `error` set), and left out under `invalid: skip`.

    Raises:
        SweepError: a swept key that the base scenario does not have, an invalid combination
            (policy `error`), or two combinations that resolve to the same run.
    """
    spec = load_sweep(spec)
    version = _version()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            base_scenario = load_scenario(spec.base)
    except ScenarioError as exc:
        raise spec.error(
            "base", f"the base scenario is invalid: {exc}".replace("<root>: ", "")
        ) from None
    base_data = base_scenario.model_dump(mode="json")

    fixed: dict[str, Any] = dict(spec.overrides)
    if spec.duration is not None:
        fixed["duration"] = spec.duration
    for where, keys in (
        ("overrides", spec.overrides),
        ("parameters", spec.parameters),
        ("sample.ranges", spec.sample.ranges if spec.sample else {}),
    ):
        for key in keys:
            if key == SUBSTEPS_KEY:
                if where == "parameters":
                    _check_substeps(spec, spec.parameters[key])
                    continue
                raise spec.error(
                    f"{where}.{key}", "control.substeps can only be a gridded parameter"
                )
            try:
                check_key(key, base_data)
            except ScenarioError as exc:
                raise spec.error(f"{where}.{exc.path}", exc.message) from None

    grid_keys = list(spec.parameters)
    grid = [parameter_values(spec.parameters[k]) for k in grid_keys]
    samples = sample_points(spec.sample) if spec.sample else [{}]
    seeds = spec.seed_list or [base_scenario.seed]

    loader = _Loader(spec.base, base_data)
    runs: list[RunSpec] = []
    seen: dict[str, dict[str, Any]] = {}
    caught: dict[str, int] = {}
    skipped = 0
    for seed in seeds:
        for values in itertools.product(*grid):
            for point in samples:
                swept = dict(zip(grid_keys, values, strict=True)) | point
                run = _resolve(spec, base_data, fixed, swept, seed, version, caught, loader)
                if run is None:
                    skipped += 1
                    continue
                if run.run_id in seen and not run.invalid:
                    raise spec.error(
                        "parameters",
                        f"two runs resolve to the same scenario: {_show(seen[run.run_id])} and "
                        f"{_show(swept)} (seed {seed})",
                    )
                seen[run.run_id] = swept
                runs.append(run)
    for message, count in caught.items():
        warnings.warn(f"{message} (in {count} of the runs)", SweepWarning, stacklevel=2)
    if skipped:
        warnings.warn(
            f"{skipped} invalid parameter combinations skipped (invalid: skip)",
            SweepWarning,
            stacklevel=2,
        )
    return runs


class _Loader:
    """load_scenario(base file, overrides), sped up by loading from the resolved base data.

    Loading from the file re-parses its YAML for every run; loading the resolved base
    (defaults written out) with the same overrides is about twice as fast. The first
    combination is loaded both ways and the fast path is used only if the results agree
    (they would not if validation ever filled a default from another field).
    """

    def __init__(self, path: str, base_data: dict[str, Any]):
        self.path, self.base_data = path, base_data
        self.fast: bool | None = None

    def __call__(self, overrides: dict[str, Any]) -> Scenario:
        if self.fast:
            return load_scenario(self.base_data, overrides)
        scenario = load_scenario(self.path, overrides)
        if self.fast is None:
            try:
                self.fast = load_scenario(self.base_data, overrides) == scenario
            except ScenarioError:
                self.fast = False
        return scenario


def _check_substeps(spec: SweepSpec, values: Any) -> None:
    for v in parameter_values(values):
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise spec.error(f"parameters.{SUBSTEPS_KEY}", f"expected positive integers, got {v!r}")


def _show(values: dict[str, Any]) -> str:
    return "{" + ", ".join(f"{k}: {v!r}" for k, v in values.items()) + "}"


def _resolve(
    spec: SweepSpec,
    base_data: dict[str, Any],
    fixed: dict[str, Any],
    swept: dict[str, Any],
    seed: int,
    version: str,
    caught: dict[str, int],
    loader: Callable[[dict[str, Any]], Scenario],
) -> RunSpec | None:
    """One combination applied and validated; None when skipped as invalid."""
    overrides = dict(fixed)
    overrides.update({k: v for k, v in swept.items() if k != SUBSTEPS_KEY})
    overrides["seed"] = seed
    if SUBSTEPS_KEY in swept:
        dt = overrides.get("physics.dt", base_data["physics"]["dt"])
        overrides["control.period"] = _clean(swept[SUBSTEPS_KEY] * float(dt))
    try:
        with warnings.catch_warnings(record=True) as got:
            warnings.simplefilter("always")
            scenario = loader(overrides)
        for w in got:
            caught[str(w.message)] = caught.get(str(w.message), 0) + 1
    except ScenarioError as exc:
        message = f"{_show(swept)} is invalid: {exc.path or '<root>'}: {exc.message}"
        if spec.invalid == "skip":
            return None
        if spec.invalid == "record":
            ident = json.dumps({"base": base_data, "run": overrides}, sort_keys=True, default=str)
            return RunSpec(
                run_id=run_id_of("invalid\n" + ident, version),
                seed=seed,
                overrides=swept,
                scenario_yaml="",
                version=version,
                error=message,
            )
        key = next((k for k in swept if exc.path == k or exc.path.startswith(k + ".")), None)
        where = (
            f"parameters.{key}"
            if key and key in spec.parameters
            else (f"sample.ranges.{key}" if key else "parameters")
        )
        raise spec.error(
            where,
            f"{message} (set 'invalid: record' to run the rest and record such runs, "
            f"or 'invalid: skip')",
        ) from None
    text = dump_scenario(scenario)
    return RunSpec(
        run_id=run_id_of(text, version),
        seed=seed,
        overrides=swept,
        scenario_yaml=text,
        version=version,
    )
