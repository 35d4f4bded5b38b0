"""Robustness sweeps: a pure expansion of a sweep file into runs, plus a resumable runner.

    runs = expand(load_sweep("scenarios/sweeps/mass-friction.yaml"))   # nothing runs
    summary = run_sweep("scenarios/sweeps/mass-friction.yaml", workers=2)

Results go to a SQLite store in the output directory as each run finishes; results.csv,
summary.md and figures are regenerated from it. See `spec` for the file format.
"""

from swarm_pymunk.render.notebook import load_table
from swarm_pymunk.sweep.dispatch import Progress, execute_runs
from swarm_pymunk.sweep.executors import SweepRuntimeError
from swarm_pymunk.sweep.expand import RunSpec, SweepWarning, expand, run_id_of
from swarm_pymunk.sweep.load import load_sweep
from swarm_pymunk.sweep.runner import SweepSummary, default_out, run_sweep, sigterm_as_interrupt
from swarm_pymunk.sweep.spec import SweepError, SweepSpec
from swarm_pymunk.sweep.store import Store, StoreError
from swarm_pymunk.sweep.worker import RunOptions, is_success, run_one

__all__ = [
    "Progress",
    "RunOptions",
    "RunSpec",
    "Store",
    "StoreError",
    "SweepError",
    "SweepRuntimeError",
    "SweepSpec",
    "SweepSummary",
    "SweepWarning",
    "default_out",
    "execute_runs",
    "expand",
    "is_success",
    "load_table",
    "load_sweep",
    "run_id_of",
    "run_one",
    "run_sweep",
    "sigterm_as_interrupt",
]
