"""A result directory belongs to one run, through the real command: a render takes the
directory's lock and records the run it drew; an output directory of one kind (run, sweep,
atlas) is refused to the others; default output directories never collide.
"""

from __future__ import annotations

import fcntl
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import yaml
from conftest import cli, one_error_line

SMALL = {
    "name": "small",
    "duration": 0.3,
    "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


def write(d: Path, name: str = "s.yaml", **changes) -> str:
    (d / name).write_text(yaml.safe_dump({**SMALL, **changes}))
    return str(d / name)


def manifest(d: Path) -> dict:
    return json.loads((d / "manifest.json").read_text())


def _locked(d: Path) -> bool:
    fd = os.open(d, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)
    return False


def test_a_run_into_a_directory_being_rendered_is_refused(tmp_path):
    res = tmp_path / "res"
    first = cli("run", write(tmp_path, duration=20.0), "--out", str(res), "--video", "none")
    assert first.returncode == 0, first.stderr
    render = subprocess.Popen(
        [sys.executable, "-m", "swarm_pymunk", "render", str(res), "--gif", "--quiet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and render.poll() is None:
            if _locked(res) or (res / ".video.gif.partial").exists():
                break
            time.sleep(0.05)
        assert render.poll() is None, "the render ended before the run could start"
        second = cli("run", write(tmp_path, "b.yaml"), "--out", str(res), "--video", "none")
        _, err = render.communicate(timeout=600)
    finally:
        render.kill()
        render.wait()
    assert second.returncode == 2, second.stderr
    assert "another run is writing into it" in one_error_line(second)
    assert render.returncode == 0, err
    m = manifest(res)
    assert m["status"] == "completed"
    assert json.loads(json.dumps(m["files"]["video.gif"]))["drawn_from"]
    from swarm_pymunk.results.resultdir import drawn_from

    assert m["files"]["video.gif"]["drawn_from"] == drawn_from(m)


def test_render_records_the_run_it_drew(tmp_path):
    res = tmp_path / "res"
    assert cli("run", write(tmp_path), "--out", str(res), "--video", "none").returncode == 0
    r = cli("render", str(res), "--quiet")
    assert r.returncode in (0, 1), r.stderr  # 1: no mp4 encoder; the figures are written
    m = manifest(res)
    from swarm_pymunk.results.resultdir import drawn_from

    assert m["files"]["final.png"]["drawn_from"] == drawn_from(m)
    # the next run into it replaces the render with the run's own files
    other = write(tmp_path, "b.yaml", duration=0.2)
    again = cli("run", other, "--out", str(res), "--video", "none")
    assert again.returncode == 0, again.stderr
    after = manifest(res)
    assert after["files"]["final.png"]["drawn_from"] == drawn_from(after) != drawn_from(m)


def _sweep(d: Path, out: Path) -> subprocess.CompletedProcess:
    spec = {"base": write(d), "parameters": {"control.damping": [1.0, 2.0]}}
    (d / "sweep.yaml").write_text(yaml.safe_dump(spec))
    return cli("sweep", str(d / "sweep.yaml"), "--out", str(out), "--workers", "1", "--quiet")


def test_atlas_onto_a_sweep_directory_is_refused(tmp_path):
    out = tmp_path / "sw"
    assert _sweep(tmp_path, out).returncode == 0
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    r = cli("atlas", write(tmp_path), "--quick", "--out", str(out), "--workers", "1")
    assert r.returncode == 2, r.stderr[-2000:]
    line = one_error_line(r)
    assert "holds a sweep (not an atlas)" in line and "--out" in line, line
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before


def test_sweep_and_run_onto_each_others_directories_are_refused(tmp_path):
    res = tmp_path / "res"
    assert cli("run", write(tmp_path), "--out", str(res), "--video", "none").returncode == 0
    r = _sweep(tmp_path, res)
    assert r.returncode == 2 and "holds a run (not a sweep)" in one_error_line(r), r.stderr
    assert not (res / "results.sqlite").exists() and manifest(res)["status"] == "completed"
    sw = tmp_path / "sw"
    assert _sweep(tmp_path, sw).returncode == 0
    r = cli("run", write(tmp_path), "--out", str(sw), "--video", "none")
    assert r.returncode == 2 and "holds a sweep (not a run)" in one_error_line(r), r.stderr


def test_default_directories_of_names_with_one_slug_do_not_collide(tmp_path):
    data = {k: v for k, v in SMALL.items() if k != "name"}
    for stem in ("ä", "ö"):  # both reduce to the empty slug
        (tmp_path / f"{stem}.yaml").write_text(yaml.safe_dump(data))
        r = cli("run", f"{stem}.yaml", "--video", "none", "--quiet", cwd=tmp_path)
        assert r.returncode == 0, r.stderr
    made = sorted(p.name for p in (tmp_path / "renders").iterdir())
    assert len(made) == 2, made
    names = {manifest(tmp_path / "renders" / m)["name"] for m in made}
    assert len(names) == 2, names


def test_a_result_directory_is_self_contained(tmp_path):
    """The mask a run read is copied in: render and a rerun need nothing outside it."""
    import shutil

    from PIL import Image

    src = tmp_path / "src"
    src.mkdir()
    im = Image.new("L", (64, 64), 255)
    im.paste(0, (8, 8, 40, 56))
    im.save(src / "mask.png")
    path = write(src, shape={"kind": "image", "path": "mask.png", "height": 8.0})
    res = tmp_path / "res"
    r = cli("run", path, "--out", str(res), "--video", "none", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    copies = [n for n in manifest(res)["files"] if n.startswith("input-")]
    assert len(copies) == 1 and (res / copies[0]).read_bytes() == (src / "mask.png").read_bytes()
    assert f"path: {copies[0]}" in (res / "scenario.yaml").read_text()
    Image.new("L", (64, 64), 255).save(src / "mask.png")  # the original changes (now empty) ...
    r = cli("render", str(res), "--gif", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr  # ... the render draws the mask the run used
    shutil.rmtree(src)  # ... and then goes
    moved = tmp_path / "elsewhere"
    shutil.move(res, moved)
    again = cli(
        "run",
        str(moved / "scenario.yaml"),
        "--out",
        str(tmp_path / "again"),
        "--video",
        "none",
        "--quiet",
        cwd=tmp_path,
    )
    assert again.returncode == 0, again.stderr
    a = json.loads((moved / "metrics.json").read_text())
    b = json.loads((tmp_path / "again" / "metrics.json").read_text())
    assert a["boundary_error_max"] == b["boundary_error_max"]  # the same run, from the copy


def test_a_changed_input_copy_is_refused(tmp_path):
    from PIL import Image

    im = Image.new("L", (64, 64), 255)
    im.paste(0, (8, 8, 40, 56))
    im.save(tmp_path / "mask.png")
    path = write(tmp_path, shape={"kind": "image", "path": "mask.png", "height": 8.0})
    res = tmp_path / "res"
    assert cli("run", path, "--out", str(res), "--video", "none", cwd=tmp_path).returncode == 0
    (copy,) = [n for n in manifest(res)["files"] if n.startswith("input-")]
    Image.new("L", (64, 64), 255).save(res / copy)
    r = cli("render", str(res), "--quiet", cwd=tmp_path)
    assert r.returncode == 2 and "does not match manifest.json" in one_error_line(r), r.stderr


def test_a_sweep_onto_an_atlas_directory_is_refused(tmp_path):
    from swarm_pymunk.results.kinds import ATLAS_MARK

    out = tmp_path / "atlas"
    out.mkdir()
    (out / ATLAS_MARK).touch()  # as an atlas marks its directory before its first run
    r = _sweep(tmp_path, out)
    assert r.returncode == 2 and "holds an atlas (not a sweep)" in one_error_line(r), r.stderr
    assert not (out / "results.sqlite").exists()
