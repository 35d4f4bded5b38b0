"""Outlines of a black-and-white mask image: dark pixels are inside the shape.

The image is read with PIL (PNG, JPEG, BMP, ...) as a viewer shows it (EXIF orientation
applied, any colour mode converted), turned to grey in 0..1 (alpha: transparent counts as
white), padded with one white pixel so every contour closes, and
contoured at `threshold` with contourpy (sub-pixel accurate on anti-aliased edges).
Coordinates are pixel units, x to the right, y up (row 0 is the top of the image). A mask
of more than MAX_IMAGE_PIXELS is refused from its header, before it is decoded.
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.input.files import regular_file_problem
from swarm_pymunk.shapes.outline import ShapeInputError, polyline_length

MAX_IMAGE_PIXELS = 4096 * 4096
"""Largest mask image, pixels (the outline is what counts: scale larger masks down)."""
MAX_IMAGE_FILE_BYTES = 256 * 2**20
"""Largest mask image file, bytes (a 4096² RGBA PNG is at most 64 MiB)."""


def image_pixels(path: str) -> int | None:
    """Pixels of an image file from its header (nothing decoded); None if unreadable."""
    if regular_file_problem(path, MAX_IMAGE_FILE_BYTES) is not None:
        return None  # read_grey says why
    try:
        from PIL import Image

        with Image.open(path) as im:
            w, h = im.size
    except Exception:  # unreadable: read_grey reports why
        return None
    return int(w) * int(h)


def read_grey(path: str) -> np.ndarray:
    """The image at `path` as (H, W) float64 grey levels in 0..1 (0 black).

    Raises:
        ShapeInputError("path", ...): missing or unreadable file.
    """
    problem = regular_file_problem(path, MAX_IMAGE_FILE_BYTES)
    if problem is not None:
        raise ShapeInputError("path", f"image {path}: {problem}")
    pixels = image_pixels(path)
    if pixels is not None and pixels > MAX_IMAGE_PIXELS:
        raise ShapeInputError(
            "path",
            f"the mask image {path} has {pixels:,} pixels, more than {MAX_IMAGE_PIXELS:,} "
            "(4096 × 4096): scale it down",
        )
    try:
        img = _decode(path)
    except Exception as exc:  # PIL raises many types for bad files
        raise ShapeInputError("path", f"cannot read image {path}: {exc}") from None
    if img.ndim != 2:
        raise ShapeInputError("path", f"expected a 2-D image, got an array of shape {img.shape}")
    return np.clip(img, 0.0, 1.0)


_FULL_SCALE = {"1": 1.0, "L": 255.0, "LA": 255.0, "F": 1.0}
"""Mode -> the value of white, for the modes read as they are (others are converted)."""


def _decode(path: str) -> np.ndarray:
    """The first frame of the image as (H, W) float64 grey in 0..1, as a viewer shows it.

    The EXIF orientation is applied (a phone photo stored sideways is read upright); palette,
    CMYK, YCbCr and other colour modes are converted to RGB(A) by PIL; 16-bit images are
    scaled by 65535 (not by the range of their storage type); alpha composites onto white.
    """
    from PIL import Image, ImageOps

    with Image.open(path) as im:
        im.seek(0)
        im = ImageOps.exif_transpose(im)
        if im.mode.startswith("I;16"):
            return np.asarray(im).astype(float) / 65535.0
        if im.mode == "I":  # 32-bit integers: a 16-bit PNG or TIFF is the usual source
            raw = np.asarray(im).astype(float)
            return raw / (65535.0 if raw.max(initial=0) <= 65535 else 2.0**32 - 1)
        if im.mode not in _FULL_SCALE:
            im = im.convert("RGBA" if "A" in im.mode or "transparency" in im.info else "RGB")
        img = np.asarray(im).astype(float) / _FULL_SCALE.get(im.mode, 255.0)
    if img.ndim == 3 and img.shape[2] in (2, 4):
        alpha = img[..., -1]
        colour = img[..., :-1].mean(axis=2)
        img = alpha * colour + (1.0 - alpha)
    elif img.ndim == 3:
        img = img[..., :3].mean(axis=2)
    return img


def mask_contours(
    grey: np.ndarray, threshold: float, min_length: float = 0.0
) -> tuple[list[np.ndarray], int]:
    """Closed contours of grey < threshold in pixel units, y up; and how many were dropped.

    Contours shorter than `min_length` pixels (specks) are dropped.

    Raises:
        ShapeInputError("path", ...): no pixel is darker than the threshold.
    """
    import contourpy

    if not np.any(grey < threshold):
        raise ShapeInputError(
            "path", f"no pixel is darker than threshold {threshold}: the mask is empty"
        )
    padded = np.pad(grey, 1, constant_values=1.0)
    h, w = padded.shape
    x = np.arange(w, dtype=float) - 1.0
    y = (grey.shape[0] - 1) - (np.arange(h, dtype=float) - 1.0)  # row 0 at the top
    gen = contourpy.contour_generator(x, y, padded, line_type=contourpy.LineType.Separate)
    contours, dropped = [], 0
    for line in gen.lines(threshold):
        pts = np.asarray(line, dtype=float)
        if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
            pts = pts[:-1]
        if len(pts) < 3 or polyline_length(pts) < min_length:
            dropped += 1
            continue
        contours.append(pts)
    if not contours:
        raise ShapeInputError("path", "the mask has only specks smaller than the point spacing")
    return contours, dropped
