"""Pure expansion of a sweep spec into runs: `expand(spec) -> list[RunSpec]`.

Nothing is simulated here. Every combination is applied to the base scenario with
`load_scenario` up front, so a bad key or value is an error before any run starts.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import warnings
from dataclasses import dataclass, field
from typing import Any

from swarm_pymunk.errors import did_you_mean
from swarm_pymunk.input.budget import run_estimate
from swarm_pymunk.input.scenario import (
    ScenarioError,
    ScenarioWarning,
    dump_scenario,
    load_scenario,
)
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.schema.walk import alternatives, dict_values, list_items, models_in
from swarm_pymunk.sweep.load import load_sweep
from swarm_pymunk.sweep.spec import Linspace, Logspace, SweepSpec
from swarm_pymunk.sweep.values import clean_float, parameter_values, sample_points

__all__ = [
    "SUBSTEPS_KEY",
    "RunSpec",
    "SweepWarning",
    "check_key",
    "count_runs",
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
        memory: bytes the run will hold (`budget.run_estimate`); 0 for an invalid one.
    """

    run_id: str
    seed: int
    overrides: dict[str, Any] = field(hash=False)
    scenario_yaml: str
    version: str
    error: str = ""
    memory: int = 0

    @property
    def invalid(self) -> bool:
        """True for a combination the scenario rejected (never simulated)."""
        return bool(self.error)


def _version() -> str:
    from swarm_pymunk.version import __version__

    return __version__


def run_id_of(scenario_yaml: str, version: str | None = None) -> str:
    """The run id: sha256 of version and resolved scenario text, first 16 hex digits."""
    text = f"swarm_pymunk {version or _version()}\n{scenario_yaml}"
    return hashlib.sha256(text.encode()).hexdigest()[:16]


# ---------------------------------------------------------------- values


def check_key(key: str, base: dict[str, Any]) -> None:
    """Raise ScenarioError unless `key` is a settable dotted path of the scenario schema.

    Args:
        key: dotted key with list indices, e.g. `control.interactions.0.range`.
        base: the resolved base scenario as plain data (selects tagged-union members by
            their `kind` and bounds list indices).
    """
    parts = key.split(".")
    alts: list[Any] = [Scenario]
    node: Any = base
    for depth, part in enumerate(parts):
        here = ".".join(parts[: depth + 1])
        models = models_in(alts, node) or models_in(alts)
        if models:
            owners = [m for m in models if part in m.model_fields]
            if not owners:
                valid = sorted({f for m in models for f in m.model_fields})
                raise ScenarioError(
                    here, f"not a key of the base scenario{did_you_mean(part, valid)}"
                )
            alts = [a for m in owners for a in alternatives(m.model_fields[part].annotation)]
            node = node.get(part) if isinstance(node, dict) else None
        elif list_items(alts):
            if not part.lstrip("-").isdigit():
                raise ScenarioError(here, f"expected a list index, got {part!r}")
            length = len(node) if isinstance(node, list) else 0
            if not -length <= int(part) < length:
                raise ScenarioError(
                    here, f"list index out of range (the base scenario's list has {length})"
                )
            alts, node = list_items(alts), node[int(part)]
        elif dict_values(alts):
            alts = dict_values(alts)
            node = node.get(part) if isinstance(node, dict) else None
        elif Any in alts:
            return
        else:
            parent = ".".join(parts[:depth]) or "the scenario"
            raise ScenarioError(here, f"{parent} is a plain value: it has no key {part!r}")


def count_runs(spec: SweepSpec) -> int:
    """Runs the sweep expands to (grid × samples × seeds), counted without expanding it."""
    n = 1
    for values in spec.parameters.values():
        if isinstance(values, Linspace):
            n *= values.linspace[2]
        elif isinstance(values, Logspace):
            n *= values.logspace[2]
        else:
            n *= len(values)
    n *= spec.sample.n if spec.sample else 1
    return n * (len(spec.seed_list) if spec.seed_list else 1)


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
    base_scenario = _base_scenario(spec)
    base_data = base_scenario.model_dump(mode="json")
    _check_keys(spec, base_data)
    fixed: dict[str, Any] = dict(spec.overrides)
    if spec.duration is not None:
        fixed["duration"] = spec.duration
    grid_keys = list(spec.parameters)
    grid = [parameter_values(spec.parameters[k]) for k in grid_keys]
    samples = sample_points(spec.sample) if spec.sample else [{}]
    seeds = spec.seed_list or [base_scenario.seed]
    resolve = _Resolver(spec, base_data, fixed, _version())
    runs: list[RunSpec] = []
    seen: dict[str, dict[str, Any]] = {}
    for seed in seeds:
        for values in itertools.product(*grid):
            for point in samples:
                swept = dict(zip(grid_keys, values, strict=True)) | point
                run = resolve(swept, seed)
                if run is None:
                    continue
                if run.run_id in seen and not run.invalid:
                    raise spec.error(
                        "parameters",
                        f"two runs resolve to the same scenario: {_show(seen[run.run_id])} and "
                        f"{_show(swept)} (seed {seed})",
                    )
                seen[run.run_id] = swept
                runs.append(run)
    resolve.warn()
    return runs


def _base_scenario(spec: SweepSpec) -> Scenario:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return load_scenario(spec.base)
    except ScenarioError as exc:
        raise spec.error("base", f"the base scenario is invalid: {exc}") from None


def _check_keys(spec: SweepSpec, base_data: dict[str, Any]) -> None:
    """Every fixed, gridded and sampled key is a key of the base scenario."""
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


class _Resolver:
    """One combination applied to the base and validated (`__call__`), counting warnings."""

    def __init__(
        self, spec: SweepSpec, base_data: dict[str, Any], fixed: dict[str, Any], version: str
    ):
        self.spec, self.base_data, self.fixed, self.version = spec, base_data, fixed, version
        self.load = _Loader(spec.base, base_data)
        self.caught: dict[str, int] = {}
        self.skipped = 0
        self.resolved = 0
        self.shapes: Any = None  # a ShapeCache, made on the first run checked

    def __call__(self, swept: dict[str, Any], seed: int) -> RunSpec | None:
        """The run of these swept values and seed; None when skipped as invalid."""
        overrides = dict(self.fixed)
        overrides.update({k: v for k, v in swept.items() if k != SUBSTEPS_KEY})
        overrides["seed"] = seed
        if SUBSTEPS_KEY in swept:
            dt = overrides.get("physics.dt", self.base_data["physics"]["dt"])
            overrides["control.period"] = clean_float(swept[SUBSTEPS_KEY] * float(dt))
        try:
            with warnings.catch_warnings(record=True) as got:
                warnings.simplefilter("always")
                scenario = self.load(overrides)
                self._preflight(scenario)
            ours = [w for w in got if issubclass(w.category, ScenarioWarning)]
            for message in dict.fromkeys(str(w.message) for w in ours):  # once per run
                self.caught[message] = self.caught.get(message, 0) + 1
            for w in got:  # a library's (PIL on a damaged EXIF block) is its own, not a count
                if not issubclass(w.category, ScenarioWarning):  # of runs: files are cached
                    warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
        except ScenarioError as exc:
            return self._invalid(swept, overrides, seed, exc)
        self.resolved += 1
        text = dump_scenario(scenario)
        video = self.spec.videos == "all"
        return RunSpec(
            run_id=run_id_of(text, self.version),
            seed=seed,
            overrides=swept,
            scenario_yaml=text,
            version=self.version,
            memory=run_estimate(scenario, video=video).total,
        )

    def _preflight(self, scenario: Scenario) -> None:
        """The run's own pre-run checks (`run.setup.preflight`): an infeasible start is invalid."""
        from swarm_pymunk.run.setup import preflight
        from swarm_pymunk.shapes.build import ShapeCache

        if self.shapes is None:
            self.shapes = ShapeCache()
        preflight(scenario, self.shapes)

    def _invalid(
        self, swept: dict[str, Any], overrides: dict[str, Any], seed: int, exc: ScenarioError
    ) -> RunSpec | None:
        spec = self.spec
        message = f"{_show(swept)} is invalid: {exc.path or 'the scenario'}: {exc.message}"
        if spec.invalid == "skip":
            self.skipped += 1
            return None
        if spec.invalid == "record":
            ident = json.dumps(
                {"base": self.base_data, "run": overrides}, sort_keys=True, default=str
            )
            return RunSpec(
                run_id=run_id_of("invalid\n" + ident, self.version),
                seed=seed,
                overrides=swept,
                scenario_yaml="",
                version=self.version,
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

    def warn(self) -> None:
        """Each scenario warning once, with how many runs had it; skipped combinations."""
        for message, count in self.caught.items():
            runs = max(self.resolved, count)
            where = "in every run" if count == runs else f"in {count} of the {runs} runs"
            warnings.warn(f"{message} ({where})", SweepWarning, stacklevel=3)
        if self.skipped:
            warnings.warn(
                f"{self.skipped} invalid parameter combinations skipped (invalid: skip)",
                SweepWarning,
                stacklevel=3,
            )
