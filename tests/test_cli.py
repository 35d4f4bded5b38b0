import json
import os
import re
import signal
import subprocess
import sys
import threading

import pytest
import yaml
from conftest import cli, cli_batch, one_error_line

from swarm_pymunk import Result, load_scenario
from swarm_pymunk.input.scenario import dump_scenario

SMALL = {
    "name": "small",
    "duration": 2.0,
    "robots": {"count": 8, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


def write(tmp_path, data, name="s.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data))
    return p


def test_run_writes_the_result_directory(tmp_path):
    p = write(tmp_path, SMALL)
    out = tmp_path / "out"
    r = cli(
        "run", str(p), "--out", str(out), "--video", "none", "--set", "robots.count=9", "--quiet"
    )
    assert r.returncode == 0, r.stderr
    for f in ("scenario.yaml", "manifest.json", "metrics.json", "trajectory.chunks.jsonl"):
        assert (out / f).is_file()
    assert (out / "trajectory.zarr" / ".zgroup").is_file()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "completed" and manifest["seed"] == 0
    assert manifest["pymunk"].startswith("7.")
    metrics = json.loads((out / "metrics.json").read_text())
    for key in (
        "boundary_error_mean",
        "boundary_error_max",
        "on_boundary_fraction",
        "min_separation",
        "spacing_cv",
        "max_edge_length",
        "edges_kept",
        "energy_final",
        "energy_increase_max",
        "converged_time",
        "contacts",
        "wall_time",
    ):
        assert key in metrics
    res = Result.load(out)
    assert res.positions.shape == (21, 9, 2)
    # the resolved scenario: every default written out, the derived ones as what ran
    resolved = yaml.safe_load((out / "scenario.yaml").read_text())
    assert resolved["physics"]["dt"] == 0.01 and resolved["robots"]["count"] == 9
    assert resolved["control"]["period"] == 0.01 and resolved["sensing"]["range"] == 2.0
    assert resolved["control"]["interactions"][0]["floor"] == 0.1
    assert resolved["robots"]["nominal_mass"] == "mean"
    assert load_scenario(out / "scenario.yaml") == res.scenario
    assert dump_scenario(res.scenario) == dump_scenario(load_scenario(p, {"robots.count": 9}))
    ledger = out / "trajectory.chunks.jsonl"
    assert manifest["files"]["trajectory.chunks.jsonl"]["size"] == ledger.stat().st_size
    assert manifest["files"]["trajectory.zarr"]["frames"] == 21


def test_default_out_dir_is_renders_name(tmp_path):
    p = write(tmp_path, SMALL)
    r = cli("run", str(p), "--video", "none", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "renders" / "small" / "manifest.json").is_file()


def test_blow_up_is_a_failed_run_with_exit_1(tmp_path):
    # ideal points (no collisions: no drive limits) with a huge gain
    physics = {"dt": 0.1, "collisions": False}
    data = dict(SMALL, physics=physics, control={"shape_gain": 200.0, "damping": 0.1})
    p = write(tmp_path, data)
    out = tmp_path / "out"
    r = cli("run", str(p), "--out", str(out), "--video", "none", "--quiet")
    assert r.returncode == 1
    assert "blow-up" in r.stderr and "Traceback" not in r.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "failed" and "speed" in manifest["reason"]


class _Stderr:
    """Collects a process's stderr in a thread; `wait_for` blocks until a pattern shows."""

    def __init__(self, proc: subprocess.Popen):
        self.text = ""
        self.cond = threading.Condition()
        self.thread = threading.Thread(target=self._read, args=(proc.stderr,), daemon=True)
        self.thread.start()

    def _read(self, stream) -> None:
        while chunk := os.read(stream.fileno(), 4096):
            with self.cond:
                self.text += chunk.decode(errors="replace")
                self.cond.notify_all()
        with self.cond:
            self.cond.notify_all()

    def wait_for(self, pattern: str, timeout: float = 120) -> bool:
        """True once `pattern` (a regex) is in the output; False if the stream ended first."""
        with self.cond:
            return self.cond.wait_for(
                lambda: re.search(pattern, self.text) or not self.thread.is_alive(), timeout
            ) and bool(re.search(pattern, self.text))


SIMULATED_2S = r"[2-9]\.\d/100000\.0 s|\d\d+\.\d/100000\.0 s"
"""The progress bar once 2 s of the 100,000 s run are simulated (20 frames recorded)."""


def _start_long_run(tmp_path):
    """`run` of SMALL for 100,000 s into tmp_path/out, its stderr collected: (p, out, proc, err)."""
    p = write(tmp_path, dict(SMALL, duration=100000.0))
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "swarm_pymunk", "run", str(p), "--out", str(out), "--video", "none"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    return p, out, proc, _Stderr(proc)


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_ctrl_c_keeps_what_was_recorded(tmp_path, sig):
    _, out, proc, err = _start_long_run(tmp_path)
    try:
        assert err.wait_for(SIMULATED_2S), err.text  # the loop has recorded frames
        assert json.loads((out / "manifest.json").read_text())["status"] == "running"
        proc.send_signal(sig)
        proc.wait(timeout=120)
    finally:
        proc.kill()
        proc.wait()
    err.thread.join(10)
    assert proc.returncode == 1
    assert "interrupted" in err.text and "Traceback" not in err.text
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "interrupted"
    res = Result.load(out)
    assert len(res.times) > 5
    assert res.times[-1] > res.times[-2]  # the state at the interruption is the last frame


def test_schema_check_and_help(tmp_path):
    r = cli("schema")
    assert r.returncode == 0
    schema = json.loads(r.stdout)
    assert "robots" in schema["properties"] and "shape" in schema["required"]
    p = write(tmp_path, SMALL)
    r = cli("check", str(p))
    assert r.returncode == 0, r.stderr
    assert "N_max" in r.stdout
    for cmd in ("run", "check", "schema"):
        h = cli(cmd, "--help")
        assert h.returncode == 0 and "examples:" in h.stdout
    assert cli().returncode == 2


@pytest.mark.parametrize(
    "entry",
    [["-m", "swarm_pymunk"], ["-c", "from swarm_pymunk.cli import main; raise SystemExit(main())"]],
)
def test_entry_points_agree(entry):
    r = subprocess.run([sys.executable, *entry, "--version"], capture_output=True, text=True)
    assert r.returncode == 0 and "swarm_pymunk" in r.stdout


def test_console_script_is_installed():
    exe = os.path.join(os.path.dirname(sys.executable), "swarm-pymunk")
    r = subprocess.run([exe, "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "run" in r.stdout


def test_cli_batch_uses_the_temp_factory_from_the_calling_thread_only(tmp_path_factory):
    """pytest's temp factory is not thread-safe: its first use makes the base directory,
    and a batch that made its directories inside worker threads failed there with
    FileExistsError whenever it came first in a (CI worker's) session."""

    class Recording:
        def __init__(self, factory):
            self.factory, self.threads = factory, []

        def mktemp(self, name, **kw):
            self.threads.append(threading.current_thread())
            return self.factory.mktemp(name, **kw)

    factory = Recording(tmp_path_factory)
    cases = {f"case{i}": (lambda d: ["--version"]) for i in range(6)}
    done = cli_batch(factory, cases)
    assert sorted(done) == sorted(cases)
    assert all(r.returncode == 0 and d.is_dir() for r, d in done.values())
    assert factory.threads == [threading.current_thread()] * len(cases)


def test_a_mass_the_controller_scales_away_is_said_and_is_so(root):
    """`--set robots.mass=2` alone changes nothing (nominal mass = mean): the command says so."""
    import numpy as np

    from swarm_pymunk import simulate

    fig4c = str(root / "scenarios/paper/fig4c-star-repulsion.yaml")
    said = cli("check", fig4c, "--set", "robots.mass=2")
    assert said.returncode == 0 and "robots.mass changes nothing here" in said.stderr
    mismatch = cli("check", fig4c, "--set", "robots.mass=2", "--set", "robots.nominal_mass=1")
    assert mismatch.returncode == 0 and "changes nothing" not in mismatch.stderr

    short = {"duration": 5.0}
    same = simulate(load_scenario(fig4c, short))
    with pytest.warns(UserWarning, match="changes nothing here"):
        heavy = load_scenario(fig4c, {**short, "robots.mass": 2.0})
    assert np.array_equal(simulate(heavy).positions, same.positions)  # as the warning says
    real = simulate(load_scenario(fig4c, {**short, "robots.mass": 2.0, "robots.nominal_mass": 1.0}))
    assert np.abs(real.positions[-1] - same.positions[-1]).max() > 0.1


def test_a_second_run_into_a_live_runs_directory_is_refused(tmp_path):
    """Two jobs given one --out: the second must not replace the files of the live first."""
    p, out, proc, err = _start_long_run(tmp_path)
    try:
        assert err.wait_for(SIMULATED_2S), err.text  # the first run is writing frames
        intruder = write(tmp_path, dict(SMALL, name="intruder"), "b.yaml")
        second = cli("run", str(intruder), "--out", str(out), "--quiet")
        assert second.returncode == 2, second.stderr
        assert "another run is writing into it" in one_error_line(second)
        assert json.loads((out / "manifest.json").read_text())["name"] == "small"
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=120)
    finally:
        proc.kill()
        proc.wait()
    err.thread.join(10)
    assert Result.load(out).status == "interrupted"  # the first run's frames are all there
    again = cli("run", str(p), "--set", "duration=0.5", "--out", str(out), "--video", "none")
    assert again.returncode == 0, again.stderr  # the lock went with the first process


def test_sigterm_during_render_leaves_no_partial_video(tmp_path):
    """SIGTERM (Slurm, `timeout`) while `render` encodes: like Ctrl-C, exit 1, nothing half-made."""
    import time

    p = write(tmp_path, dict(SMALL, duration=300.0))  # a video far longer than the wait
    out = tmp_path / "out"
    assert cli("run", str(p), "--out", str(out), "--video", "none", "--quiet").returncode == 0
    partial = out / ".video.partial.mp4"
    proc = subprocess.Popen(
        [sys.executable, "-m", "swarm_pymunk", "render", str(out), "--quiet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while not partial.exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)  # polling for a condition: the encoder has started writing
        assert partial.exists(), "the video was never started"
        proc.send_signal(signal.SIGTERM)
        _, stderr = proc.communicate(timeout=120)
    finally:
        proc.kill()
        proc.wait()
    assert proc.returncode == 1 and "interrupted" in stderr and "Traceback" not in stderr
    assert not partial.exists() and not (out / "video.mp4").exists()
    assert Result.load(out).status == "completed"  # the result itself is untouched
