"""The physics engine: the pymunk adapter, the only part that imports pymunk.

`protocol.Engine` is what the run and the robots ask of it (read poses, write forces,
torques and velocities, remove bodies, step, report contacts); `world.World` implements it
with pymunk, built from the plain records of `bodies` (bodies, static shapes, physics
settings), never from the scenario; it reads and writes the robots' state through `direct`
(compiled loads and stores at the cpBody offsets, `direct_kernels`, chosen by a self-test
at world creation) or else through `pymunk.batch`, whose records `io_kernels` copies.
Imports pymunk, numpy, numba (and llvmlite, for the loads and stores), `errors` and its own
modules only: no robot model, law, run or schema.
"""
