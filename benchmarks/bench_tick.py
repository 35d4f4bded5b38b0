"""Tick cost against bare pymunk for 100, 1,000 and 10,000 robots (issue 8).

python benchmarks/bench_tick.py [--memory]      # same as: swarm-pymunk bench --json ...
"""

import sys

from swarm_pymunk.cli import main

if __name__ == "__main__":
    extra = ["--memory"] if "--memory" in sys.argv else []
    sys.exit(main(["bench", "--json", "renders/bench_tick.json", *extra]))
