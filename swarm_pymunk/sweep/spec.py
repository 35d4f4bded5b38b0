"""The sweep file: which scenario, which parameters, how many seeds, what counts as success.

    base: ../paper/fig4e-star-both.yaml        # relative to this file
    parameters:                                # gridded: the runs are the Cartesian product
      robots.mass: [0.25, 1.0, 4.0]            # a list,
      robots.friction: {linspace: [0, 1.5, 4]}  # or numpy-style linspace / logspace (decades)
    sample: {method: latin, n: 8, ranges: {sensing.noise_std: [0, 0.2]}}  # crossed with the grid
    overrides: {robots.nominal_mass: 1.0}      # fixed for every run
    seeds: 3                                   # seeds 0, 1, 2 (or a list); outermost loop
    duration: 10
    success: {boundary_error_max: {max: 0.2}, min_separation: {min: 0.5}}
    invalid: record                            # error | record | skip rejected combinations
    keep: metrics                              # or trajectories
    videos: worst                              # none | best | worst | all

`control.substeps: [1, 2, 4]` is a sweep-only key: control.period = substeps × physics.dt.
Every block is a frozen pydantic model with unknown keys rejected; errors are one-line
`SweepError`s (a `ScenarioError`) naming the key path and the file's line.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import yaml
from pydantic import Field, PrivateAttr, field_validator, model_validator
from pydantic_core import PydanticCustomError

from swarm_pymunk.errors import did_you_mean
from swarm_pymunk.input.scenario import ScenarioError
from swarm_pymunk.results.metrics import FINAL_METRICS
from swarm_pymunk.schema.common import (
    FiniteFloat,
    Model,
    NonNegativeInt,
    PositiveFloat,
    PositiveInt,
)

__all__ = [
    "EXTRA_METRICS",
    "FINAL_METRICS",
    "Linspace",
    "Logspace",
    "Sample",
    "SweepError",
    "SweepSpec",
    "Threshold",
]


EXTRA_METRICS = (
    "contacts_robot_robot",
    "contacts_robot_obstacle",
    "phi_S",
    "n_alive",
    "repulsion_clips",
    "proximity_clips",
    "exploration_kicks",
    "obstacle_clips",
    "final_time",
)
"""Further final metrics `simulate` reports; `success` thresholds may name these too."""

MAX_VALUES = 100_000
"""Most values of one swept key, sampled points, or seeds (the run count is budgeted too)."""

RESERVED_KEYS = ("seed",)
"""Scenario keys a sweep may not sweep directly (`seed` comes from `seeds:`)."""


class SweepError(ScenarioError):
    """A sweep file is invalid; `str()` is one line `path (line N): message`."""


class Linspace(Model):
    """`{linspace: [start, stop, n]}`: n evenly spaced values, both ends included."""

    linspace: tuple[FiniteFloat, FiniteFloat, PositiveInt]


class Logspace(Model):
    """`{logspace: [a, b, n]}`: n values from 10**a to 10**b, evenly spaced in log (numpy's)."""

    logspace: tuple[FiniteFloat, FiniteFloat, PositiveInt]


ParameterValues = list[Any] | Linspace | Logspace


class Sample(Model):
    """Sampled (not gridded) parameters: `n` points in the box `ranges`, from `seed`."""

    method: Literal["random", "latin"] = Field(
        description="random: independent uniform draws; latin: a Latin hypercube "
        "(one sample per stratum of each range)."
    )
    n: PositiveInt = Field(le=MAX_VALUES, description="Number of sampled points (at most 100,000).")
    ranges: dict[str, tuple[FiniteFloat, FiniteFloat]] = Field(
        description="Dotted scenario key -> [low, high]."
    )
    log: list[str] = Field(
        default_factory=list,
        description="Keys of `ranges` sampled uniformly in log10 (low and high > 0).",
    )
    seed: NonNegativeInt = Field(0, description="Seed of the sampler (not of the runs).")

    @model_validator(mode="after")
    def _check(self) -> Sample:
        if not self.ranges:
            raise _error("ranges", "expected at least one key: [low, high]")
        for key, (lo, hi) in self.ranges.items():
            if not lo < hi:
                raise _error(
                    f"ranges.{key}", f"expected [low, high] with low < high, got [{lo}, {hi}]"
                )
        for key in self.log:
            if key not in self.ranges:
                raise _error("log", f"{key!r} is not a key of sample.ranges")
            if self.ranges[key][0] <= 0:
                raise _error(f"ranges.{key}", "log sampling needs low > 0")
        return self


class Threshold(Model):
    """Bounds on one final metric; both inclusive. A missing or NaN metric fails."""

    min: FiniteFloat | None = Field(None, description="Success needs metric >= min.")
    max: FiniteFloat | None = Field(None, description="Success needs metric <= max.")

    @model_validator(mode="after")
    def _check(self) -> Threshold:
        if self.min is None and self.max is None:
            raise _error("", "expected 'min' and/or 'max'")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise _error("", f"expected min <= max, got min {self.min} > max {self.max}")
        return self

    def passes(self, value: Any) -> bool:
        """True when `value` is a finite number within the bounds."""
        if (
            isinstance(value, bool)
            or not isinstance(value, int | float)
            or not math.isfinite(value)
        ):
            return False
        if self.min is not None and value < self.min:
            return False
        return not (self.max is not None and value > self.max)


class SweepSpec(Model):
    """A robustness sweep over one base scenario (the `swarm-pymunk sweep` file)."""

    base: str = Field(description="Base scenario file (relative to the sweep file).")
    parameters: dict[str, ParameterValues] = Field(
        default_factory=dict,
        description="Gridded parameters: dotted scenario key -> list | {linspace} | {logspace}. "
        "The runs are the Cartesian product. `control.substeps: [1, 2, 4]` is accepted too and "
        "sets control.period to that many physics.dt.",
    )
    sample: Sample | None = Field(None, description="Sampled parameters (crossed with the grid).")
    seeds: PositiveInt | list[NonNegativeInt] | None = Field(
        None, description="A count n (seeds 0..n-1) or a list; default: the base scenario's seed."
    )
    duration: PositiveFloat | None = Field(None, description="Overrides the base duration, s.")
    overrides: dict[str, Any] = Field(
        default_factory=dict, description="Fixed dotted-key overrides applied to every run."
    )
    success: dict[str, Threshold] | None = Field(
        None,
        description="Thresholds on final metrics; a run succeeds when it completed and all "
        "hold. Default: completed and boundary_error_max < the scenario's metrics.tolerance.",
    )
    invalid: Literal["error", "record", "skip"] = Field(
        "error",
        description="A parameter combination the scenario rejects (e.g. control.period not a "
        "multiple of physics.dt): error (refuse the sweep), record (a row with status "
        "'invalid'), skip (leave it out).",
    )
    keep: Literal["metrics", "trajectories"] = Field(
        "metrics", description="trajectories: also save each run's result dir in runs/<run_id>/."
    )
    videos: Literal["none", "best", "worst", "all"] = Field(
        "none", description="Render videos of the best/worst run, or of every run."
    )

    _lines: dict[tuple[Any, ...], int] = PrivateAttr(default_factory=dict)
    _source: str = PrivateAttr("")

    def error(self, path: str, message: str) -> SweepError:
        """A SweepError at `path` (dotted, e.g. `parameters.robots.mass`) with its file line."""
        return SweepError(path, message, line_of_dotted(self._lines, path), self._source)

    @field_validator("parameters", mode="before")
    @classmethod
    def _parameters(cls, value: Any) -> Any:
        if not isinstance(value, dict):
            return value  # pydantic reports the type
        for key, values in value.items():
            _check_parameter(str(key), values)
        return value

    @field_validator("seeds", mode="before")
    @classmethod
    def _seeds(cls, value: Any) -> Any:
        if isinstance(value, list):
            if not value:
                raise _error("", "expected a count or a non-empty list of seeds")
            if len(set(map(repr, value))) != len(value):
                raise _error("", f"duplicate seeds in {value}")
        elif isinstance(value, int) and not isinstance(value, bool) and value <= 0:
            raise _error("", f"expected a positive count of seeds, got {value}")
        count = len(value) if isinstance(value, list) else value
        if isinstance(count, int) and count > MAX_VALUES:
            raise _error("", f"expected at most {MAX_VALUES:,} seeds, got {count:,}")
        return value

    @field_validator("success", mode="before")
    @classmethod
    def _success(cls, value: Any) -> Any:
        if isinstance(value, dict):
            known = FINAL_METRICS + EXTRA_METRICS
            for key in value:
                if key not in known:
                    raise _error(str(key), f"unknown metric{did_you_mean(key, known, 'metrics')}")
        return value

    @model_validator(mode="after")
    def _disjoint(self) -> SweepSpec:
        sampled = set(self.sample.ranges) if self.sample else set()
        for key in self.parameters:
            if key in sampled:
                raise _error(f"parameters.{key}", "also in sample.ranges: sweep a key one way")
        for key in list(self.parameters) + sorted(sampled) + list(self.overrides):
            if key in RESERVED_KEYS:
                where = (
                    "sample.ranges"
                    if key in sampled
                    else ("parameters" if key in self.parameters else "overrides")
                )
                raise _error(f"{where}.{key}", "the run seed comes from 'seeds:'")
        for key in self.overrides:
            if key in self.parameters or key in sampled:
                raise _error(f"overrides.{key}", "also swept: a key is either fixed or swept")
        if self.duration is not None and (
            "duration" in self.parameters or "duration" in sampled or "duration" in self.overrides
        ):
            raise _error("duration", "given both here and as a swept or fixed key")
        return self

    @property
    def seed_list(self) -> list[int] | None:
        """The run seeds, or None for the base scenario's own seed."""
        if self.seeds is None:
            return None
        return list(range(self.seeds)) if isinstance(self.seeds, int) else list(self.seeds)

    @property
    def swept_keys(self) -> list[str]:
        """Swept keys in table order: gridded, then sampled."""
        return list(self.parameters) + (list(self.sample.ranges) if self.sample else [])


def _error(path: str, message: str) -> PydanticCustomError:
    """A validator error that carries its key path (relative to the validated field)."""
    return PydanticCustomError("sweep", "{message}", {"message": message, "path": path})


def _check_parameter(key: str, values: Any) -> None:
    if isinstance(values, list | tuple):
        if not values:
            raise _error(key, "expected a non-empty list of values")
        if len(values) > MAX_VALUES:
            raise _error(key, f"expected at most {MAX_VALUES:,} values, got {len(values):,}")
        seen: set[str] = set()
        for v in values:
            text = yaml.safe_dump(v)
            if text in seen:
                raise _error(key, f"duplicate value {v!r}")
            seen.add(text)
        return
    if (
        isinstance(values, dict)
        and len(values) == 1
        and next(iter(values)) in ("linspace", "logspace")
    ):
        ((kind, args),) = values.items()
        if not isinstance(args, list) or len(args) != 3:
            raise _error(f"{key}.{kind}", f"expected [start, stop, n], got {args!r}")
        a, b, n = args
        for name, v in (("start", a), ("stop", b)):
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise _error(f"{key}.{kind}", f"expected a finite number for {name}, got {v!r}")
        if isinstance(n, bool) or not isinstance(n, int) or not 0 < n <= MAX_VALUES:
            raise _error(
                f"{key}.{kind}", f"expected an integer n from 1 to {MAX_VALUES:,}, got {n!r}"
            )
        _check_span(f"{key}.{kind}", kind, a, b)
        return
    raise _error(
        key,
        "expected a list of values, {linspace: [a, b, n]} or {logspace: [a, b, n]}, "
        f"got {values!r}",
    )


MAX_DECADE = 300
"""Largest |exponent| of a logspace: 10**300 is a finite float, 10**309 is not."""


def _check_span(path: str, kind: str, a: float, b: float) -> None:
    """Refuse a linspace or logspace whose values would overflow, before any is computed."""
    if kind == "logspace":
        for name, v in (("start", a), ("stop", b)):
            if abs(v) > MAX_DECADE:
                raise _error(
                    path,
                    f"{name} {v!r} is out of range: 10**{v!r} is not a finite float "
                    f"(expected exponents from -{MAX_DECADE} to {MAX_DECADE})",
                )
    elif not math.isfinite(float(b) - float(a)):
        raise _error(path, f"stop - start overflows a float: [{a!r}, {b!r}]")


# ---------------------------------------------------------------- loading


def line_of_dotted(lines: dict[tuple[Any, ...], int], dotted: str) -> int | None:
    """The line of the YAML key path whose dotted form is the longest prefix of `dotted`.

    Swept scenario keys are single YAML keys with dots in them, so the path
    `parameters.robots.mass` is the YAML path ('parameters', 'robots.mass').
    """
    by_text = {".".join(map(str, k)): n for k, n in lines.items() if k}
    parts = dotted.split(".")
    for end in range(len(parts), 0, -1):
        n = by_text.get(".".join(parts[:end]))
        if n is not None:
            return n
    return None
