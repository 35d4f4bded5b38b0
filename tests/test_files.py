"""files.py: only regular files are opened as inputs, and never waited on."""

import os

import pytest

from swarm_pymunk.input.files import InputFileError, read_regular, regular_file_problem


def test_a_regular_file_is_read_whole(tmp_path):
    (tmp_path / "a").write_bytes(b"x" * 100)
    assert read_regular(tmp_path / "a", 100) == b"x" * 100
    assert regular_file_problem(tmp_path / "a", 100) is None


@pytest.mark.parametrize(
    "make, reason",
    [
        (lambda p: None, "file not found"),
        (lambda p: p.mkdir(), "not a regular file (a directory)"),
        (lambda p: os.mkfifo(p), "not a regular file (a device, FIFO or socket)"),
        (lambda p: p.write_bytes(b"x" * 101), "the file is 0.0 MiB, more than"),
    ],
    ids=["missing", "directory", "fifo", "too-large"],
)
def test_other_inputs_are_refused_at_once(tmp_path, make, reason):
    path = tmp_path / "input"
    make(path)
    with pytest.raises(InputFileError) as err:
        read_regular(path, 100)  # a FIFO would block here if it were opened blocking
    assert str(err.value).startswith(reason)
    assert regular_file_problem(path, 100).startswith(reason)


def test_a_device_is_refused():
    with pytest.raises(InputFileError, match="a device, FIFO or socket"):
        read_regular("/dev/zero", 1 << 20)
