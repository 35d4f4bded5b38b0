"""Input files a scenario names (YAML, mask images, fonts): only regular files are opened.

Opening a FIFO blocks until a writer comes, and a device (`/dev/zero`) reads without end, so
every input file is checked with `os.stat` before anything opens it, and refused when it is
missing, not a regular file, or larger than the reader's limit.
"""

from __future__ import annotations

import os
import stat


def regular_file_problem(path: str | os.PathLike[str], max_bytes: int) -> str | None:
    """Why `path` must not be opened as an input file, or None when it may.

    Args:
        path: the file.
        max_bytes: the largest size accepted, bytes.

    Returns:
        None, or a short reason: "file not found", "not a regular file (a directory)",
        "not a regular file (a device, FIFO or socket)", "cannot read: ...", or
        "the file is 9.1 MiB, more than 8 MiB".
    """
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return "file not found"
    except OSError as exc:  # ELOOP (a symlink loop), EACCES, ENAMETOOLONG, ...
        return f"cannot read: {exc.strerror or exc}"
    if stat.S_ISDIR(st.st_mode):
        return "not a regular file (a directory)"
    if not stat.S_ISREG(st.st_mode):
        return "not a regular file (a device, FIFO or socket)"
    if st.st_size > max_bytes:
        return f"the file is {st.st_size / 2**20:.1f} MiB, more than {max_bytes / 2**20:g} MiB"
    return None


class InputFileError(Exception):
    """An input file that must not be read; the message is the short reason."""


def read_regular(path: str | os.PathLike[str], max_bytes: int) -> bytes:
    """The bytes of a regular file of at most `max_bytes`, checked on the open descriptor.

    The file is opened non-blocking (a FIFO opens at once instead of waiting for a writer),
    then `fstat` decides: only a regular file is read, and at most `max_bytes + 1` bytes.

    Raises:
        InputFileError: missing, unreadable, not a regular file, or larger than `max_bytes`
            (the same reasons as `regular_file_problem`).
    """
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except FileNotFoundError:
        raise InputFileError("file not found") from None
    except OSError as exc:
        raise InputFileError(f"cannot read: {exc.strerror or exc}") from None
    st = os.fstat(fd)
    if not stat.S_ISREG(st.st_mode):
        os.close(fd)
        kind = "a directory" if stat.S_ISDIR(st.st_mode) else "a device, FIFO or socket"
        raise InputFileError(f"not a regular file ({kind})")
    too_big = f"more than {max_bytes / 2**20:g} MiB"
    with os.fdopen(fd, "rb") as fh:
        if st.st_size > max_bytes:
            raise InputFileError(f"the file is {st.st_size / 2**20:.1f} MiB, {too_big}")
        try:
            data = fh.read(max_bytes + 1)
        except OSError as exc:
            raise InputFileError(f"cannot read: {exc.strerror or exc}") from None
    if len(data) > max_bytes:
        raise InputFileError(f"the file grew while read: {too_big}")
    return data
