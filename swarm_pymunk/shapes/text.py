"""Glyph outlines of a string, from matplotlib's font machinery (a font tool, not plotting).

matplotlib is imported inside the functions, so importing this module costs nothing.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from swarm_pymunk.input.files import regular_file_problem
from swarm_pymunk.shapes.outline import ShapeInputError

MAX_FONT_FILE_BYTES = 128 * 2**20
"""Largest font file, bytes (a pan-CJK OpenType collection is about 40 MiB)."""
GENERIC_FAMILIES = ("sans-serif", "serif", "monospace", "cursive", "fantasy")
PLACEHOLDER_FONTS = ("last resort",)
"""Fonts whose glyphs are all placeholder boxes: never suggested for missing characters."""
_SAMPLES_PER_CURVE = 24  # points per Bézier segment (a glyph's quadratic arcs are short)


def font_file(font: str) -> str:
    """The font file for a family name, a generic family, or a .ttf/.otf path.

    matplotlib's findfont falls back to DejaVu Sans silently; this refuses a family
    whose file does not carry the requested family name.

    Raises:
        ShapeInputError("font", ...): no such font.
    """
    from matplotlib import font_manager

    if font.lower().endswith((".ttf", ".otf", ".ttc")):
        problem = regular_file_problem(font, MAX_FONT_FILE_BYTES)
        if problem is not None:
            raise ShapeInputError("font", f"font file {font!r}: {problem}")
        try:
            font_manager.get_font(font)
        except (RuntimeError, OSError, ValueError) as exc:  # FreeType cannot open it
            raise ShapeInputError("font", f"cannot read font file {font!r}: {exc}") from None
        return font
    prop = font_manager.FontProperties(family=[font])
    try:
        path = font_manager.findfont(prop, fallback_to_default=False)
    except ValueError:
        path = None
    if path is not None and font.lower() not in GENERIC_FAMILIES:
        found = font_manager.get_font(path).family_name
        if found.lower() != font.lower():
            path = None
    if path is None:
        names = sorted({f.name for f in font_manager.fontManager.ttflist})
        shown = ", ".join(names[:8]) + (", ..." if len(names) > 8 else "")
        raise ShapeInputError("font", f"font {font!r} not found (installed: {shown})")
    return path


def text_contours(text: str, font: str = "DejaVu Sans") -> list[np.ndarray]:
    """Closed outline curves of `text` at font size 1 (units of the em), y up.

    Every contour of every glyph, holes included (P, A, R), as (M, 2) float64 polylines
    with the Bézier arcs sampled finely; no closing point repeated.

    Raises:
        ShapeInputError("font", ...): unknown font.
        ShapeInputError("text", ...): nothing visible to draw, or characters the font has no
            glyph for (named, with installed fonts that have them): never a placeholder box.
    """
    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import TextPath

    if not text.strip():
        raise ShapeInputError("text", f"expected visible characters, got {text!r}")
    lines = text_lines(text)
    path_to_font = font_file(font)
    missing = missing_characters(text, path_to_font)
    if missing:
        raise ShapeInputError("text", _missing_message(missing, font))
    prop = FontProperties(fname=path_to_font)
    contours: list[np.ndarray] = []
    for k, line in enumerate(lines):
        if line.strip():  # `\$`: a dollar sign is drawn as itself, never as mathtext
            where = (0.0, -LINE_SPACING * k)
            path = TextPath(where, line.replace("$", r"\$"), size=1.0, prop=prop, usetex=False)
            _glyph_contours(path, contours)
    if not contours:
        raise ShapeInputError("text", f"no glyph outlines for {text!r} in font {font!r}")
    return contours


LINE_SPACING = 1.2
"""Distance between the baselines of two lines of a text shape, em."""


def text_lines(text: str) -> list[str]:
    """The lines of a text shape: a newline (or CR LF) starts a second line.

    Raises:
        ShapeInputError("text", ...): a tab or another control character (it has no glyph:
            a viewer shows a box or nothing, and the shape would differ from the text).
    """
    lines = text.replace("\r\n", "\n").split("\n")
    for k, line in enumerate(lines):
        for c in line:
            if c == "\t" or (ord(c) < 32 or 0x7F <= ord(c) < 0xA0):
                name = "a tab" if c == "\t" else f"the control character U+{ord(c):04X}"
                raise ShapeInputError(
                    "text",
                    f"line {k + 1} of the text holds {name}, which has no glyph: use spaces "
                    "(a newline starts a second line)",
                )
    return lines


def _glyph_contours(path: Any, contours: list[np.ndarray]) -> None:
    """Append the closed outlines of a matplotlib TextPath to `contours` (sampled arcs)."""
    from matplotlib.path import Path

    current: list[np.ndarray] = []
    t = np.linspace(0.0, 1.0, _SAMPLES_PER_CURVE + 1)[1:]
    for segment, code in path.iter_bezier():
        if code == Path.MOVETO:
            _flush(current, contours)
            current = [segment.control_points[:1]]
        elif code == Path.CLOSEPOLY:
            _flush(current, contours)
            current = []
        elif code == Path.LINETO:
            current.append(segment.control_points[1:])
        else:  # CURVE3 / CURVE4
            current.append(segment(t))
    _flush(current, contours)


def missing_characters(text: str, path: str) -> list[str]:
    """The visible characters of `text` the font file at `path` has no glyph for, in order."""
    from matplotlib import font_manager

    face = font_manager.get_font(path)
    chars = dict.fromkeys(c for c in text if not c.isspace())
    return [c for c in chars if face.get_char_index(ord(c)) == 0]


def fonts_with(chars: list[str], avoid: str = "", limit: int = 3) -> list[str]:
    """Installed fonts with a glyph for each of `chars`: family names, at most `limit`.

    Placeholder fonts (whose glyphs are all boxes) are left out; a style of the family
    `avoid` (the font that lacks them, e.g. its bold face) is given as its file path, which
    `shape.font` accepts too.
    """
    from matplotlib import font_manager

    found: list[str] = []
    for entry in sorted(font_manager.fontManager.ttflist, key=lambda f: (f.name, f.fname)):
        name = entry.fname if entry.name.lower() == avoid.lower() else entry.name
        if name in found or any(p in entry.name.lower() for p in PLACEHOLDER_FONTS):
            continue
        try:
            face = font_manager.get_font(entry.fname)
        except (OSError, RuntimeError):
            continue
        if all(face.get_char_index(ord(c)) for c in chars):
            found.append(name)
            if len(found) >= limit:
                break
    return found


def _missing_message(missing: list[str], font: str) -> str:
    shown = " ".join(f"{c!r} (U+{ord(c):04X})" for c in missing[:8])
    others = fonts_with(missing, avoid=font)
    if others:
        more = f" (or {', '.join(map(repr, others[1:]))})" if others[1:] else ""
        hint = f"use shape.font: {others[0]!r}{more}"
    else:
        hint = (
            f"no installed font has them: install one that does (e.g. {_font_for(missing[0])}) "
            "and give its family name or .ttf path as shape.font"
        )
    return f"font {font!r} has no glyph for {shown}: {hint}"


_SCRIPT_FONTS = (  # (first, last code point, a font that has outlines for them)
    (0x1F000, 0x1FAFF, "Noto Emoji, the monochrome one: colour emoji fonts have no outlines"),
    (0x2600, 0x27BF, "Noto Emoji, the monochrome one: colour emoji fonts have no outlines"),
    (0x1100, 0x11FF, "Noto Sans CJK KR for Korean"),
    (0xAC00, 0xD7AF, "Noto Sans CJK KR for Korean"),
    (0x3040, 0x30FF, "Noto Sans CJK JP for Japanese"),
    (0x2E80, 0x9FFF, "Noto Sans CJK SC for Chinese or Japanese"),
    (0x0590, 0x05FF, "Noto Sans Hebrew"),
    (0x0600, 0x06FF, "Noto Sans Arabic"),
    (0x0900, 0x097F, "Noto Sans Devanagari"),
    (0x0E00, 0x0E7F, "Noto Sans Thai"),
)


def _font_for(char: str) -> str:
    """A font family that has an outline for `char`, for the hint of a missing glyph."""
    code = ord(char)
    for first, last, font in _SCRIPT_FONTS:
        if first <= code <= last:
            return font
    return f"Noto Sans, which covers most scripts, for U+{code:04X}"


def _flush(parts: list[np.ndarray], out: list[np.ndarray]) -> None:
    if not parts:
        return
    pts = np.concatenate(parts)
    keep = np.ones(len(pts), dtype=bool)
    keep[1:] = np.any(np.abs(np.diff(pts, axis=0)) > 1e-12, axis=1)
    pts = pts[keep]
    if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
        pts = pts[:-1]
    if len(pts) >= 3:
        out.append(pts)
