"""Videos (MP4, GIF) of a Result, streamed frame by frame to ffmpeg."""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from swarm_pymunk.render.data import frame_indices
from swarm_pymunk.render.encode import ffmpeg_exe, gif_pipe, make_palette, mp4_pipe
from swarm_pymunk.render.errors import RenderError
from swarm_pymunk.render.frames import FrameRenderer
from swarm_pymunk.render.view import Box

GIF_MAX_WIDTH = 480  # px: default GIF width cap (GIFs are for READMEs and chats)
GIF_MAX_FPS = 15
_PALETTE_SAMPLES = 6  # frames, evenly spread, that the GIF palette is made from


def video_settings(
    result,  # noqa: ANN001 - Result
    kind: str,
    fps: float | None = None,
    size: tuple[int, int] | None = None,
) -> tuple[float, tuple[int, int]]:
    """The fps and (width, height) px a video of `kind` ('mp4' | 'gif') will use.

    MP4: `render.fps` and `render.size`, sizes rounded down to even numbers (yuv420p).
    GIF: at most 15 fps and 480 px wide unless given explicitly; the rate is lowered to
    100/n fps (GIF delays are whole centiseconds), e.g. 30 -> 25 and 15 -> 14.3.
    """
    render = result.scenario.render
    if kind == "mp4":
        w, h = size if size is not None else render.size
        w, h = int(w) - int(w) % 2, int(h) - int(h) % 2
        return float(fps if fps is not None else render.fps), (max(w, 2), max(h, 2))
    if kind == "gif":
        if size is None:
            w, h = render.size
            k = min(1.0, GIF_MAX_WIDTH / w)
            size = (max(int(round(w * k)), 2), max(int(round(h * k)), 2))
        wanted = float(fps if fps is not None else min(render.fps, GIF_MAX_FPS))
        # GIF frame delays are whole centiseconds: use the nearest rate 100/n below.
        gif_fps = 100.0 / math.ceil(100.0 / wanted - 1e-9)
        return gif_fps, (int(size[0]), int(size[1]))
    raise ValueError(f"video: expected 'mp4' or 'gif', got {kind!r}")


def render_video(
    result,  # noqa: ANN001 - Result
    path: str | os.PathLike[str],
    *,
    fps: float | None = None,
    size: tuple[int, int] | None = None,
    trails: float | None = None,
    show: Iterable[str] | None = None,
    progress: bool = False,
    speed: float | None = None,
    color_by: str = "state",
    bounds: Box | None = None,
) -> Path:
    """Write a video of `result`; the format comes from the suffix (.mp4 or .gif).

    Video time runs at `speed` (default `render.speed`) simulated seconds per second; frame
    k shows the saved frame nearest to t0 + k · speed / fps. Frames are streamed, so memory
    does not grow with the number of frames.

    Args:
        result: the run (only read).
        path: output file, .mp4 (H.264, yuv420p) or .gif (loops forever).
        fps: frames per second; default `render.fps` (GIF: at most 15).
        size: (width, height) px; default `render.size` (MP4: rounded down to even;
            GIF: scaled to at most 480 px wide).
        trails: trail length, s; default `render.trails`.
        show: layer names; default `render.show`.
        progress: show a tqdm progress bar.
        speed: simulated seconds per video second; default `render.speed`.
        color_by: 'state' or 'robot' (see `FrameRenderer`).
        bounds: world box (x0, y0, x1, y1), m, to show; default fitted.

    Returns:
        The path written.

    Raises:
        RenderError: ffmpeg is missing or failed (the message says what to install).
    """
    path = Path(path)
    kind = path.suffix.lower().lstrip(".")
    if kind not in ("mp4", "gif"):
        raise RenderError(f"video: unknown format {path.suffix!r} of {path}; expected .mp4 or .gif")
    ffmpeg_exe(kind.upper(), "libx264" if kind == "mp4" else "gif")  # fail before drawing
    fps, (width, height) = video_settings(result, kind, fps, size)
    speed = float(speed if speed is not None else result.scenario.render.speed)
    if not (fps > 0 and speed > 0):
        raise ValueError(f"fps and speed: expected positive numbers, got {fps} and {speed}")
    renderer = FrameRenderer(
        result, size=(width, height), show=show, trails=trails, bounds=bounds, color_by=color_by
    )
    indices = frame_indices(result.times, fps, speed)
    if kind == "mp4":
        return _encode(renderer, indices, mp4_pipe(path, width, height, fps, channels=4), progress)
    with tempfile.TemporaryDirectory(prefix="swarm-gif-") as tmp:
        picks = np.unique(np.linspace(0, len(indices) - 1, _PALETTE_SAMPLES).round().astype(int))
        samples = [renderer.render(int(indices[p])).copy() for p in picks]
        palette = make_palette(samples, Path(tmp) / "palette.png")
        del samples
        return _encode(
            renderer, indices, gif_pipe(path, width, height, fps, palette, channels=4), progress
        )


def _encode(renderer: FrameRenderer, indices: np.ndarray, pipe, progress: bool) -> Path:  # noqa: ANN001
    from tqdm.auto import tqdm

    with (
        pipe,
        tqdm(
            total=len(indices), disable=not progress, unit="frame", desc=f"render {pipe.path.name}"
        ) as bar,
    ):
        for i in indices:
            pipe.write(renderer.render_rgbx(int(i)))
            bar.update()
    return pipe.path
