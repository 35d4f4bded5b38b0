"""A run: start, tick loop, clock, timed actions, recorder, interrupts, progress, bench.

The start is drawn from the seed; the loop steps an immutable state. Wires `laws`, `robots`
and `engine` together and hands frames to `results`; never renders.
"""
