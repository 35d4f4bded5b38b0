"""A result directory's video and figures (what `swarm-pymunk run` and `render` write).

Files written into a result directory are added to its manifest (`resultdir.add_files`), so
a later run into the same directory knows they are its own to replace.
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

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
    from swarm_pymunk.schema.scenario import MAX_SIDE

    if not (2 <= w <= MAX_SIDE and 2 <= h <= MAX_SIDE):
        raise ValueError(f"size: expected 2 to {MAX_SIDE} pixels a side, got {w}x{h}")
    return w, h


def render_outputs(
    result: Any,
    directory: str | os.PathLike[str],
    *,
    video: str = "mp4",
    progress: bool = False,
    fps: float | None = None,
    size: tuple[int, int] | str | None = None,
    trails: float | None = None,
    drawn: str | None = None,
) -> list[Path]:
    """Write `video.mp4` or `video.gif` (or no video), `final.png` and `metrics.png`.

    Args:
        result: the run (only read), a `Result`.
        directory: the result directory (created if needed); files written are added to
            its manifest when it has one.
        video: 'mp4', 'gif' or 'none'.
        progress: show a progress bar while encoding.
        fps: video frames per second; default `render.fps` (GIF: at most 15).
        size: frame size as (width, height) or 'WxH', px; default `render.size`.
        trails: trail length, s; default `render.trails`.
        drawn: the `resultdir.drawn_from` of the run as loaded (a re-render): the files are
            refused and removed if the directory now holds another run.

    Returns:
        The files written, video first.

    Raises:
        RenderError: the video encoder is missing or failed (figures are still written).
    """
    if video not in VIDEO_KINDS:
        raise ValueError(f"video: expected one of {list(VIDEO_KINDS)}, got {video!r}")
    from swarm_pymunk.results.resultdir import add_files

    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    written = [render_final(result, out / "final.png"), render_metrics(result, out / "metrics.png")]
    try:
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
    finally:
        add_files(out, written, drawn)
    return written


def render_result_dir(
    result_dir: str | os.PathLike[str],
    *,
    gif: bool = False,
    fps: float | None = None,
    size: str | tuple[int, int] | None = None,
    trails: float | None = None,
    progress: bool = False,
) -> list[Path]:
    """Re-render a saved result's video and figures into its directory, without simulating.

    Returns:
        The files written, video first.

    Raises:
        ResultDirError: not a result directory, or its files are damaged or do not match its
            manifest (`Result.load`).
        RenderError: the video encoder is missing or failed.
        ValueError: a bad size.
    """
    from swarm_pymunk.results.result import Result

    src = Path(result_dir)
    result = Result.load(src)
    return render_outputs(
        result,
        src,
        video="gif" if gif else "mp4",
        progress=progress,
        fps=fps,
        size=size,
        trails=trails,
    )
