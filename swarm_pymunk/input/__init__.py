"""What the user hands in: YAML read safely, scenarios loaded and checked, files, budgets.

Reads files and validates them against `swarm_pymunk.schema`; builds shapes through
`swarm_pymunk.shapes`. May import `errors`, `schema`, `shapes` and `laws` (for the checks
that need a law's reach); never the engine, a run, results or rendering.
"""
