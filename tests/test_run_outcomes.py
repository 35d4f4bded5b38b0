"""How a run ends: failed (any error inside it), interrupted (Ctrl-C, SIGTERM); its progress bar."""

import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from swarm_pymunk import Result, ScenarioError, load_scenario, simulate
from swarm_pymunk.run.sim import build_loop, make_world, run_to_result


def small(**over):
    block = {
        "duration": 2.0,
        "robots": {"count": 12, "start": {"kind": "ring", "radius": 8}},
        "shape": {"kind": "circle", "radius": 5},
        "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
        "record": {"every": 0.1},
    }
    block.update(over)
    return load_scenario(block)


class FailingEngine:
    """The real pymunk world, whose Chipmunk step raises from physics step `at` on."""

    def __init__(self, world, at):
        self.world, self.at, self.steps = world, at, 0

    def step(self):
        if self.steps >= self.at:
            raise RuntimeError(f"engine fault injected at step {self.steps}")
        self.steps += 1
        self.world.step()

    def __getattr__(self, name):
        return getattr(self.world, name)


def test_an_error_inside_the_run_is_a_failed_result_with_its_frames():
    sc = small()
    run = build_loop(sc, world=lambda s, setup: FailingEngine(make_world(s, setup), 95))
    r = run_to_result(run)
    assert r.status == "failed"
    assert r.reason == "RuntimeError: engine fault injected at step 95"
    # frames every 10 steps up to step 90, all kept, with their metrics
    np.testing.assert_allclose(r.times, np.arange(10) * 0.1, atol=1e-12)
    assert np.isfinite(r.positions).all() and r.series["energy"].shape == (10,)
    failure = [e for e in r.events if e["kind"] == "failure"]
    assert failure and "RuntimeError" in failure[0]["traceback"]
    assert failure[0]["t"] == pytest.approx(0.95)
    assert r.metrics["final_time"] == pytest.approx(0.9)
    # and the same run without the fault completes, so the fault is what failed it
    assert simulate(sc).status == "completed"


def unvalidated(sc, **physics):
    """`sc` with physics values that validation refuses (a Scenario built around them, as an
    API user could): what the loop does if one gets through."""
    return sc.model_copy(update={"physics": sc.physics.model_copy(update=physics)})


def test_an_engine_that_refuses_a_value_is_a_failed_result_not_a_traceback():
    with pytest.raises(ScenarioError, match="physics.iterations"):
        small(physics={"iterations": 10**11})  # validation refuses it first (at most 1000)
    r = simulate(unvalidated(small(), iterations=10**11))  # Chipmunk's solver takes an int32
    assert r.status == "failed" and r.reason.startswith("OverflowError")
    assert len(r.times) == 0 and r.positions.shape == (0, 12, 2)
    assert r.metrics == {"wall_time": r.metrics["wall_time"]}


def test_a_huge_speed_limit_is_no_limit_not_an_overflow():
    with pytest.raises(ScenarioError, match="physics.max_speed"):
        small(physics={"max_speed": 1e308})  # validation refuses it first (at most 1e6)
    assert simulate(unvalidated(small(), max_speed=1e308)).status == "completed"


def test_an_infeasible_start_still_raises_before_the_run():
    with pytest.raises(ScenarioError, match="robots.start"):
        simulate(small(robots={"count": 2, "start": {"kind": "positions", "xy": [[0, 0]] * 2}}))


CHILD = textwrap.dedent(
    """
    import sys
    from swarm_pymunk import load_scenario, simulate
    sc = load_scenario({{
        "duration": 600.0,
        "robots": {{"count": 30, "start": {{"kind": "ring", "radius": 19}}}},
        "shape": {{"kind": "star", "radius": 14}},
        "control": {{"interactions": [{{"kind": "repulsion", "range": 2.0}}]}},
    }})
    r = simulate(sc, progress=True)
    r.save({out!r})
    print("status", r.status, flush=True)
    """
)


def run_child_until_running(out):
    """Start a long run in a child and return it once its progress bar shows steps done."""
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD.format(out=str(out))],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    seen = b""
    while b"real time" not in seen:  # drawn only after steps ran: handlers are installed
        byte = child.stderr.read(1)
        assert byte, f"the child ended early: {seen.decode(errors='replace')}"
        seen += byte
    return child, seen


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_sigterm_and_ctrl_c_stop_the_run_and_keep_its_frames(tmp_path, sig):
    child, seen = run_child_until_running(tmp_path / "r")
    assert b"compiling" in seen  # the first step (kernel compile or cache load) says so
    child.send_signal(sig)
    out, err = child.communicate(timeout=120)
    assert child.returncode == 0, err.decode(errors="replace")
    assert out.decode().strip() == "status interrupted"
    r = Result.load(tmp_path / "r")
    assert r.status == "interrupted"
    assert r.reason.startswith(f"interrupted by {sig.name} at t = ")
    assert len(r.times) >= 2 and r.times[-1] < 600.0
    assert np.isfinite(r.positions[-1]).all()
    assert b"TqdmWarning" not in err and b"ETA -" not in err


def test_the_progress_bar_counts_whole_steps_and_ends_at_100_percent():
    code = textwrap.dedent(
        """
        import warnings
        warnings.simplefilter("error")
        from swarm_pymunk import load_scenario, simulate
        sc = load_scenario({
            "duration": 7.77, "physics": {"dt": 0.003},
            "robots": {"count": 3, "start": {"kind": "ring", "radius": 6}},
            "shape": {"kind": "circle", "radius": 5},
        })
        print(simulate(sc, progress=True).status)
        """
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "completed"
    final = p.stderr.replace("\r", "\n").strip().splitlines()[-1]
    assert final.startswith("scenario: 100%") and "7.8/7.8 s" in final, final
    assert "TqdmWarning" not in p.stderr and "ETA -" not in p.stderr


def test_the_compiled_state_check_agrees_with_numpy():
    """kernels.state_within against the expression it replaced, on states that pass and fail."""
    from swarm_pymunk.laws.tick_kernels import state_within

    rng = np.random.default_rng(5)
    for trial in range(200):
        q = rng.normal(0, 10, (50, 2))
        v = rng.normal(0, 3, (50, 2))
        i = int(rng.integers(50))
        match trial % 5:
            case 1:
                v[i] = [40.0, 0.0]  # too fast for the limit below
            case 2:
                q[i, 1] = np.nan
            case 3:
                v[i, 0] = np.inf
            case 4:
                q[i, 0] = -np.inf
        limit2 = 30.0**2
        speed2 = v[:, 0] ** 2 + v[:, 1] ** 2
        expected = bool(speed2.max() <= limit2 and np.isfinite(q).all())
        assert state_within(q, v, limit2) is expected
        assert expected == (trial % 5 == 0 and speed2.max() <= limit2)
