"""Fuzz the commands with hostile inputs, family by family, and judge each case.

Each family is a function `(random.Random, case directory) -> Case`: it writes the files
a case needs (scenarios, sweep files, masks, a result directory to damage) and returns the
command to run. A case is generated from the run's seed, the family's name and its index,
so `--seed S --family F --index I` rebuilds one case exactly. Every case runs through
`python -m swarm_pymunk` in a subprocess with a timeout.

The verdict of a case:

    ok       exit 0; or exit 2 with one error line (warnings aside) and no traceback;
             or exit 1 whose one line says the run failed or was interrupted
    defect   a traceback; exit 1 "unexpected ..."; another exit code; more or fewer
             than one error line on a failing exit; a timeout (a hang); a result
             directory holding a file its manifest does not vouch for (mixed)

The families `motion` and `localisation` cover moving shapes and obstacles, blends,
feed-forward and the localisation kinds through check, run, a two-value sweep and render.
A new family is one function added to FAMILIES: build the
scenario with `base(r)`, change what the family is about, `write(d, "s.yaml", data)`, and
return `Case(["check", "s.yaml"])` or a run. `Case.after` may check the files left behind.

    python benchmarks/fuzz_commands.py --cases 4 --seed 1           # 4 cases per family
    python benchmarks/fuzz_commands.py --family bounds --cases 20
    python benchmarks/fuzz_commands.py --family text --index 3 --keep  # one case, kept

Prints one line per defect and a JSON summary (cases, verdicts per family, the load).
Not collected by pytest (it is not under tests/).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

HOSTILE = [0, -1, 1e308, float("nan"), float("inf"), "x", True, None, [], 1e-300, 10**30]
"""Values a number field may be given by mistake or malice."""


@dataclass
class Case:
    """One command to run, in the case's directory.

    Attributes:
        args: the command's arguments (after `swarm-pymunk`).
        timeout: seconds after which the case is a hang.
        after: checks of the files left behind; returns a defect or None.
        fast: a refusal expected in seconds (a bound's pre-check): a slower exit 2 is a
            defect too.
    """

    args: list[str]
    timeout: float = 120.0
    after: Callable[[Path], str | None] | None = None
    fast: bool = False
    setup: list[list[str]] = field(default_factory=list)


def write(d: Path, name: str, data: Any) -> str:
    (d / name).write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False))
    return name


def hostile(r: random.Random, sane: Any, p: float = 0.15) -> Any:
    """`sane` most of the time, a hostile value with probability p."""
    return r.choice(HOSTILE) if r.random() < p else sane


def base(r: random.Random, count: int = 6) -> dict[str, Any]:
    """A small valid scenario that runs in a second or two."""
    return {
        "name": "fuzz",
        "duration": r.choice([0.2, 0.3, 0.5]),
        "robots": {"count": count, "start": {"kind": "ring", "radius": 12}},
        "shape": {"kind": "circle", "radius": 10},
        "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
    }


def run_or_check(r: random.Random, d: Path, data: dict[str, Any]) -> Case:
    write(d, "s.yaml", data)
    if r.random() < 0.5:
        return Case(["check", "s.yaml"])
    return Case(["run", "s.yaml", "--video", "none", "--quiet", "--out", "o"], after=vouched("o"))


def vouched(out: str) -> Callable[[Path], str | None]:
    """The result directory `out` holds only files its manifest lists (or none at all)."""

    def check(d: Path) -> str | None:
        where = d / out
        if not (where / "manifest.json").exists():
            return None
        files = json.loads((where / "manifest.json").read_text()).get("files", {})
        extra = sorted(
            p.name
            for p in where.iterdir()
            if p.name not in files and p.name != "manifest.json" and not p.name.startswith(".")
        )
        return f"mixed result directory: {extra} not in the manifest" if extra else None

    return check


# --- families -----------------------------------------------------------------------------


def diffdrive(r: random.Random, d: Path) -> Case:
    s = base(r)
    s["robots"]["radius"] = 0.105
    s["robots"]["model"] = {
        "kind": "diffdrive",
        "wheel_base": hostile(r, r.choice([0.1, 0.16, 0.3])),
        "offset": hostile(r, r.choice([0.02, 0.05, 0.2])),
    }
    return run_or_check(r, d, s)


def obstacles(r: random.Random, d: Path) -> Case:
    s = base(r)
    s["obstacles"] = [
        {
            "kind": "circle",
            "center": [hostile(r, r.uniform(-15, 15)), r.uniform(-15, 15)],
            "radius": hostile(r, r.choice([0.5, 1.0, 3.0])),
        }
        for _ in range(r.choice([1, 2, 5]))
    ]
    law: dict[str, Any] = {"kind": "obstacle", "range": hostile(r, r.choice([1.0, 2.0]))}
    if r.random() < 0.7:
        law["steer"] = {
            "gain": hostile(r, r.choice([0.5, 1.0, 5.0])),
            "scale": r.choice(["pull", "velocity", "nope"]),
            "direction": r.choice(["local", "cw", "ccw"]),
        }
    s["control"]["interactions"].append(law)
    if r.random() < 0.3:
        s["obstacles"].append(
            {"kind": "segment", "a": [-6.0, -5.0], "b": [-6.0, hostile(r, 5.0)], "radius": 0.15}
        )
    return run_or_check(r, d, s)


def walls_events(r: random.Random, d: Path) -> Case:
    s = base(r)
    s["arena"] = {"kind": "walls", "box": r.choice([[-20, -20, 20, 20], [-5, -5, 5, 5]])}
    if r.random() < 0.6:
        s["events"] = [
            {"kind": "remove_robots", "at": hostile(r, 0.1), "count": r.choice([1, 2, 30])}
        ]
    if r.random() < 0.6:
        s["schedule"] = [
            {"at": hostile(r, at), "shape": {"kind": "circle", "radius": 5}}
            for at in r.sample([0.05, 0.1, 5.0, 0.0], r.choice([1, 2]))
        ]
    return run_or_check(r, d, s)


def text(r: random.Random, d: Path) -> Case:
    s = base(r)
    chars = r.choice(["A", "AB", "$5 or $10", "I\nI", "A\tB", "é", "∑", " ", "W" * 40, "a\x00b"])
    s["shape"] = {"kind": "text", "text": chars, "height": hostile(r, r.choice([4, 8, 40]))}
    return run_or_check(r, d, s)


def polygon(r: random.Random, d: Path) -> Case:
    s = base(r)
    n = r.choice([3, 5, 8, 2, 1])
    pts = [[round(r.uniform(-9, 9), 1), round(r.uniform(-9, 9), 1)] for _ in range(n)]
    if r.random() < 0.2:
        pts[0][0] = hostile(r, pts[0][0], 1.0)
    s["shape"] = {"kind": "polygon", "points": pts}
    return run_or_check(r, d, s)


def image(r: random.Random, d: Path) -> Case:
    from PIL import Image

    size = r.choice([(48, 48), (1, 1), (3, 200)])
    im = Image.new("L", size, 255)
    im.paste(0, (size[0] // 6, size[1] // 6, size[0] * 2 // 3, size[1] * 3 // 4))
    mode = r.choice(["L", "P", "CMYK", "RGBA", "I;16", "1"])
    im = im.convert(mode) if mode != "I;16" else im.convert("I").convert("I;16")
    name = r.choice(["m.png", "m.tif", "m.jpg"])
    try:
        im.save(d / name)
    except OSError:  # a mode this format cannot hold
        im.convert("L").save(d / name)
    if r.random() < 0.2:  # a damaged file
        data = (d / name).read_bytes()
        (d / name).write_bytes(data[: len(data) // 2])
    s = base(r)
    s["shape"] = {"kind": "image", "path": name, "height": hostile(r, 8.0)}
    return run_or_check(r, d, s)


def sweeps(r: random.Random, d: Path) -> Case:
    write(d, "s.yaml", base(r))
    values = r.choice(
        [
            [1.0, 2.0],
            {"logspace": [0, hostile(r, 400, 0.5), 3]},
            {"linspace": [0, 1, hostile(r, 2, 0.5)]},
            [],
            [0.5, "x"],
        ]
    )
    key = r.choice(["control.damping", "robots.count", "duration", "no.such.key"])
    spec: dict[str, Any] = {"base": "s.yaml", "parameters": {key: values}}
    if r.random() < 0.3:
        spec["seeds"] = hostile(r, 2, 0.5)
    write(d, "sw.yaml", spec)
    return Case(["sweep", "sw.yaml", "--workers", "1", "--quiet", "--out", "sw"], timeout=240)


def atlas(r: random.Random, d: Path) -> Case:
    write(d, "s.yaml", base(r))
    opts = r.choice(
        [
            ["--precision", r.choice(["0", "1", "0.5", "x"])],
            ["--budget", r.choice(["-1", "0", "x"])],
            ["--only", r.choice(["", "nope", ",,"])],
            ["--out", r.choice(["s.yaml", "/dev/null"])],
        ]
    )
    if "--out" not in opts:  # valid options would start a study of minutes: refuse its --out
        (d / "taken").write_text("a file")
        opts += ["--out", "taken"]
    return Case(["atlas", "s.yaml", "--quick", "--workers", "1", "--quiet", "--no-videos", *opts])


def store(r: random.Random, d: Path) -> Case:
    write(d, "s.yaml", base(r))
    victim = r.choice(
        ["metrics.json", "trajectory.chunks.jsonl", "manifest.json", "scenario.yaml", "events.json"]
    )
    how = r.choice(["half", "empty", "garbage"])

    def damage(d: Path) -> None:
        path = d / "o" / victim
        data = path.read_bytes() if path.exists() else b""
        broken = {"half": data[: len(data) // 2], "empty": b"", "garbage": b"\x00\xff{"}
        path.write_bytes(broken[how])

    return Case(
        ["render", "o", "--quiet", "--gif"],
        setup=[["run", "s.yaml", "--video", "none", "--quiet", "--out", "o"], damage],  # type: ignore[list-item]
    )


def render(r: random.Random, d: Path) -> Case:
    write(d, "s.yaml", base(r))
    size = r.choice(["333x201", "640x480", "1x1", "abc", "0x0", "99999x99999"])
    out = r.choice([[], ["--gif"]])
    return Case(
        ["render", "o", "--quiet", "--size", size, *out],
        setup=[["run", "s.yaml", "--video", "none", "--quiet", "--out", "o"]],
        after=vouched("o"),
    )


def bounds(r: random.Random, d: Path) -> Case:
    """Values that would drive a loop or an allocation past its cap: refused fast."""
    s = base(r)
    which = r.choice(
        [
            "count",
            "duration",
            "polygon",
            "text",
            "range",
            "events",
            "schedule",
            "seeds",
            "logspace",
            "image",
        ]
    )
    if which == "count":
        s["robots"]["count"] = r.choice([10**9, 10**7 * 3])
    elif which == "duration":
        s["duration"] = r.choice([1e12, 1e9])
        s["physics"] = {"dt": r.choice([0.01, 1e-9])}
    elif which == "polygon":
        n = r.choice([2_000_000, 500_000])
        s["shape"] = {"kind": "polygon", "points": [[i % 7, (i * 3) % 11] for i in range(n)]}
    elif which == "text":
        s["shape"] = {"kind": "text", "text": "W" * r.choice([100_000, 10_000]), "height": 8}
    elif which == "range":
        s["control"]["interactions"][0]["range"] = r.choice([1e-12, 1e-300, 1e12])
    elif which == "events":
        s["events"] = [
            {"kind": "remove_robots", "at": 0.1 + i * 1e-6, "count": 1} for i in range(20_000)
        ]
    elif which == "schedule":
        s["schedule"] = [
            {"at": 0.1 + i * 1e-6, "shape": {"kind": "circle", "radius": 5}} for i in range(2_000)
        ]
    elif which == "image":
        from PIL import Image

        Image.new("1", (r.choice([30_000, 60_000]), 20_000), 1).save(d / "big.png")
        s["shape"] = {"kind": "image", "path": "big.png", "height": 8}
    if which in ("seeds", "logspace"):
        write(d, "s.yaml", s)
        spec: dict[str, Any] = {"base": "s.yaml"}
        if which == "seeds":
            spec["seeds"], spec["parameters"] = r.choice([10**9, 10**12]), {}
        else:
            spec["parameters"] = {"control.damping": {"logspace": [0, 1, r.choice([10**9, 10**7])]}}
        write(d, "sw.yaml", spec)
        return Case(["sweep", "sw.yaml", "--workers", "1", "--quiet", "--out", "sw"], fast=True)
    write(d, "s.yaml", s)
    return Case(["check", "s.yaml"], fast=True)


def _hostility(r: random.Random) -> Callable[..., Any]:
    """`h(sane, p)`: `hostile(r, sane, p)` in a wild case, `sane` in a calm one (half the cases).

    A case with hostile values everywhere stops at the schema's first refusal; the calm
    cases keep every value sane but the one structural choice, so they reach preflight and
    the run.
    """
    wild = r.random() < 0.5
    return lambda sane, p=0.15: hostile(r, sane, p) if wild else sane


def _motion(
    r: random.Random, obstacles: int, h: Callable[..., Any], rigid: bool = False
) -> dict[str, Any]:
    """A motion of any kind, now and then with a hostile value (`h`: see `_hostility`)."""
    calm = h("calm", 1.0) == "calm"  # a calm case: mostly sane motions, to reach the deeper checks
    kind = r.choice(["linear", "linear", "waypoints", "waypoints", "follow"])
    if kind == "linear":
        m: dict[str, Any] = {"kind": "linear"}
        if r.random() < 0.7:
            m["velocity"] = [h(r.uniform(-0.5, 0.5)), h(r.uniform(-0.5, 0.5))]
        if r.random() < 0.3:
            m["speed"] = h(r.choice([0.0, 0.1, 5.0] + ([] if calm else [1e4])), 0.3)
        if r.random() < 0.5:
            m["angular_velocity"] = h(r.choice([0.05, -0.3, 2.0] + ([] if calm else [999.0])), 0.3)
        if r.random() < 0.5:
            m["scale_rate"] = h(
                r.choice([0.01, -0.2, 0.5] + ([] if calm else [999.0, -1000.0, 1000.0])), 0.3
            )
        if r.random() < 0.3:
            m["pivot"] = [h(1.0), r.choice([0.0, 50.0] + ([] if calm else [-1e6]))]
        if rigid and calm:
            m.pop("scale_rate", None)
        return m
    if kind == "waypoints":
        n = r.choice([2, 3, 5]) if calm else r.choice([1, 2, 3, 5])
        ts = sorted(r.uniform(0, 6) for _ in range(n))
        if not calm and r.random() < 0.25:
            r.shuffle(ts)  # out of order
        if not calm and r.random() < 0.2 and n > 1:
            ts[1] = ts[0]  # a duplicate time
        points = [
            {
                "t": h(round(t, 2), 0.1),
                "offset": [h(round(r.uniform(-3, 3), 2), 0.1), round(r.uniform(-3, 3), 2)],
                **({"angle": h(r.uniform(-3, 3), 0.2)} if r.random() < 0.5 else {}),
                **(
                    {
                        "scale": h(
                            r.choice([0.5, 1.0, 1.5] + ([] if calm else [0.0, -1.0, 1e-300])), 0.2
                        )
                    }
                    if r.random() < 0.4 and not (rigid and calm)
                    else {}
                ),
            }
            for t in ts
        ]
        m = {"kind": "waypoints", "points": points}
        if r.random() < 0.5:
            m["interpolation"] = r.choice(
                ["linear", "cubic", "cubic"] + ([] if calm else ["spline"])
            )
        if r.random() < 0.4:
            m["repeat"] = r.choice([True, False] + ([] if calm else ["yes", 2]))
        if r.random() < 0.2:
            m["pivot"] = [0.0, h(0.0)]
        return m
    return {
        "kind": "follow",
        "obstacle": r.choice([0, 1, obstacles] + ([] if calm else [-1, 7, "0", 0.5])),
    }


def motion(r: random.Random, d: Path) -> Case:
    """Moving shapes, moving obstacles, blends, feed-forward, robots.velocity."""
    h = _hostility(r)
    s = base(r, count=r.choice([6, 12, 20]))
    s["duration"] = r.choice([0.3, 1.0, 3.0, 5.0])
    if r.random() < 0.3:
        s["robots"]["radius"] = 0.105
        s["robots"]["model"] = {"kind": "diffdrive"}
    s["obstacles"] = []
    for _ in range(r.choice([0, 1, 2])):
        ob: dict[str, Any] = r.choice(
            [
                {"kind": "box", "center": [0.0, 0.0], "size": [1.0, 1.0]},
                {"kind": "circle", "center": [r.uniform(-4, 4), r.uniform(-4, 4)], "radius": 0.8},
                {"kind": "segment", "a": [-6.0, -5.0], "b": [-6.0, 5.0], "radius": 0.15},
            ]
        )
        if r.random() < 0.6:
            ob["motion"] = _motion(r, 2, h, rigid=True)
            if ob["motion"]["kind"] == "follow" and r.random() < 0.7:
                ob["motion"] = {"kind": "linear", "velocity": [0.2, 0.0]}
        s["obstacles"].append(ob)
    if not s["obstacles"]:
        del s["obstacles"]
    else:
        law: dict[str, Any] = {"kind": "obstacle", "range": 1.0}
        if r.random() < 0.5:
            law["steer"] = {"gain": 1.0, "direction": r.choice(["local", "cw"])}
        s["control"]["interactions"].append(law)
    s["shape"]["motion"] = _motion(r, len(s.get("obstacles", [])), h)
    if r.random() < 0.2:
        s["shape"] = {
            "kind": "union",
            "shapes": [
                {"kind": "circle", "radius": 4, "center": [-5, 0]},
                {
                    "kind": "circle",
                    "radius": 4,
                    "center": [3, 0],
                    **({"motion": _motion(r, 0, h)} if r.random() < 0.5 else {}),
                },
            ],
            **({"motion": _motion(r, 0, h)} if r.random() < 0.5 else {}),
        }
    if r.random() < 0.4:
        s["control"]["feedforward"] = h(True, 0.2)
    if r.random() < 0.4:
        s["robots"]["velocity"] = [h(r.uniform(-1, 1), 0.3), r.uniform(-1, 1)]
    if r.random() < 0.3:
        s["arena"] = {"kind": "walls", "box": r.choice([[-20, -20, 20, 20], [-13, -13, 13, 13]])}
    if r.random() < 0.5:
        ats = sorted(r.sample([0.1, 0.2, 0.5, 1.0, 2.0], r.choice([1, 2, 3])))
        s["schedule"] = []
        for at in ats:
            e: dict[str, Any] = {
                "at": at,
                "shape": {"kind": r.choice(["circle", "star"]), "radius": 6},
            }
            if r.random() < 0.6:
                e["blend"] = h(r.choice([0.05, 0.3, 3.0, 100.0]), 0.3)
            if r.random() < 0.5:
                e["shape"]["motion"] = _motion(r, len(s.get("obstacles", [])), h)
            s["schedule"].append(e)
        if r.random() < 0.15:
            s["schedule"].append(
                {"at": "converged", "blend": 1.0, "shape": {"kind": "circle", "radius": 5}}
            )
    return _through_the_commands(r, d, s, _MOTION_KEYS)


_MOTION_KEYS = [
    ("shape.motion.angular_velocity", [0.0, 0.1]),
    ("shape.motion.scale_rate", [0.0, -0.01]),
    ("shape.motion.speed", [0.0, 0.05]),
    ("control.feedforward", [False, True]),
    ("schedule.0.blend", [0.0, 0.2]),
    ("robots.velocity", [[0.0, 0.0], [0.1, 0.0]]),
]


def _through_the_commands(
    r: random.Random, d: Path, s: dict[str, Any], keys: list[tuple[str, list[Any]]]
) -> Case:
    """check, run, a two-value sweep over one of `keys`, or a render of a run."""
    write(d, "s.yaml", s)
    how = r.choice(["check", "check", "run", "run", "sweep", "render"])
    if how == "check":
        return Case(["check", "s.yaml"])
    if how == "run":
        return Case(
            ["run", "s.yaml", "--video", "none", "--quiet", "--out", "o"], after=vouched("o")
        )
    if how == "sweep":
        key, values = r.choice(keys)
        write(d, "sw.yaml", {"base": "s.yaml", "parameters": {key: values}})
        return Case(["sweep", "sw.yaml", "--workers", "1", "--quiet", "--out", "sw"], timeout=240)
    return Case(
        ["render", "o", "--quiet", "--gif", "--size", "200x160"],
        setup=[["run", "s.yaml", "--video", "none", "--quiet", "--out", "o"]],
        after=vouched("o"),
    )


def _anchors(r: random.Random) -> Any:
    return r.choice(
        [
            [[-15.0, -15.0], [15.0, -15.0], [15.0, 15.0], [-15.0, 15.0]],
            [[-15.0, -15.0], [15.0, 15.0], [0.0, 15.0]],
            [[0.0, 0.0]],  # one anchor (unobservable)
            [],
            [[1.0, 2.0, 3.0]],
            [[1.0]],
            [[[1.0, 2.0]]],
            [[1e9, 1e9], [-1e9, 1e9], [0.0, -1e9]],  # far outside the arena
            [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]],  # coincident
            [[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]],  # collinear
            [[12.0, 0.0], [-15.0, -15.0], [15.0, -15.0]],  # one on a robot's start
            "x",
            [["a", "b"], [1.0, 2.0]],
        ]
    )


def localisation(r: random.Random, d: Path) -> Case:
    """robots.localisation of every kind and key, with hostile values."""
    h = _hostility(r)
    s = base(r, count=r.choice([6, 12, 20]))
    s["duration"] = r.choice([0.3, 1.0, 3.0, 5.0])
    if r.random() < 0.4:
        s["robots"]["radius"] = 0.105
        s["robots"]["model"] = {"kind": "diffdrive"}
    kind = r.choice(["perfect", "noisy", "odometry", "beacons", "beacons", "beacons", "nope"])
    loc: dict[str, Any] = {"kind": kind}
    noise = [0.0, 0.002, 0.05, -0.1, 1e6, 1e300]
    if kind == "noisy":
        loc["std"] = h(r.choice(noise), 0.2)
    if kind in ("odometry", "beacons"):
        if r.random() < 0.7:
            loc["encoder_std"] = h(r.choice(noise), 0.2)
        if r.random() < 0.7:
            loc["heading_std"] = h(r.choice(noise), 0.2)
    if kind == "beacons":
        if r.random() < 0.9:
            loc["anchors"] = _anchors(r)
        if r.random() < 0.5:
            loc["range_std"] = h(r.choice([0.05, 0.0, -1.0, 1e6]), 0.2)
        if r.random() < 0.6:
            loc["rate"] = h(r.choice([2.0, 10.0, 0.0, -1.0, 1e4, 1e-9]), 0.2)
        if r.random() < 0.4:
            loc["max_range"] = h(r.choice([0.0, 1.0, 5.0, 1e6]), 0.2)
    if kind == "perfect" and r.random() < 0.3:
        loc["std"] = 0.1  # a key of another kind
    s["robots"]["localisation"] = loc
    if r.random() < 0.15:
        s["sensing"] = {"self_noise_std": h(r.choice([0.0, 0.05]), 0.3)}
    if r.random() < 0.3:
        s["control"]["period"] = r.choice([0.05, 0.1, 1.0])
    if r.random() < 0.3:  # an obstacle round an anchor, or elsewhere
        s["obstacles"] = [
            {
                "kind": "circle",
                "center": r.choice([[15.0, 15.0], [0.0, 0.0], [5.0, -5.0]]),
                "radius": 2.0,
            }
        ]
        s["control"]["interactions"].append({"kind": "obstacle", "range": 1.0})
        if r.random() < 0.5:  # a moving obstacle, that may pass over a beacon
            s["obstacles"][0]["motion"] = r.choice(
                [
                    {"kind": "linear", "velocity": [r.uniform(-3, 3), r.uniform(-3, 3)]},
                    {
                        "kind": "waypoints",
                        "points": [{"t": 0.0, "offset": [-5.0, 5.0]}, {"t": 2.0}],
                        "repeat": r.random() < 0.5,
                    },
                ]
            )
    if r.random() < 0.2:
        s["arena"] = {"kind": "walls", "box": [-20, -20, 20, 20]}
    if r.random() < 0.15:
        s["shape"]["motion"] = {"kind": "linear", "velocity": [0.1, 0.0]}
        s["control"]["feedforward"] = True
    return _through_the_commands(r, d, s, _LOCALISATION_KEYS)


_LOCALISATION_KEYS = [
    ("robots.localisation.encoder_std", [0.0, 0.01]),
    ("robots.localisation.heading_std", [0.0, 0.01]),
    ("robots.localisation.rate", [1.0, 5.0]),
    ("robots.localisation.range_std", [0.01, 0.2]),
    ("robots.localisation.std", [0.0, 0.05]),
    ("robots.localisation.kind", ["perfect", "odometry"]),
]


FAMILIES: dict[str, Callable[[random.Random, Path], Case]] = {
    "diffdrive": diffdrive,
    "obstacles": obstacles,
    "walls_events": walls_events,
    "text": text,
    "polygon": polygon,
    "image": image,
    "sweeps": sweeps,
    "atlas": atlas,
    "store": store,
    "render": render,
    "bounds": bounds,
    "motion": motion,
    "localisation": localisation,
}
"""Family name -> case generator; add a family here."""

FAST = 30.0
"""Seconds within which a `fast` case (a bound's pre-check) must be refused."""


# --- running and judging ------------------------------------------------------------------


def call(args: list[str], d: Path, timeout: float, env: dict[str, str]) -> Any:
    t0 = time.monotonic()
    try:
        p = subprocess.run(
            [sys.executable, "-m", "swarm_pymunk", *args],
            capture_output=True,
            text=True,
            cwd=d,
            env=env,
            timeout=timeout,
        )
    except subprocess.TimeoutExpired:
        return None, time.monotonic() - t0
    return p, time.monotonic() - t0


def verdict(p: subprocess.CompletedProcess | None, seconds: float, case: Case) -> str | None:
    """None for an acceptable outcome, else what is wrong (see the module docstring)."""
    if p is None:
        return f"timeout after {case.timeout:.0f} s (a hang?)"
    if "Traceback" in p.stderr:
        return "traceback"
    if p.returncode not in (0, 1, 2):
        return f"exit {p.returncode}"
    if p.returncode:
        lines = [x for x in p.stderr.splitlines() if x.strip() and not x.startswith("warning:")]
        if len(lines) != 1:
            return f"exit {p.returncode} with {len(lines)} lines"
        if "unexpected" in lines[0]:
            return "unexpected error"
        if p.returncode == 1 and not lines[0].startswith(("interrupted", "error: the run")):
            if "failed" not in lines[0]:
                return f"exit 1: {lines[0][:120]}"
    if case.fast and seconds > FAST:
        return f"slow refusal ({seconds:.0f} s, exit {p.returncode})"
    return None


def run_case(name: str, seed: int, index: int, root: Path, env: dict[str, str]) -> dict[str, Any]:
    r = random.Random(zlib.crc32(f"{seed}/{name}/{index}".encode()))
    d = root / f"{name}-{index}"
    d.mkdir(parents=True)
    case = FAMILIES[name](r, d)
    for step in case.setup:
        if callable(step):
            step(d)
            continue
        p, s = call(step, d, case.timeout, env)
        why = verdict(p, s, Case(step))
        if why or p is None or p.returncode:
            return {"family": name, "index": index, "args": step, "defect": why, "setup": True}
    p, seconds = call(case.args, d, case.timeout, env)
    why = verdict(p, seconds, case)
    if why is None and case.after is not None:
        why = case.after(d)
    out: dict[str, Any] = {
        "family": name,
        "index": index,
        "args": case.args,
        "exit": None if p is None else p.returncode,
        "seconds": round(seconds, 1),
        "defect": why,
        "dir": str(d),
        "said": "" if p is None else (p.stderr.strip().splitlines() or [""])[-1][:160],
    }
    if why:
        (d / "stderr.txt").write_text("" if p is None else p.stderr)
        out["stderr"] = "" if p is None else p.stderr[-600:]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cases", type=int, default=4, help="cases per family")
    ap.add_argument("--family", action="append", choices=sorted(FAMILIES), help="(repeatable)")
    ap.add_argument("--index", type=int, help="only this case of each family")
    ap.add_argument("--keep", action="store_true", help="keep every case's directory")
    ap.add_argument("--tree", default=None, help="the swarm_pymunk tree (default: this one)")
    a = ap.parse_args()
    tree = a.tree or str(Path(__file__).resolve().parent.parent)
    env = {**os.environ, "PYTHONPATH": tree}
    root = Path(tempfile.mkdtemp(prefix="fuzz-commands-"))
    families = a.family or sorted(FAMILIES)
    indices = [a.index] if a.index is not None else list(range(a.cases))
    t0 = time.time()
    load0 = os.getloadavg()
    results = []
    for name in families:
        for i in indices:
            res = run_case(name, a.seed, i, root, env)
            results.append(res)
            if res["defect"]:
                print(f"DEFECT {name} #{i}: {res['defect']}: {' '.join(map(str, res['args']))}")
            elif not a.keep:
                shutil.rmtree(root / f"{name}-{i}", ignore_errors=True)
    summary: dict[str, Any] = {"cases": len(results), "defects": 0, "families": {}}
    for res in results:
        f = summary["families"].setdefault(res["family"], {"cases": 0, "defects": 0, "exits": {}})
        f["cases"] += 1
        key = str(res.get("exit"))
        f["exits"][key] = f["exits"].get(key, 0) + 1
        if res["defect"]:
            f["defects"] += 1
            summary["defects"] += 1
    summary.update(
        seed=a.seed,
        wall_s=round(time.time() - t0),
        load_before=[round(x, 2) for x in load0],
        load_after=[round(x, 2) for x in os.getloadavg()],
        dir=str(root),
        defect_cases=[r for r in results if r["defect"]],
        refusals=sorted({f"{r['family']}: {r['said']}" for r in results if r.get("exit") == 2}),
    )
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
