"""No command hangs on a warning: every command whose warnings are turned into lines ends,
with the warning shown once as a `warning:` line.

The library warning is a real one: PIL's "Corrupt EXIF data" from a JPEG mask whose EXIF
block is damaged (read by run, check, shape, and by the sweep's and the atlas's scenario
loading), and Dask's "Port 8787 is already in use" from `sweep --scheduler local` while the
test holds the dashboard port. A numeric sweep expansion that would overflow is refused
before anything is built.
"""

from __future__ import annotations

import io
import socket
import subprocess
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import yaml
from conftest import cli, one_error_line

SMALL = {
    "name": "small",
    "duration": 0.3,
    "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}
HANG = 60
"""Seconds after which a command is taken to hang (each one here ends in seconds)."""


def damaged_exif_jpeg(path: Path) -> None:
    """A 64x64 JPEG, a black square on white, whose EXIF block claims more than it holds."""
    from PIL import Image

    im = Image.new("L", (64, 64), 255)
    im.paste(0, (16, 16, 48, 48))
    exif = Image.Exif()
    exif[0x0112] = 1
    buf = io.BytesIO()
    im.save(buf, "JPEG", exif=exif.tobytes(), quality=95)
    data = bytearray(buf.getvalue())
    at = data.find(b"Exif") + 6 + 8  # the IFD's entry count, after the TIFF header
    data[at : at + 2] = b"\xff\xff"
    path.write_bytes(bytes(data))


def mask_scenario(d: Path, **changes) -> str:
    damaged_exif_jpeg(d / "mask.jpg")
    data = {
        **SMALL,
        "shape": {"kind": "image", "path": "mask.jpg", "height": 8.0},
        # range: auto fits the shape while loading (the atlas's load, the sweep's expansion)
        "control": {"interactions": [{"kind": "repulsion", "range": "auto"}]},
        **changes,
    }
    (d / "s.yaml").write_text(yaml.safe_dump(data))
    return str(d / "s.yaml")


def sweep_of(d: Path, base: str, parameters: dict | None = None) -> str:
    spec = {"base": base, "parameters": parameters or {"control.damping": [1.0, 2.0]}}
    (d / "sweep.yaml").write_text(yaml.safe_dump(spec))
    return str(d / "sweep.yaml")


EXIF = "Corrupt EXIF data"
CASES = {
    "check": lambda d: ["check", mask_scenario(d)],
    "run": lambda d: ["run", mask_scenario(d), "--video", "none", "--quiet", "--out", "r"],
    "shape": lambda d: ["shape", mask_scenario(d), "--out", str(d / "shape.png")],
    "sweep": lambda d: ["sweep", sweep_of(d, mask_scenario(d)), "--workers", "1", "--quiet"],
    # the atlas loads the scenario, then refuses the output (a file): quick, and wrapped
    "atlas": lambda d: (
        (d / "taken").write_text("mine"),
        ["atlas", mask_scenario(d), "--quick", "--out", str(d / "taken"), "--quiet"],
    )[1],
}
CODES = {"check": 0, "run": 0, "shape": 0, "sweep": 0, "atlas": 2}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    dirs = {name: tmp_path_factory.mktemp(name) for name in sorted(CASES)}

    def one(name: str) -> tuple[str, tuple[subprocess.CompletedProcess | None, Path]]:
        args = CASES[name](dirs[name])
        try:
            return name, (cli(*args, cwd=dirs[name], timeout=HANG), dirs[name])
        except subprocess.TimeoutExpired:  # the child is killed: a hang is a failed case
            return name, (None, dirs[name])

    with ThreadPoolExecutor(2) as pool:
        return dict(pool.map(one, sorted(CASES)))


@pytest.mark.parametrize("name", sorted(CASES))
def test_a_library_warning_is_one_line_and_the_command_ends(runs, name):
    r, _ = runs[name]
    assert r is not None, f"{name} did not end within {HANG} s"
    assert r.returncode == CODES[name], (r.returncode, r.stderr[-2000:])
    assert "Traceback" not in r.stderr, r.stderr[-2000:]
    warned = [line for line in r.stderr.splitlines() if EXIF in line]
    assert warned and all(line.startswith("warning: ") for line in warned), r.stderr[-2000:]
    # the mask is read several times (check, fit, run, render): each distinct warning once
    assert len(warned) == 1, warned


def test_local_scheduler_with_the_dashboard_port_taken_ends(tmp_path):
    """A second LocalCluster finds 8787 taken: Dask warns, the sweep ends all the same."""
    holder = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    try:
        holder.bind(("127.0.0.1", 8787))
        holder.listen(1)
    except OSError:
        pass  # already taken by another process: the condition under test holds anyway
    try:
        (tmp_path / "s.yaml").write_text(yaml.safe_dump(SMALL))
        spec = sweep_of(tmp_path, str(tmp_path / "s.yaml"))
        args = ["sweep", spec, "--scheduler", "local", "--workers", "1", "--quiet"]
        try:
            r = cli(*args, "--out", str(tmp_path / "out"), cwd=tmp_path, timeout=HANG * 2)
        except subprocess.TimeoutExpired:
            pytest.fail("sweep --scheduler local with port 8787 taken did not end")
    finally:
        holder.close()
    assert r.returncode == 0, r.stderr[-2000:]
    assert (tmp_path / "out" / "results.csv").is_file()
    assert "Traceback" not in r.stderr, r.stderr[-2000:]


@pytest.mark.parametrize(
    "values, fragment",
    [
        ({"logspace": [0, 400, 3]}, "10**400 is not a finite float"),
        ({"logspace": [-400, 0, 3]}, "10**-400 is not a finite float"),
        ({"linspace": [-1e308, 1e308, 3]}, "stop - start overflows a float"),
    ],
)
def test_a_numeric_expansion_that_overflows_is_refused_before_any_run(tmp_path, values, fragment):
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(SMALL))
    spec = sweep_of(tmp_path, str(tmp_path / "s.yaml"), {"control.damping": values})
    try:
        r = cli("sweep", spec, "--out", str(tmp_path / "out"), "--quiet", timeout=HANG)
    except subprocess.TimeoutExpired:
        pytest.fail("the sweep hung")
    assert r.returncode == 2, r.stderr[-2000:]
    line = one_error_line(r)
    assert "parameters.control.damping" in line and fragment in line, line
    assert not (tmp_path / "out" / "results.csv").exists()


def test_sweep_warning_counts_are_counts(tmp_path):
    """A warning of every run of a 2-run sweep says so, not 'in 3 of the runs'."""
    data = {**SMALL, "robots": {**SMALL["robots"], "radius": 1.1}}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(data))
    r = cli("check", str(tmp_path / "s.yaml"))
    own = [line for line in r.stderr.splitlines() if line.startswith("warning:")]
    spec = sweep_of(tmp_path, str(tmp_path / "s.yaml"))
    r = cli("sweep", spec, "--workers", "1", "--out", str(tmp_path / "o"), "--quiet")
    assert r.returncode == 0, r.stderr[-2000:]
    counted = [line for line in r.stderr.splitlines() if " of the " in line or "every run" in line]
    assert own and counted, (own, r.stderr)
    for line in counted:
        assert "in every run" in line or " of the 2 runs" in line, line
