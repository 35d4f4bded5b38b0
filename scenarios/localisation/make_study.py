"""Measure how much localisation error the law survives; draw docs/showcase/localisation-*.png.

    python scenarios/localisation/make_study.py [--seeds 2] [--duration 70]

Every run goes through the command (`swarm-pymunk run ... --set ...`, no video), one at a
time; the numbers are each run's final metrics (metrics.json). Three studies:

1. odometry only (fig4e-odometry.yaml, heading_std 0): encoder noise σ_e from 0 to 0.01 m/√s;
2. beacons (fig4e-beacons.yaml) with strong encoder noise σ_e = 0.01 m/√s: 1 to 4 beacons
   at 2 Hz, and 4 beacons at 0.1, 0.5 and 2 Hz;
3. contact density (dense-crowd-odometry.yaml, noiseless encoders): 30, 90 and 160 robots in the
   same circle, with and without contact.

Success is the scenario's own criterion: every robot within metrics.tolerance (0.1 m) of ∂S
at the end (on_boundary_fraction = 1).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

HERE = Path(__file__).resolve().parent
OUT = HERE.parent.parent / "docs" / "showcase"
ENCODERS = [0.0, 0.001, 0.003, 0.01]
ANCHORS = [[-35.0, -35.0], [35.0, -35.0], [35.0, 35.0], [-35.0, 35.0]]
RATES = [0.1, 0.5]  # and 2 Hz: the count study's 4 beacons
CROWDS = [30, 90, 160]


def run(file: str, sets: dict, out: Path) -> dict:
    """The final metrics of one run of scenarios/localisation/`file` with `sets`."""
    args = [sys.executable, "-m", "swarm_pymunk", "run", str(HERE / file), "--out", str(out)]
    for key, value in sets.items():
        args += ["--set", f"{key}={json.dumps(value)}"]
    subprocess.run([*args, "--quiet", "--video", "none"], check=True)
    return json.loads((out / "metrics.json").read_text())


def study(seeds: int, duration: float, tmp: Path) -> dict:
    """Every run's metrics, by study."""
    got: dict = {"encoder": {}, "count": {}, "rate": {}, "crowd": {}}
    n = 0

    def one(file: str, sets: dict) -> dict:
        nonlocal n
        n += 1
        return run(file, sets, tmp / f"r{n}")

    for seed in range(seeds):
        base = {"seed": seed, "duration": duration}
        for e in ENCODERS:
            sets = {**base, "robots.localisation.encoder_std": e}
            sets["robots.localisation.heading_std"] = 0.0
            got["encoder"].setdefault(e, []).append(one("fig4e-odometry.yaml", sets))
        noisy = {**base, "robots.localisation.encoder_std": 0.01}
        noisy["robots.localisation.heading_std"] = 0.0
        for k in range(1, 5):
            sets = {**noisy, "robots.localisation.anchors": ANCHORS[:k]}
            got["count"].setdefault(k, []).append(one("fig4e-beacons.yaml", sets))
        for rate in RATES:
            sets = {**noisy, "robots.localisation.rate": rate}
            got["rate"].setdefault(rate, []).append(one("fig4e-beacons.yaml", sets))
        got["rate"].setdefault(2.0, []).append(got["count"][4][-1])
        for count in CROWDS:
            for contact in (True, False):
                sets = {"seed": seed, "robots.count": count, "physics.collisions": contact}
                got["crowd"].setdefault((count, contact), []).append(
                    one("dense-crowd-odometry.yaml", sets)
                )
    return got


def _stat(runs: list[dict], key: str) -> tuple[float, float, float]:
    v = np.array([r[key] for r in runs], dtype=float)
    return float(v.mean()), float(v.min()), float(v.max())


def draw(got: dict) -> None:
    """docs/showcase/localisation-study.png: four panels, mean with the seeds' range."""
    fig = Figure(figsize=(16, 4.0))
    axes = fig.subplots(1, 4)
    panels = [
        ("encoder", "odometry only: encoder noise σ_e (m/√s)", "on_boundary_fraction"),
        ("count", "beacons at 2 Hz, σ_e = 0.01 m/√s: count", "on_boundary_fraction"),
        ("rate", "4 beacons, σ_e = 0.01 m/√s: rate (Hz)", "on_boundary_fraction"),
    ]
    for ax, (name, title, key) in zip(axes, panels, strict=False):
        xs = sorted(got[name])
        for metric, colour, label in (
            (key, "C0", "on ∂S (fraction)"),
            ("localisation_error_mean", "C3", "mean ‖q̂ − q‖ (m)"),
        ):
            s = np.array([_stat(got[name][x], metric) for x in xs])
            pos = np.arange(len(xs))
            ax.plot(pos, s[:, 0], "o-", color=colour, label=label)
            ax.fill_between(pos, s[:, 1], s[:, 2], color=colour, alpha=0.2)
        ax.set_xticks(np.arange(len(xs)), [f"{x:g}" for x in xs])
        ax.set_title(title, fontsize=9)
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="center left")
    ax = axes[3]
    for contact, colour in ((True, "C3"), (False, "C0")):
        s = np.array([_stat(got["crowd"][(c, contact)], "localisation_error_mean") for c in CROWDS])
        ax.plot(CROWDS, s[:, 0], "o-", color=colour, label="contact" if contact else "no contact")
        ax.fill_between(CROWDS, s[:, 1], s[:, 2], color=colour, alpha=0.2)
    ax.set_title("dense crowd, noiseless odometry: mean drift (m)", fontsize=9)
    ax.set_xlabel("robots in the r = 3 m circle (47 fit side by side)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    OUT.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(fig).print_png(OUT / "localisation-study.png")


def main() -> None:
    """Run the studies, print a table, draw the figure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=2)
    parser.add_argument("--duration", type=float, default=70.0)
    a = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        got = study(a.seeds, a.duration, Path(tmp))
    keys = ("on_boundary_fraction", "boundary_error_max", "localisation_error_mean")
    for name, cells in got.items():
        for x, runs in sorted(cells.items()):
            row = "  ".join(
                f"{k} {_stat(runs, k)[0]:.3g} [{_stat(runs, k)[1]:.3g}, {_stat(runs, k)[2]:.3g}]"
                for k in keys
            )
            print(f"{name:8s} {x!s:14s} {row}")
    draw(got)


if __name__ == "__main__":
    main()
