"""`python -m swarm_pymunk` is the `swarm-pymunk` command."""

import sys

from swarm_pymunk.cli import main

if __name__ == "__main__":
    sys.exit(main())
