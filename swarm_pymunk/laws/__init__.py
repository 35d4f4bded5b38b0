"""The paper's laws as pure maths, and their compiled kernels.

Eq. 3's shape term and damping (`control`), eq. 4–5's pair potentials (`potentials`, on the
clipped power law of `power`), sensing (who sees whom: `sensing`, with the hash of
`splitmix`), neighbour search (`cells`), static graphs G_d (`graphs`), sensed obstacles
(`obstacles`), `range: auto` (`autorange`). Pure: imports numpy, numba, scipy, `errors`,
`schema`, `shapes` and `robots.limits` only; never pymunk, imageio or matplotlib, nor a
run, the engine or the results.

**One record per law.** Each law is a `typing.NamedTuple` whose fields carry the scenario
file's names (`range`, `band`, `exponent`, `gain`, `floor`, `smooth`), built by keyword from
the validated block by its `from_spec`; the numpy reference reads it and the compiled kernel
receives the same record. An absent law is a record that acts on nothing (`absent()`: an
empty range), never a flag.

**One twin pattern.** A part that has a numpy reference and a compiled form is one
`typing.Protocol` (what its caller asks of it: `pairs.PairForces.pair_terms`,
`obstacle_forces.ObstacleForces.term`), two classes that satisfy it (`Numpy<Part>`, the
reference and test oracle; `Compiled<Part>`, the numba kernels of `<part>_kernels`), and
a factory `make_<part>(..., compiled: bool) -> <Protocol>` that builds one of them, with
what it needs precomputed (Verlet lists, packed surfaces). The run calls each factory once,
when it is set up: `run/sim.py` reads `control.backend` once (`compiled = backend ==
"numba"`) and passes that bool to every factory; nothing in the tick asks which form it has.
"""
