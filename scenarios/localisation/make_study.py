"""Measure how much localisation error the law survives; draw docs/showcase/localisation-study.png.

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


KEYS = ("on_boundary_fraction", "boundary_error_max", "localisation_error_mean")
"""The metrics the table and the figure show."""


def summarise(got: dict) -> dict:
    """The runs as study -> level (a string) -> metric -> [mean, min, max] over the seeds."""
    out: dict = {}
    for name, cells in got.items():
        for x, runs in sorted(cells.items()):
            v = {k: np.array([r[k] for r in runs], dtype=float) for k in KEYS}
            level = ",".join(map(str, x)) if isinstance(x, tuple) else str(x)
            out.setdefault(name, {})[level] = {
                k: [float(a.mean()), float(a.min()), float(a.max())] for k, a in v.items()
            }
    return out


def _levels(cells: dict) -> list[str]:
    return sorted(cells, key=float)


def _ladder(ax: object, cells: dict, title: str) -> tuple:
    """On ∂S (left axis, 0..1) and the mean localisation error (right axis, log m)."""
    xs = _levels(cells)
    pos = np.arange(len(xs))
    on = np.array([cells[x]["on_boundary_fraction"] for x in xs])
    err = np.array([cells[x]["localisation_error_mean"] for x in xs])
    ax.plot(pos, on[:, 0], "o-", color="C0", label="on ∂S at the end (fraction)")
    ax.fill_between(pos, on[:, 1], on[:, 2], color="C0", alpha=0.2)
    ax.set_ylim(0, 1.05)
    ax.set_xticks(pos, [f"{float(x):g}" for x in xs])
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    right = ax.twinx()
    right.plot(pos, err[:, 0], "s--", color="C3", label="mean ‖q̂ − q‖ (m, right)")
    right.fill_between(pos, err[:, 1], err[:, 2], color="C3", alpha=0.2)
    right.set_yscale("log")
    right.set_ylim(0.005, 5.0)
    right.tick_params(axis="y", colors="C3")
    return ax, right


def draw(stats: dict) -> None:
    """docs/showcase/localisation-study.png: mean over the seeds with their range."""
    fig = Figure(figsize=(17, 4.2))
    axes = fig.subplots(1, 4)
    left, right = _ladder(axes[0], stats["encoder"], "odometry only: encoder noise σ_e (m/√s)")
    _ladder(axes[1], stats["count"], "σ_e = 0.01 m/√s, beacons at 2 Hz: how many")
    _ladder(axes[2], stats["rate"], "σ_e = 0.01 m/√s, 4 beacons: rate (Hz)")
    handles = left.get_legend_handles_labels()[0] + right.get_legend_handles_labels()[0]
    labels = left.get_legend_handles_labels()[1] + right.get_legend_handles_labels()[1]
    axes[0].legend(handles, labels, fontsize=7, loc="lower left")
    ax = axes[3]
    crowd = stats["crowd"]
    counts = sorted({int(k.split(",")[0]) for k in crowd})
    for contact, colour in (("True", "C3"), ("False", "C0")):
        drift = [crowd[f"{c},{contact}"]["localisation_error_mean"][0] for c in counts]
        label = "contact" if contact == "True" else "no contact (bodies pass through)"
        ax.plot(counts, drift, "o-", color=colour, label=label)
    ax.set_title("dense crowd, noiseless encoders: mean drift at 30 s (m)", fontsize=9)
    ax.set_xlabel("robots in the r = 3 m circle (47 fit side by side)")
    ax.set_ylim(0, None)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    OUT.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(fig).print_png(OUT / "localisation-study.png")


def main() -> None:
    """Run the studies (or read a saved summary), print a table, draw the figure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=2)
    parser.add_argument("--duration", type=float, default=70.0)
    parser.add_argument("--redraw", action="store_true", help="draw the saved summary again")
    a = parser.parse_args()
    saved = HERE / "study.json"
    if a.redraw:
        stats = json.loads(saved.read_text())
    else:
        with tempfile.TemporaryDirectory() as tmp:
            stats = summarise(study(a.seeds, a.duration, Path(tmp)))
        saved.write_text(json.dumps(stats, indent=1) + "\n")
    for name, cells in stats.items():
        for level, row in cells.items():
            text = "  ".join(f"{k} {m:.3g} [{lo:.3g}, {hi:.3g}]" for k, (m, lo, hi) in row.items())
            print(f"{name:8s} {level:12s} {text}")
    draw(stats)


if __name__ == "__main__":
    main()
