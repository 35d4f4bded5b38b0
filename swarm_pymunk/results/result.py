"""A run's output and its result directory (docs/design.md).

Directory layout: `scenario.yaml` (fully resolved), `manifest.json`, `metrics.json`,
`events.json`, `trajectory.zarr` (the recorded arrays: `times`, `positions`, `velocities`,
`forces`, `alive`, the per-frame `series`, and `edges`, `radii`, `masses`; a Zarr store
written chunk by chunk as the run goes, `swarm_pymunk.results.store`), plus the videos and figures
that were asked for. Every file is written atomically and the manifest last, listing what
it vouches for (for the store: its ledger, which names every chunk with its sha256);
`Result.load` refuses a directory whose files do not match it (`swarm_pymunk.results.resultdir`).
Result directories of 0.1 hold `trajectory.npz` instead; `Result.load` still reads them.

A Result loaded from a directory (or returned by `simulate(..., out=DIR)`) reads its
per-frame arrays lazily: `positions[k]` reads the chunk frame k is in, not the run.
"""

from __future__ import annotations

import hashlib
import json
import os
import zipfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.errors import ResultDirError
from swarm_pymunk.results import dirlock, resultdir
from swarm_pymunk.results.storeio import load_killed, load_stored, store_records, write_store
from swarm_pymunk.results.storeread import frame_blocks
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.version import __version__

_ARRAYS = ("times", "positions", "velocities", "forces", "alive", "edges")
"""Arrays every trajectory.npz (0.1) holds (radii, masses and series_* besides)."""
NPZ = "trajectory.npz"
STORE = "trajectory.zarr"

_HTML_VIEW: list[Callable[[Result], str]] = []
"""The one registered Jupyter view of a Result (`show_html_with`)."""

__all__ = [
    "Result",
    "show_html_with",
    "begin_run",
    "discard_run",
    "is_begun",
    "mark_ended",
    "mark_running",
]


@dataclass(slots=True)
class Result:
    """Everything a run produced.

    Attributes:
        scenario: the resolved scenario that ran.
        times: (T,) float64, s, of the saved frames.
        positions: (T, N, 2) float64, m, y up; NaN for robots removed by an event.
        velocities: (T, N, 2) float32, m/s; NaN for removed robots; (0, N, 2) when
            `record.velocities` is off.
        forces: (T, N, 2) float32, N: the actuator force applied after that frame's tick; (0, N, 2)
            unless `record.forces` is on.
        alive: (T, N) bool: robot still in the world.
        edges: (E, 2) int64: the static proximity graph G_d (start-order indices); may be empty.
        series: per-frame metrics, name -> (T,) float64.
        metrics: final scalar metrics (names of docs/design.md), JSON-serialisable.
        status: 'completed', 'interrupted' or 'failed'.
        reason: why the run failed or was interrupted, else ''.
        events: log of what happened (time, kind and details), JSON-serialisable dicts.
        manifest: versions, seed, wall time, git describe; filled by `simulate`.
        radii: (N,) float64 body radii, m.
        masses: (N,) float64 true masses, kg.
        headings: (T, N) float32 body headings, rad, in [−π, π); NaN for removed robots;
            None for results saved before headings were recorded.
        estimates: (T, N, 2) float64, m: each robot's estimate of its own centre
            (`robots.localisation` of kind odometry or beacons), else None.
        estimate_headings: (T, N) float32, rad: its estimate of its heading, else None.
        covariance_traces: (T, N) float32, m² + rad²: the trace of its EKF's covariance
            (kind beacons), else None.
        store: the trajectory store the per-frame arrays are read from (they are then
            `storeread.FrameArray`s, indexed like numpy arrays and read a chunk at a time),
            or None when they are numpy arrays in memory.
        directory: where the result was last saved or loaded from (None: only in memory);
            its video is what a notebook shows.
    """

    scenario: Scenario
    times: np.ndarray
    positions: Any
    velocities: Any
    forces: Any
    alive: Any
    edges: np.ndarray
    series: Mapping[str, np.ndarray] = field(default_factory=dict)
    metrics: dict[str, Any] = field(default_factory=dict)
    status: str = "completed"
    reason: str = ""
    events: list[dict[str, Any]] = field(default_factory=list)
    manifest: dict[str, Any] = field(default_factory=dict)
    radii: np.ndarray | None = None
    masses: np.ndarray | None = None
    headings: Any = None
    estimates: Any = None
    estimate_headings: Any = None
    covariance_traces: Any = None
    store: Path | None = None
    directory: Path | None = field(default=None, compare=False, repr=False)

    def _repr_html_(self) -> str | None:
        """Jupyter's view: the one registered with `show_html_with`.

        The package's face registers `render.notebook`'s (final figure, metrics table, the
        saved video): a record never imports its presentation. None (Jupyter then shows the
        text repr) when no view is registered.
        """
        return _HTML_VIEW[0](self) if _HTML_VIEW else None

    @property
    def n_robots(self) -> int:
        """N, robots at the start."""
        return int(self.positions.shape[1])

    @property
    def final_positions(self) -> np.ndarray:
        """(M, 2) positions of the robots alive in the last frame."""
        return self.positions[-1][self.alive[-1]]

    @property
    def ok(self) -> bool:
        """True when the run completed."""
        return self.status == "completed"

    @property
    def warnings(self) -> list[str]:
        """Messages of the run's warnings (events of kind 'warning'), e.g. deep contacts."""
        return [str(e.get("reason", "")) for e in self.events if e.get("kind") == "warning"]

    def trajectory_digest(self) -> str:
        """sha256 hex of the positions' bytes (float64, C order), read a chunk at a time."""
        h = hashlib.sha256()
        for _, block in frame_blocks(self.positions):
            h.update(np.ascontiguousarray(block, dtype=np.float64).tobytes())
        return h.hexdigest()

    def save(self, directory: str | os.PathLike[str]) -> Path:
        """Write the result directory and return its path.

        Each file is written atomically (temporary name, fsync, rename), the manifest last
        with the size and sha256 of each (of the store: its ledger's). A directory holding
        an earlier run has that run's files replaced (those its manifest lists, videos
        included); other files are kept. A Result streamed into this very directory
        (`simulate(..., out=directory)`) has its store kept as it is, not written again.

        Raises:
            ResultDirError: `directory` is a file, or a non-empty directory that is not a
                result directory.
        """
        from swarm_pymunk.results.inputs import copy_inputs, directory_scenario

        out = Path(directory)
        root = out / STORE
        text, copies = directory_scenario(self.scenario)
        if not _same_path(self.store, root):
            resultdir.claim(out)
            write_store(root, self, bound_to=hashlib.sha256(text.encode()).hexdigest())
        files = {
            **copy_inputs(out, copies),
            "scenario.yaml": resultdir.write_atomic(out / "scenario.yaml", text),
            "metrics.json": resultdir.write_atomic(out / "metrics.json", _json(self.metrics)),
            "events.json": resultdir.write_atomic(out / "events.json", _json(self.events)),
            **store_records(root),
        }
        manifest = dict(self.manifest, status=self.status, reason=self.reason, files=files)
        manifest.pop("writing", None)
        manifest.setdefault("package", "swarm_pymunk")
        resultdir.write_manifest(out, manifest)
        self.directory = out
        return out

    @classmethod
    def load(cls, directory: str | os.PathLike[str]) -> Result:
        """Read a result directory written by `save` (or a run's, streamed), lazily.

        The files are checked against the manifest (the store: its ledger, and each
        chunk's size; each chunk's sha256 when it is read). A run that was killed before
        it saved (its manifest still 'running', its writer gone) loads as the frames its
        store holds, with status 'interrupted' and a reason that says so.

        Raises:
            ResultDirError: not a result directory, a run still running or that recorded
                nothing, or files that are missing, damaged or do not match the manifest
                (one line naming the file and what to do).
            ScenarioError: the saved scenario.yaml is not a valid scenario.
        """
        src = Path(directory)
        manifest = resultdir.read_manifest(src)
        files = manifest.get("files")
        if manifest.get("status") == "running":
            result = load_killed(cls, src, manifest)
        elif isinstance(files, dict) and NPZ in files and STORE not in files:
            result = _load_npz(cls, src, manifest)
        else:
            from swarm_pymunk.results.inputs import input_names

            own = input_names(files) if isinstance(files, dict) else []
            resultdir.verify(src, manifest, (*resultdir.DATA_FILES, resultdir.LEDGER, *own))
            result = load_stored(cls, src, manifest)
        result.directory = src
        return result


def show_html_with(view: Callable[[Result], str]) -> None:
    """Register how a Result shows itself in Jupyter (`Result._repr_html_`), replacing any."""
    _HTML_VIEW[:] = [view]


def _same_path(a: Path | None, b: Path) -> bool:
    if a is None:
        return False
    try:
        return Path(a).resolve() == b.resolve()
    except OSError:
        return False


def _load_npz(cls: type[Result], src: Path, manifest: dict[str, Any]) -> Result:
    """A 0.1 result directory (trajectory.npz), checked against its manifest."""
    resultdir.verify(src, manifest, ("scenario.yaml", "metrics.json", "events.json", NPZ))
    arrays = _read_arrays(src / NPZ)
    series = {k[len("series_") :]: v for k, v in arrays.items() if k.startswith("series_")}
    return cls(
        scenario=resultdir.read_scenario(src),
        times=arrays["times"],
        positions=arrays["positions"],
        velocities=arrays["velocities"],
        forces=arrays["forces"],
        alive=arrays["alive"],
        edges=arrays["edges"],
        series=series,
        metrics=resultdir.read_json(src / "metrics.json", dict),
        status=str(manifest.get("status", "completed")),
        reason=str(manifest.get("reason", "")),
        events=resultdir.read_json(src / "events.json", list),
        manifest=manifest,
        radii=arrays.get("radii"),
        masses=arrays.get("masses"),
        headings=arrays.get("headings"),
    )


def _json(obj: Any) -> str:
    return json.dumps(obj, indent=2, sort_keys=True, default=resultdir.json_default) + "\n"


def _read_arrays(path: Path) -> dict[str, np.ndarray]:
    """Every array of trajectory.npz; ResultDirError for a damaged or incomplete file."""
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise ResultDirError(path, f"damaged ({exc}): run the scenario again") from None
    missing = [k for k in _ARRAYS if k not in arrays]
    if missing:
        raise ResultDirError(path, f"lacks the arrays {missing}: run the scenario again")
    return arrays


def mark_running(directory: str | os.PathLike[str], scenario: Scenario) -> None:
    """Before a run: the resolved scenario and a manifest with status 'running'.

    The manifest lists scenario.yaml and names every file the run may write, so that a run
    killed before it saved is still known to be ours and replaced whole by the next.
    `resultdir.claim` must have made the directory ready.
    """
    from swarm_pymunk.results.inputs import copy_inputs, directory_scenario

    out = Path(directory)
    text, copies = directory_scenario(scenario)  # the inputs it reads, copied in
    files = {
        **copy_inputs(out, copies),
        "scenario.yaml": resultdir.write_atomic(out / "scenario.yaml", text),
    }
    manifest = {
        "package": "swarm_pymunk",
        "version": __version__,
        "status": "running",
        "name": scenario.name,
        "seed": scenario.seed,
        "files": files,
        "writing": list(resultdir.OUTPUT_FILES),
    }
    resultdir.write_manifest(out, manifest)


def begin_run(directory: str | os.PathLike[str], scenario: Scenario) -> Path | None:
    """Make `directory` ready for a run of `scenario` (`resultdir.claim`, `mark_running`).

    Returns:
        The topmost directory created, if any (for `discard_run`).
    """
    created = resultdir.claim(Path(directory))
    mark_running(directory, scenario)
    return created


def is_begun(directory: str | os.PathLike[str], scenario_sha256: str) -> bool:
    """True when `directory` holds a 'running' manifest for the scenario.yaml of this sha256."""
    try:
        manifest = resultdir.read_manifest(Path(directory))
    except ResultDirError:
        return False
    files = manifest.get("files")
    entry = files.get("scenario.yaml") if isinstance(files, dict) else None
    return (
        manifest.get("status") == "running"
        and isinstance(entry, dict)
        and entry.get("sha256") == scenario_sha256
    )


def mark_ended(directory: str | os.PathLike[str], status: str, reason: str) -> None:
    """A run that ended before it could save anything: its status and reason in the manifest."""
    out = Path(directory)
    manifest = resultdir.read_manifest(out)
    resultdir.write_manifest(out, dict(manifest, status=status, reason=reason))


def discard_run(directory: str | os.PathLike[str], created: Path | None) -> None:
    """Remove what `mark_running` wrote (and the directories the run created, if any)."""
    import shutil

    dirlock.release(Path(directory))
    if created is not None:
        shutil.rmtree(created, ignore_errors=True)
        return
    for name in ("scenario.yaml", resultdir.MANIFEST):
        (Path(directory) / name).unlink(missing_ok=True)
