"""What the user hands in: YAML read safely, scenarios loaded and checked, files, budgets.

Reads files and validates them against `swarm_pymunk.schema`; builds shapes through
`swarm_pymunk.shapes`. May import `errors`, `schema`, `shapes`, `laws` (for the checks that
need a law's reach) and, in `budget` only, the layout of what a run will write
(`results.store`'s chunks, `results.inputs`' copies), to estimate it before the run; never
the engine, a run or rendering.
"""
