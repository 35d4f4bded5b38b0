"""A run: setup, tick loop, clock, timed actions, recorder, interrupts, progress, bench.

`setup` draws the start and per-robot values from the seed; `physical` turns the scenario's
bodies, obstacles, walls and physics block into the engine's records; `sim` wires `laws`,
`robots` and `engine` together (choosing numpy references or compiled twins once, from
`control.backend`); `loop` steps an immutable state; `outcome` turns the ending into a
Result. Hands frames to `results`; never renders.
"""
