"""The package's version (also `swarm_pymunk.__version__`), written in every manifest."""

__version__ = "0.1.0"
