"""A result directory's video and figures, and the `swarm-pymunk render` command."""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path

from swarm_pymunk.render.errors import RenderError
from swarm_pymunk.render.figures import render_final, render_metrics
from swarm_pymunk.render.video import render_video

VIDEO_KINDS = ("mp4", "gif", "none")


def parse_size(size: str | tuple[int, int] | list[int] | None) -> tuple[int, int] | None:
    """Parse a frame size: 'WxH' (e.g. '1280x720') or a (width, height) pair, px."""
    if size is None:
        return None
    if isinstance(size, str):
        m = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", size)
        if not m:
            raise ValueError(f"size: expected WIDTHxHEIGHT in pixels, e.g. 1280x720, got {size!r}")
        w, h = int(m.group(1)), int(m.group(2))
    else:
        w, h = (int(v) for v in size)
    if w < 2 or h < 2:
        raise ValueError(f"size: expected at least 2x2 pixels, got {w}x{h}")
    return w, h


def render_outputs(
    result,  # noqa: ANN001 - Result
    directory: str | os.PathLike[str],
    *,
    video: str = "mp4",
    progress: bool = False,
    fps: float | None = None,
    size: tuple[int, int] | str | None = None,
    trails: float | None = None,
) -> list[Path]:
    """Write `video.mp4` or `video.gif` (or no video), `final.png` and `metrics.png`.

    Args:
        result: the run (only read).
        directory: the result directory (created if needed).
        video: 'mp4', 'gif' or 'none'.
        progress: show a progress bar while encoding.
        fps: video frames per second; default `render.fps` (GIF: at most 15).
        size: frame size as (width, height) or 'WxH', px; default `render.size`.
        trails: trail length, s; default `render.trails`.

    Returns:
        The files written, video first.

    Raises:
        RenderError: the video encoder is missing or failed (figures are still written).
    """
    if video not in VIDEO_KINDS:
        raise ValueError(f"video: expected one of {list(VIDEO_KINDS)}, got {video!r}")
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    written = [render_final(result, out / "final.png"), render_metrics(result, out / "metrics.png")]
    if video != "none":
        path = render_video(
            result,
            out / f"video.{video}",
            fps=fps,
            size=parse_size(size),
            trails=trails,
            progress=progress,
        )
        written.insert(0, path)
    return written


def render_command(
    result_dir: str,
    *,
    gif: bool = False,
    fps: float | None = None,
    size: str | tuple[int, int] | None = None,
    trails: float | None = None,
    quiet: bool = False,
) -> int:
    """`swarm-pymunk render RESULT_DIR [--gif] [--fps N] [--size WxH] [--trails S]`.

    Loads the saved result and re-renders its video and figures without simulating.

    Returns:
        Exit status: 0 on success, 1 when the directory or the encoder is unusable (the
        reason is printed to stderr).
    """
    from swarm_pymunk.result import Result

    src = Path(result_dir)
    if not (src / "trajectory.npz").is_file():
        print(f"render: {src} is not a result directory (no trajectory.npz)", file=sys.stderr)
        return 1
    try:
        result = Result.load(src)
        paths = render_outputs(
            result,
            src,
            video="gif" if gif else "mp4",
            progress=not quiet,
            fps=fps,
            size=size,
            trails=trails,
        )
    except (RenderError, ValueError) as exc:
        print(f"render: {exc}", file=sys.stderr)
        return 1
    if not quiet:
        for p in paths:
            print(p)
    return 0
