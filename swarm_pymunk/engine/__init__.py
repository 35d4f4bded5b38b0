"""The physics engine: the pymunk adapter, the only part that imports pymunk.

`protocol.Engine` is what the run and the robots ask of it (read poses, write forces,
torques and velocities, remove bodies, step, report contacts); `world.World` implements it
with pymunk, built from the plain records of `bodies` (bodies, static shapes, physics
settings), never from the scenario; `io_kernels` copies batch records. Imports pymunk,
numpy, numba, `errors` and its own modules only: no robot model, law, run or schema.
"""
