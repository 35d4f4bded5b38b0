"""The paper's laws as pure maths, and their compiled kernels.

Eq. 3's shape term and damping, eq. 4–5's pair potentials, sensing (who sees whom), static
graphs G_d, sensed obstacles, `range: auto`. Pure: imports numpy, numba, scipy, `errors`,
`schema` and `shapes` only; never pymunk, imageio or matplotlib, nor a run, the engine or
the results.
"""
