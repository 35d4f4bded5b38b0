"""A progress bar for one run (tqdm), in simulated seconds, honest while kernels compile.

It counts physics steps (integers, so it never overshoots its total) and shows simulated
time, the real-time factor and an ETA measured from the first completed step on: the first
step includes numba's compilation (or its cache load), shown as 'compiling' meanwhile.
"""

from __future__ import annotations

import time
from typing import Any


class ProgressBar:
    """Tqdm bar over the physics steps of a run.

    Args:
        name: shown on the left.
        n_steps: physics steps in the run.
        dt: physics step, s.
        updates: about how many redraws over the run.
    """

    def __init__(self, name: str, n_steps: int, dt: float, updates: int = 200):
        from tqdm import tqdm

        self.n_steps = int(n_steps)
        self.dt = float(dt)
        self.every = max(1, self.n_steps // updates)
        self._bar: Any = tqdm(
            total=self.n_steps,
            desc=name,
            bar_format="{desc}: {percentage:3.0f}%|{bar}| {postfix}",
            postfix="compiling",
        )
        self._warm: tuple[int, float] | None = None  # (steps, wall clock) after the first step

    def advance(self, steps_done: int) -> None:
        """`steps_done` physics steps are done."""
        if self._warm is None:
            self._warm = (steps_done, time.perf_counter())
            self._show(steps_done, "")
        elif steps_done % self.every == 0 or steps_done == self.n_steps:
            self._show(steps_done, self._rate(steps_done))

    def _rate(self, steps_done: int) -> str:
        first, wall0 = self._warm  # type: ignore[misc]
        elapsed = time.perf_counter() - wall0
        if steps_done <= first or elapsed <= 0:
            return ""
        per_step = elapsed / (steps_done - first)
        eta = max(self.n_steps - steps_done, 0) * per_step
        return f", {self.dt / per_step:.3g}x real time, ETA {_clock(eta)}"

    def _show(self, steps_done: int, rate: str) -> None:
        done = min(steps_done, self.n_steps)
        self._bar.n = done
        self._bar.set_postfix_str(
            f"{done * self.dt:.1f}/{self.n_steps * self.dt:.1f} s{rate}", refresh=True
        )

    def close(self) -> None:
        """End the bar."""
        self._bar.close()


def _clock(seconds: float) -> str:
    """H:MM:SS or M:SS."""
    s = int(round(seconds))
    h, rest = divmod(s, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"
