"""Gyroscopic steering around sensed obstacles: against a hand computation, its power
F · v = 0, E of eq. 8 with the term on, locality, the hysteresis, the compiled twin, and bad
input through the command."""

import math
import warnings

import numpy as np
import pytest
import yaml
from conftest import cli, one_error_line

from swarm_pymunk import ScenarioWarning, load_scenario, simulate
from swarm_pymunk.laws import steering as st
from swarm_pymunk.laws import steering_forces as sf
from swarm_pymunk.laws import steering_kernels as sk
from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.run.sim import build_loop

CIRCLE = {"kind": "circle", "center": [3.0, 2.0], "radius": 1.5}
SEGMENT = {"kind": "segment", "a": [-4.0, -3.0], "b": [-1.0, -4.0], "radius": 0.2}
OBSTACLES = [
    CIRCLE,
    SEGMENT,
    {"kind": "box", "center": [-3.0, 3.0], "size": [2.0, 1.0], "angle": 0.6},
    {"kind": "polygon", "points": [[2.0, -2.0], [5.0, -3.0], [4.0, -5.0], [3.5, -3.0]]},
]
ARENA = {"kind": "walls", "box": [-7.0, -7.0, 7.0, 6.0]}


def scenario(obstacles=OBSTACLES, arena=ARENA, steer=None, **over):
    sc = {
        "robots": {"count": 1, "start": {"kind": "positions", "xy": [[0.0, 0.0]]}},
        "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 2.0},
        "obstacles": obstacles,
        "arena": arena,
        "control": {
            "interactions": [{"kind": "obstacle", "range": 1.5, "steer": steer or {"gain": 2.0}}]
        },
        **over,
    }
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ScenarioWarning)
        return load_scenario(sc)


def params(steer=None):
    return st.SteerParams.from_spec(scenario(steer=steer).control.obstacle)


def random_state(n, seed):
    """Positions in the arena (some inside obstacles), velocities, pulls, previous σ."""
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(-7, 7, n), rng.uniform(-7, 6, n)])
    v, pull = rng.normal(size=(n, 2)), rng.normal(size=(n, 2)) * 3
    previous = rng.integers(-1, 2, n).astype(np.int8)
    return q, v, pull, previous


def by_hand(gain, direction, band, reach, q, v, pull, previous, centre, radius):
    """The term of one robot near one disc, written out in scalars (no library code)."""
    dx, dy = q[0] - centre[0], q[1] - centre[1]
    r = math.hypot(dx, dy)
    d, nx, ny = r - radius, dx / r, dy / r
    if d >= reach:
        return 0.0, 0.0, 0
    sigma = direction
    if direction == 0:
        p = math.hypot(*pull)
        z = (pull[0] / p) * (-ny) - (pull[1] / p) * (-nx)  # pull × (direction to the surface)
        sigma = previous if previous != 0 and previous * z >= -band else (1 if z >= 0 else -1)
    x = min(max(d - reach / 2, 0.0) / (reach / 2), 1.0)  # 0 up to reach/2, 1 at the range
    w = (1 - x * x) ** 2
    return -gain * sigma * w * v[1], gain * sigma * w * v[0], sigma


@pytest.mark.parametrize(
    "direction, reach", [("ccw", None), ("cw", None), ("local", None), ("local", 4.0)]
)
def test_the_term_against_a_hand_computation_on_random_inputs(direction, reach):
    """reach: the steering's own range (`steer.range`; None: the interaction's, 1.5 m)."""
    steer = {"gain": 1.7, "direction": direction, "hysteresis": 0.2, "range": reach}
    sc = scenario(obstacles=[CIRCLE], arena=None, steer=steer)
    p = st.SteerParams.from_spec(sc.control.obstacle)
    assert p.range == (reach or 1.5)
    surfaces = Surfaces.from_scenario(sc.obstacles, sc.arena)
    q, v, pull, previous = random_state(400, seed=1)
    q = q[np.hypot(q[:, 0] - 3, q[:, 1] - 2) > 1e-3]
    n = len(q)
    sensed = 0
    for impl in (st, sk):
        term = impl.steer_term(p, surfaces, q, pull[:n], previous[:n])
        force = st.turn(term.rate, v[:n])
        for i in range(n):
            fx, fy, sigma = by_hand(
                1.7, p.direction, 0.2, p.range, q[i], v[i], pull[i], previous[i], (3, 2), 1.5
            )
            assert force[i] == pytest.approx([fx, fy], rel=1e-12, abs=1e-14)
            assert term.sigma[i] == sigma
            sensed += sigma != 0
    assert sensed > 40  # the sample reaches into the band


def test_power_is_zero_per_robot():
    surfaces = Surfaces.from_scenario(scenario().obstacles, scenario().arena)
    q, v, pull, previous = random_state(5000, seed=2)
    v = v * np.random.default_rng(3).lognormal(0, 3, (len(v), 1))  # speeds over decades
    for impl in (st, sk):
        term = impl.steer_term(params({"gain": 40.0}), surfaces, q, pull, previous)
        force = st.turn(term.rate, v)
        power = np.einsum("ij,ij->i", force, v)
        scale = np.hypot(*force.T) * np.hypot(*v.T)
        assert np.count_nonzero(scale) > 500
        assert np.all(np.abs(power) <= 1e-15 * scale)


def test_the_assembled_u_changes_by_a_force_across_each_velocity():
    """Through eq. 3 as a run builds it: u with the term minus u without is ⊥ v, per robot."""
    start = [[x, y] for x in (-5.5, -2.0, 1.0, 4.8) for y in (-5.2, -1.0, 3.5)]
    over = {"robots": {"count": 12, "radius": 0.1, "start": {"kind": "positions", "xy": start}}}
    on = scenario(steer={"gain": 3.0}, **over)
    off = yaml.safe_load(yaml.safe_dump(on.model_dump(mode="json")))
    off["control"]["interactions"][0]["steer"] = None
    off = load_scenario(off)
    q = np.asarray(start, dtype=float)
    v = np.random.default_rng(4).normal(size=q.shape)
    alive = np.ones(len(q), bool)
    u = {}
    for name, sc in (("on", on), ("off", off)):
        run = build_loop(sc)
        u[name] = run.loop.law.command(q, v, alive, 0, run.setup.shapes[0]).u
    du = u["on"] - u["off"]
    assert np.count_nonzero(np.hypot(*du.T)) >= 4  # robots near a surface are steered
    power = np.einsum("ij,ij->i", du, v)
    # u_on − u_off is F up to the rounding of the sum of the other terms
    scale = (np.hypot(*u["on"].T) + np.hypot(*u["off"].T)) * np.hypot(*v.T)
    assert np.all(np.abs(power) <= 4e-16 * scale)


def energy_run(dt, gain, reach=None):
    """20 ideal robots crossing a field of discs with the term on (no contacts, smooth push);
    reach: the steering's own range, m (None: the interaction's, 2 m)."""
    discs = [{"kind": "circle", "center": c, "radius": 0.8} for c in ([5, 0], [0, 5], [-5, 0])]
    sc = load_scenario(
        {
            "duration": 20,
            "physics": {"collisions": False, "dt": dt},
            "robots": {"count": 20, "radius": 0.2, "start": {"kind": "ring", "radius": 9}},
            "shape": {"kind": "circle", "center": [0, 0], "radius": 2.0},
            "obstacles": discs,
            "control": {
                "damping": 2.0,
                "interactions": [
                    {"kind": "repulsion", "range": 1.0, "cutoff": "smooth"},
                    {"kind": "obstacle", "range": 2.0, "steer": {"gain": gain, "range": reach}},
                ],
            },
        }
    )
    return simulate(sc)


@pytest.mark.parametrize("reach", [None, 5.0])
def test_energy_is_non_increasing_with_the_term_on_within_integration_error(reach):
    """With the steering's own range (5 m, beyond the push's 2 m) as with the default."""
    coarse, fine = energy_run(0.01, 4.0, reach), energy_run(0.0025, 4.0, reach)
    off = energy_run(0.01, 0.0)
    assert coarse.metrics["contacts"] == 0
    # the term acts: the trajectories differ from those without it
    assert np.abs(coarse.positions - off.positions).max() > 0.1
    e0 = coarse.series["energy"][0]
    for r in (coarse, fine):
        assert r.series["energy"][-1] < 0.05 * e0
    rise_coarse, rise_fine = (r.metrics["energy_increase_max"] for r in (coarse, fine))
    # the only rises are Euler's O(dt) error: small, and shrinking at least linearly with dt
    assert rise_coarse < 2e-3 * e0
    assert rise_fine <= rise_coarse / 3.5


@pytest.mark.parametrize("steer_range", [None, 3.0])
def test_locality_nothing_beyond_the_range_changes_a_bit(steer_range):
    """The range is the steering's own (`steer.range`) when set, else the interaction's."""
    sc = scenario()
    surfaces = Surfaces.from_scenario(sc.obstacles, sc.arena)
    extra = scenario(obstacles=[*OBSTACLES, {"kind": "circle", "center": [0, 0], "radius": 0.5}])
    more = Surfaces.from_scenario(extra.obstacles, extra.arena)
    q, v, pull, previous = random_state(3000, seed=5)
    reach = np.hypot(*q.T) - 0.5 < (steer_range or 1.5)  # the new disc is within range
    assert 100 < reach.sum() < len(q) - 100
    p = params({"gain": 2.0, "range": steer_range})
    for impl in (st, sk):
        base = impl.steer_term(p, surfaces, q, pull, previous)
        extra = impl.steer_term(p, more, q, pull, previous)
        assert np.array_equal(base.rate[~reach], extra.rate[~reach])
        assert np.array_equal(base.sigma[~reach], extra.sigma[~reach])
        assert not np.array_equal(base.rate[reach], extra.rate[reach])
        perm = np.random.default_rng(6).permutation(len(q))  # other robots never matter
        moved = impl.steer_term(p, surfaces, q[perm], pull[perm], previous[perm])
        assert np.array_equal(moved.rate, base.rate[perm])


def test_compiled_twin_matches_the_reference():
    surfaces = Surfaces.from_scenario(scenario().obstacles, scenario().arena)
    q, v, pull, previous = random_state(6000, seed=7)
    for steer in ({"gain": 2.5}, {"gain": 0.3, "direction": "cw"}, {"gain": 1.0, "hysteresis": 0}):
        p = params(steer)
        ref = st.steer_term(p, surfaces, q, pull, previous)
        fast = sk.steer_term(p, surfaces, q, pull, previous)
        assert np.allclose(fast.rate, ref.rate, rtol=1e-12, atol=1e-12)
        assert np.array_equal(fast.sigma, ref.sigma)
        assert np.count_nonzero(ref.sigma == -1) > 200
        assert np.count_nonzero(ref.sigma == 1) > (200 if p.direction != -1 else -1)


def test_local_direction_holds_within_the_hysteresis_band_and_flips_beyond():
    z = np.array([0.3, -0.1, 0.15, -0.19, -0.21, 0.1, 0.19, 0.25])
    sigma, seen = np.zeros(1, np.int8), []
    for zi in z:
        sigma = st.choose(np.array([zi]), np.array([True]), sigma, 0.2)
        seen.append(int(sigma[0]))
    assert seen == [1, 1, 1, 1, -1, -1, -1, 1]
    # leaving the range forgets the choice; the next surface is chosen afresh
    assert st.choose(np.array([-0.1]), np.array([False]), np.array([1], np.int8), 0.2)[0] == 0
    assert st.choose(np.array([-0.1]), np.array([True]), np.array([0], np.int8), 0.2)[0] == -1


def test_local_turns_towards_the_nearer_end_of_a_wall_across_the_pull():
    """A wall x = -6, y in [-5, 5]; the pull towards (12, 0): robots above the middle turn
    up (their velocity towards the wall turns counter-clockwise), robots below turn down."""
    wall = {"kind": "segment", "a": [-6.0, -5.0], "b": [-6.0, 5.0], "radius": 0.15}
    sc = scenario(obstacles=[wall], arena=None)
    surfaces = Surfaces.from_scenario(sc.obstacles, sc.arena)
    q = np.array([[-7.0, 3.0], [-7.0, -2.0]])
    pull = np.array([12.0, 0.0]) - q
    term = st.steer_term(params(), surfaces, q, pull, np.zeros(2, np.int8))
    force = st.turn(term.rate, np.array([[1.0, 0.0], [1.0, 0.0]]))
    assert force[0, 1] > 0 > force[1, 1]


BAD = {
    "negative-gain": ("control.interactions.1.steer={gain: -1.0}", "steer.gain", "-1"),
    "unknown-direction": ("control.interactions.1.steer={direction: left}", "direction", "left"),
    "hysteresis": ("control.interactions.1.steer={hysteresis: 1.5}", "hysteresis", "1.5"),
    "not-obstacle": ("control.interactions.0.steer={gain: 1.0}", "interactions.0.steer", "steer"),
    "negative-range": ("control.interactions.1.steer={range: -2.0}", "steer.range", "-2"),
    "zero-range": ("control.interactions.1.steer={range: 0}", "steer.range", "0"),
    "text-range": ("control.interactions.1.steer={range: far}", "steer.range", "far"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_steer_input_is_one_line_and_exit_2(case, tmp_path):
    setting, path, value = BAD[case]
    r = cli("check", "scenarios/physics/wall-in-the-way.yaml", "--set", setting, cwd=ROOT)
    assert r.returncode == 2
    line = one_error_line(r)
    assert f"control.interactions.{setting.split('.')[2]}." in line
    assert path in line and value in line


ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]


def test_pull_scaled_term_by_hand_and_its_power():
    """`scale: pull`: F = gain σ w min(‖k_s ∇f‖, ‖rest of u‖) J v / max(‖v‖, SLOW), across v."""
    sc = scenario(steer={"gain": 0.8, "scale": "pull", "direction": "ccw"})
    surfaces = Surfaces.from_scenario(sc.obstacles, sc.arena)
    p = st.SteerParams.from_spec(sc.control.obstacle)
    q, v, pull, _ = random_state(3000, seed=8)
    v[:300] *= 0.01  # some below SLOW, where the term is linear in v
    rest = np.random.default_rng(9).normal(size=q.shape) * 3  # the rest of u, m/s²
    for compiled, command in ((False, None), (True, None), (False, rest), (True, rest)):
        force = sf.Steering(p, surfaces, compiled).force(q, v, pull, command)
        rate = st.steer_term(p, surfaces, q, pull, np.zeros(len(q), np.int8)).rate
        cap = np.hypot(*pull.T) if command is None else np.hypot(*command.T)
        cap = np.minimum(cap, np.hypot(*pull.T))
        size = rate * cap / np.maximum(np.hypot(*v.T), st.SLOW)
        assert np.allclose(force, np.column_stack([-size * v[:, 1], size * v[:, 0]]), rtol=1e-12)
        power = np.einsum("ij,ij->i", force, v)
        assert np.all(np.abs(power) <= 1e-15 * np.hypot(*force.T) * np.hypot(*v.T))
        assert np.count_nonzero(force[:, 0]) > 300


def test_the_atlas_takes_the_steering_gain_as_a_factor():
    from swarm_pymunk.atlas.design import factors_for

    sc = load_scenario(ROOT / "scenarios/physics/wall-in-the-way.yaml")
    steer = {f.name: f for f in factors_for(sc, quick=True)}["steer"]
    assert steer.key == "control.interactions.1.steer.gain"
    assert 0.0 in steer.levels and steer.nominal == sc.control.obstacle.steer.gain
    plain = load_scenario(
        {
            "robots": {"count": 3, "start": {"kind": "ring", "radius": 5.0}},
            "shape": {"kind": "circle", "radius": 2.0},
        }
    )
    assert "steer" not in {f.name for f in factors_for(plain, quick=True)}


def test_diffdrive_steering_turns_the_offset_points_velocity(monkeypatch):
    """Eq. 3 acts on diff-drive offset points: the term gets their ṗ (not the bodies' v)."""
    from swarm_pymunk.robots import actuation

    seen, calls = {}, []
    controlled, force = actuation.DiffDriveActuation.controlled, sf.Steering.force

    def spy_controlled(self, state):
        seen["pv"], seen["v"] = out = controlled(self, state)
        seen["body"] = state.v
        return out

    def spy_force(self, q, v, pull, command=None):
        out = force(self, q, v, pull, command)
        calls.append((np.array_equal(v, seen["v"]), np.abs(v - seen["body"]).max(), out, v))
        return out

    monkeypatch.setattr(actuation.DiffDriveActuation, "controlled", spy_controlled)
    monkeypatch.setattr(sf.Steering, "force", spy_force)
    wall = {"kind": "segment", "a": [1.0, -3.0], "b": [1.0, 3.0], "radius": 0.1}
    sc = scenario(
        obstacles=[wall],
        arena=None,
        steer={"gain": 1.0, "scale": "pull"},
        duration=3.0,
        robots={
            "count": 2,
            "radius": 0.2,
            "model": {"kind": "diffdrive"},
            "start": {"kind": "positions", "xy": [[-0.5, 1.0], [-0.5, -1.2]]},
        },
        shape={"kind": "circle", "center": [6.0, 0.0], "radius": 2.0},
    )
    simulate(sc)
    assert calls and all(same for same, *_ in calls)
    assert max(gap for _, gap, *_ in calls) > 1e-3  # ṗ = v + L ω n(θ) differs from v
    steered = [(f, v) for *_, f, v in calls if np.abs(f).max() > 0]
    assert len(steered) > 10
    for f, v in steered:
        assert np.all(
            np.abs(np.einsum("ij,ij->i", f, v)) <= 1e-15 * np.hypot(*f.T) * np.hypot(*v.T)
        )


def test_the_compiled_stage_packs_the_static_surfaces_once(monkeypatch):
    """The run's steering stage packs its surfaces when built, not at every tick, and the
    term it gives is the one `steering_kernels.steer_term` gives on the unpacked surfaces."""
    from swarm_pymunk.laws import obstacle_kernels

    surfaces = Surfaces.from_scenario(scenario().obstacles, scenario().arena)
    p = params({"gain": 1.5, "range": 2.5})
    calls, pack = [], obstacle_kernels.pack
    monkeypatch.setattr(obstacle_kernels, "pack", lambda s: calls.append(1) or pack(s))
    stage = sf.Steering(p, surfaces, compiled=True)
    q, v, pull, _ = random_state(2000, seed=10)
    for _ in range(5):
        force = stage.force(q, v, pull)
    assert len(calls) == 1
    term = sk.steer_term(p, surfaces, q, pull, np.asarray(stage.sigma))
    assert np.array_equal(force, st.turn(term.rate, v))
    assert np.count_nonzero(term.rate) > 200
