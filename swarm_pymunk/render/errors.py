"""The one error type of the renderer."""

from __future__ import annotations


class RenderError(RuntimeError):
    """A video or figure could not be written; the message says what to install or fix."""
