"""Videos (MP4, GIF) of a Result, streamed frame by frame to ffmpeg."""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.render.data import frame_indices
from swarm_pymunk.render.encode import FfmpegPipe, ffmpeg_exe, gif_pipe, make_palette, mp4_pipe
from swarm_pymunk.render.errors import RenderError
from swarm_pymunk.render.frames import FrameRenderer
from swarm_pymunk.render.layout import FIT_AREA, GIF_AREA
from swarm_pymunk.render.view import Box

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result

GIF_MAX_WIDTH = 640  # px: a GIF of a scenario with an explicit render.size is scaled to this
GIF_MAX_FPS = 15
_PALETTE_SAMPLES = 6  # frames, evenly spread, that the GIF palette is made from


@dataclass(frozen=True, slots=True)
class VideoSettings:
    """How a video of one kind will be framed and timed.

    Attributes:
        fps: frames per second.
        size: (width, height) px of the frame, or None: fitted to the scene.
        area: plot area of a fitted frame, px².
        even: a fitted frame's sides are even (H.264).
    """

    fps: float
    size: tuple[int, int] | None
    area: float
    even: bool


def video_settings(
    result: Result,
    kind: str,
    fps: float | None = None,
    size: tuple[int, int] | None = None,
) -> VideoSettings:
    """The framing and rate a video of `kind` ('mp4' | 'gif') will use.

    MP4: `render.fps`; `size`, else `render.size`, rounded down to even numbers (yuv420p),
    else fitted to the scene (`layout.FIT_AREA`). GIF: at most 15 fps unless given; `size`
    exactly, else `render.size` scaled to at most 640 px wide, else fitted with the smaller
    `layout.GIF_AREA` (HUD text stays readable); the rate is lowered to 100/n fps (GIF delays
    are whole centiseconds), e.g. 30 -> 25 and 15 -> 14.3.
    """
    render = result.scenario.render
    if kind == "mp4":
        wanted = size if size is not None else render.size
        if wanted is not None:
            w, h = (int(v) for v in wanted)
            wanted = (max(w - w % 2, 2), max(h - h % 2, 2))
        return VideoSettings(float(fps if fps is not None else render.fps), wanted, FIT_AREA, True)
    if kind == "gif":
        if size is None and render.size is not None:
            w, h = render.size
            k = min(1.0, GIF_MAX_WIDTH / w)
            size = (max(int(round(w * k)), 2), max(int(round(h * k)), 2))
        wanted = float(fps if fps is not None else min(render.fps, GIF_MAX_FPS))
        # GIF frame delays are whole centiseconds: use the nearest rate 100/n below.
        gif_fps = 100.0 / math.ceil(100.0 / wanted - 1e-9)
        size = None if size is None else (int(size[0]), int(size[1]))
        return VideoSettings(gif_fps, size, GIF_AREA, False)
    raise ValueError(f"video: expected 'mp4' or 'gif', got {kind!r}")


def render_video(
    result: Result,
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
        size: (width, height) px; default `render.size`, else fitted (`video_settings`).
        trails: trail length, s; default `render.trails`.
        show: layer names; default `render.show`.
        progress: show a tqdm progress bar.
        speed: simulated seconds per video second; default `render.speed`.
        color_by: 'state' or 'robot' (see `FrameRenderer`).
        bounds: world box (x0, y0, x1, y1), m, to show; default fitted.

    Returns the path written; raises RenderError when ffmpeg is missing or fails (the message
    says what to install).
    """
    path = Path(path)
    kind = path.suffix.lower().lstrip(".")
    if kind not in ("mp4", "gif"):
        raise RenderError(f"video: unknown format {path.suffix!r} of {path}; expected .mp4 or .gif")
    ffmpeg_exe(kind.upper(), "libx264" if kind == "mp4" else "gif")  # fail before drawing
    setting = video_settings(result, kind, fps, size)
    speed = float(speed if speed is not None else result.scenario.render.speed)
    if not (setting.fps > 0 and speed > 0):
        raise ValueError(f"fps and speed: expected positive numbers, got {setting.fps} and {speed}")
    renderer = FrameRenderer(
        result,
        size=setting.size,
        show=show,
        trails=trails,
        bounds=bounds,
        color_by=color_by,
        area=setting.area,
        even=setting.even,
    )
    indices = frame_indices(result.times, setting.fps, speed)
    if kind == "mp4":
        pipe = mp4_pipe(path, *renderer.size, setting.fps, channels=4)
        return _encode(renderer, indices, pipe, progress)
    return _encode_gif(renderer, indices, path, setting.fps, progress)


def _encode_gif(
    renderer: FrameRenderer, indices: np.ndarray, path: Path, fps: float, progress: bool
) -> Path:
    """Make a palette from a few frames spread over the video, then stream the GIF."""
    with tempfile.TemporaryDirectory(prefix="swarm-gif-") as tmp:
        picks = np.unique(np.linspace(0, len(indices) - 1, _PALETTE_SAMPLES).round().astype(int))
        samples = [renderer.render(int(indices[p])).copy() for p in picks]
        palette = make_palette(samples, Path(tmp) / "palette.png")
        del samples
        pipe = gif_pipe(path, *renderer.size, fps, palette, channels=4)
        return _encode(renderer, indices, pipe, progress)


def _encode(renderer: FrameRenderer, indices: np.ndarray, pipe: FfmpegPipe, progress: bool) -> Path:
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
