"""Each scenarios/localisation/ file shows the effect its comment names, run through the command.

* fig4e-odometry: dead reckoning drifts, the believed formation is on ∂S but the true one is
  not (and degrades as the drift grows);
* fig4e-beacons: the same odometry fused with four beacons holds the formation as perfect
  localisation does;
* dense-crowd-odometry: noiseless encoders, yet contact makes wheels slip and bodies slide,
  so the estimates drift more than the same robots' without contact.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import cli

from swarm_pymunk.results.result import Result

HERE = Path(__file__).resolve().parents[1] / "scenarios" / "localisation"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """name -> Result of each run through `swarm-pymunk run` (no video: the tests read data)."""
    out = tmp_path_factory.mktemp("localisation")
    cases = {
        "odometry": ("fig4e-odometry.yaml", []),
        "beacons": ("fig4e-beacons.yaml", []),
        "crowd": ("dense-crowd-odometry.yaml", []),
        "crowd-apart": ("dense-crowd-odometry.yaml", ["--set", "physics.collisions=false"]),
    }
    got = {}
    for name, (file, extra) in cases.items():
        r = cli(
            "run", str(HERE / file), "--out", str(out / name), "--quiet", "--video", "none", *extra
        )
        assert r.returncode == 0, r.stderr
        got[name] = Result.load(out / name)
    return got


def test_fig4e_on_odometry_alone_drifts_and_the_true_formation_degrades(runs):
    r = runs["odometry"]
    m, err = r.metrics, r.series["localisation_error_mean"]
    assert r.ok and m["contacts"] == 0  # drift without any contact
    early = err[np.searchsorted(r.times, 30.0)]
    assert err[-1] > 1.3 * early > 0  # the drift grows (measured: 0.21 m at 30 s, 0.31 m at 150 s)
    assert m["boundary_error_max_belief"] < 0.1  # where they believe they are: on ∂S
    assert m["boundary_error_max"] > 0.3  # where they are: off it
    assert m["on_boundary_fraction"] < 0.7


def test_fig4e_with_four_beacons_holds_the_formation(runs):
    r, odo = runs["beacons"], runs["odometry"]
    m = r.metrics
    assert r.ok and m["on_boundary_fraction"] == 1.0
    assert m["boundary_error_max"] < 0.1
    assert (
        r.series["localisation_error_max"].max() < 0.1
    )  # centimetres all run long (measured: 7 cm)
    assert m["localisation_error_mean"] < odo.metrics["localisation_error_mean"] / 10
    # fusing only shrinks the covariance: below the heading variance of dead reckoning alone,
    # (2 σ_e² / b² + σ_θ²) T (the heading of a robot at rest is unobservable from ranges)
    spec, b = r.scenario.robots.localisation, r.scenario.robots.model.wheel_base
    alone = (2 * spec.encoder_std**2 / b**2 + spec.heading_std**2) * r.times[-1]
    assert np.isfinite(r.covariance_traces).all() and r.covariance_traces[-1].max() < alone


def test_contact_makes_noiseless_odometry_drift_in_a_dense_crowd(runs):
    crowd, apart = runs["crowd"], runs["crowd-apart"]
    assert crowd.ok and apart.ok
    assert crowd.metrics["contacts_robot_robot"] > 500 and apart.metrics["contacts"] == 0
    assert crowd.metrics["localisation_error_mean"] > 2 * apart.metrics["localisation_error_mean"]
