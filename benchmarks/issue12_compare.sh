#!/bin/bash
# The bench before and after the architecture rebuild (issue 12), back to back, interleaved.
#
#   git worktree add /tmp/old 867e1c7
#   python -m venv /tmp/old-venv && /tmp/old-venv/bin/pip install -e /tmp/old
#   benchmarks/issue12_compare.sh [/tmp/old /tmp/old-venv] > benchmarks/results/issue12.log
#
# Each tree runs from its own directory with its own interpreter (a `python -c` run from
# another tree's directory imports that tree). 867e1c7 had one robot model, the ideal point;
# this tree measures it as `ideal`, and its default `point` (the real drive) beside it.
# Two rounds, old then new; the load average is printed before each.
set -e
OLD=${1:-/tmp/old}
OLD_VENV=${2:-/tmp/old-venv}
NEW=$(cd "$(dirname "$0")/.." && pwd)
KEYS="'n','bare_ms','full_ms','ratio_b_a','full_every4_ms','ratio_c_a'"
for rep in 1 2; do
  echo "== rep $rep 867e1c7 $(date +%T) load $(cut -d' ' -f1-3 /proc/loadavg)"
  (cd "$OLD" && "$OLD_VENV/bin/python" -c "
import json
from swarm_pymunk.run.bench import run_bench
r = run_bench((1000, 10000), quiet=True)
print(json.dumps([{k: row[k] for k in ($KEYS)} for row in r['rows']]))")
  echo "== rep $rep now $(date +%T) load $(cut -d' ' -f1-3 /proc/loadavg)"
  (cd "$NEW" && python -c "
import json
from swarm_pymunk.run.bench import bench_row
rows = [dict(bench_row(n, m), model=m) for m in ('ideal', 'point') for n in (1000, 10000)]
print(json.dumps([{k: row[k] for k in ('model', $KEYS)} for row in rows]))")
done
