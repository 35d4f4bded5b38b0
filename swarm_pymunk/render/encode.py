"""Streaming encoders: raw RGB frames piped into ffmpeg (imageio-ffmpeg's binary).

Frames go one at a time through a pipe, so memory does not grow with the video's length.
ffmpeg is driven directly (not through `imageio.v2.get_writer`) for two reasons: its
stderr is captured to a file and quoted in errors, and the GIF path feeds a second input
(a palette made once from sample frames) to `paletteuse`, which streams, where a
single-pass `palettegen` would buffer the whole video inside ffmpeg. The output is
written to a temporary name and renamed when complete.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path
from types import TracebackType

import numpy as np

from swarm_pymunk.render.errors import RenderError

_INSTALL = "pip install imageio-ffmpeg"


def ffmpeg_exe(purpose: str, encoder: str) -> str:
    """The path of a working ffmpeg that has `encoder`; RenderError naming the fix otherwise.

    Args:
        purpose: what needs it, for the message ('MP4', 'GIF').
        encoder: ffmpeg encoder name that must be present ('libx264', 'gif').
    """
    try:
        import imageio_ffmpeg
    except ImportError:
        raise RenderError(f"{purpose} needs ffmpeg: {_INSTALL}") from None
    try:
        exe = imageio_ffmpeg.get_ffmpeg_exe()
    except RuntimeError as exc:
        raise RenderError(f"{purpose} needs ffmpeg: {_INSTALL} ({exc})") from None
    encoders = _encoders(exe)
    if encoders is None:
        where = (
            f"IMAGEIO_FFMPEG_EXE={os.environ['IMAGEIO_FFMPEG_EXE']}"
            if os.environ.get("IMAGEIO_FFMPEG_EXE")
            else exe
        )
        raise RenderError(
            f"{purpose} needs ffmpeg, but {where} does not run: {_INSTALL} "
            "(and unset IMAGEIO_FFMPEG_EXE to use its bundled binary)"
        )
    if encoder not in encoders:
        raise RenderError(
            f"{purpose} needs ffmpeg with the {encoder} encoder, which {exe} lacks: "
            f"{_INSTALL} (its bundled ffmpeg has it) or set IMAGEIO_FFMPEG_EXE to one that does"
        )
    return exe


@lru_cache(maxsize=8)
def _encoders(exe: str) -> frozenset[str] | None:
    """Encoder names of the ffmpeg at `exe`, or None when it does not run."""
    try:
        out = subprocess.run(
            [exe, "-hide_banner", "-encoders"], capture_output=True, text=True, timeout=30
        )
    except (OSError, subprocess.SubprocessError):
        return None
    if out.returncode != 0:
        return None
    names = set()
    for line in out.stdout.splitlines():
        parts = line.split()
        if len(parts) >= 2 and len(parts[0]) == 6 and parts[0][0] in "VAS":
            names.add(parts[1])
    return frozenset(names)


class FfmpegPipe:
    """Write (height, width, 3) uint8 frames to an ffmpeg process that encodes `path`.

    Use as a context manager: on success the file appears at `path`; on error (or an
    exception in the body) the partial file is removed and ffmpeg is stopped.

    Args:
        path: output file.
        width, height: frame size, px.
        fps: frames per second of the video.
        output_args: ffmpeg arguments between the inputs and the output file.
        extra_inputs: ffmpeg arguments for further inputs (e.g. ['-i', 'palette.png']).
        exe: ffmpeg executable.
        purpose: names the output kind in errors.
        channels: 3 for RGB frames, 4 for RGBX frames (the fourth byte is ignored).
    """

    def __init__(
        self,
        path: str | os.PathLike[str],
        width: int,
        height: int,
        fps: float,
        output_args: Sequence[str],
        *,
        exe: str,
        extra_inputs: Sequence[str] = (),
        purpose: str = "video",
        channels: int = 3,
    ):
        self.path = Path(path)
        self.width, self.height = int(width), int(height)
        self.purpose = purpose
        if channels not in (3, 4):
            raise ValueError(f"channels: expected 3 or 4, got {channels}")
        self.channels = channels
        self._tmp = self.path.with_name(f".{self.path.stem}.partial{self.path.suffix}")
        self._log = tempfile.TemporaryFile()
        self.frames = 0
        cmd = [
            exe,
            "-hide_banner",
            "-loglevel",
            "error",
            "-y",
            "-f",
            "rawvideo",
            "-pix_fmt",
            "rgb24" if channels == 3 else "rgb0",
            "-s",
            f"{self.width}x{self.height}",
            "-r",
            f"{fps:g}",
            "-i",
            "-",
            *extra_inputs,
            *output_args,
            str(self._tmp),
        ]
        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self._proc = subprocess.Popen(
                cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=self._log
            )
        except OSError as exc:
            self._log.close()
            raise RenderError(
                f"{purpose} needs ffmpeg, which failed to start: {exc}; {_INSTALL}"
            ) from None

    def write(self, frame: np.ndarray) -> None:
        """Send one frame, (height, width, channels) uint8."""
        want = (self.height, self.width, self.channels)
        if frame.shape != want or frame.dtype != np.uint8:
            raise ValueError(f"frame: expected {want} uint8, got {frame.shape} {frame.dtype}")
        try:
            self._proc.stdin.write(memoryview(np.ascontiguousarray(frame)).cast("B"))
        except (BrokenPipeError, OSError):
            self._fail("stopped while receiving frames")
        self.frames += 1

    def close(self) -> Path:
        """Finish the file and return its path."""
        try:
            self._proc.stdin.close()
        except OSError:
            pass
        code = self._proc.wait()
        if code != 0:
            self._fail(f"exited with status {code}")
        self._log.close()
        os.replace(self._tmp, self.path)
        return self.path

    def abort(self) -> None:
        """Stop ffmpeg and remove the partial file."""
        if self._proc.poll() is None:
            self._proc.kill()
        try:
            self._proc.stdin.close()
        except OSError:
            pass
        self._proc.wait()
        self._log.close()
        self._tmp.unlink(missing_ok=True)

    def _fail(self, what: str) -> None:
        if self._proc.poll() is None:
            self._proc.kill()
        self._proc.wait()
        self._log.seek(0)
        tail = self._log.read().decode(errors="replace").strip().splitlines()[-5:]
        self._log.close()
        self._tmp.unlink(missing_ok=True)
        detail = " | ".join(tail) or "no message"
        raise RenderError(f"{self.purpose}: ffmpeg {what}: {detail}")

    def __enter__(self) -> FfmpegPipe:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc_type is None:
            self.close()
        elif not self._log.closed:
            self.abort()


def mp4_pipe(
    path: str | os.PathLike[str],
    width: int,
    height: int,
    fps: float,
    *,
    crf: int = 20,
    channels: int = 3,
) -> FfmpegPipe:
    """An H.264 (libx264, yuv420p) MP4 writer; width and height must be even."""
    if width % 2 or height % 2:
        raise ValueError(f"size: H.264 yuv420p needs even width and height, got {width}×{height}")
    exe = ffmpeg_exe("MP4", "libx264")
    args = [
        "-an",
        "-c:v",
        "libx264",
        "-pix_fmt",
        "yuv420p",
        "-preset",
        "fast",
        "-crf",
        str(crf),
        "-movflags",
        "+faststart",
        "-f",
        "mp4",
    ]
    return FfmpegPipe(path, width, height, fps, args, exe=exe, purpose="MP4", channels=channels)


def make_palette(samples: Sequence[np.ndarray], path: str | os.PathLike[str]) -> Path:
    """Write a 256-colour palette image for `samples` (frames (H, W, 3) uint8) with ffmpeg."""
    exe = ffmpeg_exe("GIF", "gif")
    h, w = samples[0].shape[:2]
    pipe = FfmpegPipe(
        path,
        w,
        h,
        1.0,
        ["-vf", "palettegen=max_colors=256:stats_mode=full:reserve_transparent=0", "-f", "image2"],
        exe=exe,
        purpose="GIF palette",
    )
    with pipe:
        for frame in samples:
            pipe.write(frame)
    return Path(path)


def gif_pipe(
    path: str | os.PathLike[str],
    width: int,
    height: int,
    fps: float,
    palette: str | os.PathLike[str],
    *,
    channels: int = 3,
) -> FfmpegPipe:
    """A looping (loop = 0: forever) GIF writer that maps frames onto `palette`."""
    exe = ffmpeg_exe("GIF", "gif")
    args = [
        "-lavfi",
        "[0:v][1:v]paletteuse=dither=bayer:bayer_scale=4:diff_mode=rectangle",
        "-loop",
        "0",
        "-f",
        "gif",
    ]
    return FfmpegPipe(
        path,
        width,
        height,
        fps,
        args,
        exe=exe,
        extra_inputs=["-i", str(palette)],
        purpose="GIF",
        channels=channels,
    )
