# Getting around a wall squarely in the way: the wall's length crossed with the obstacle
# steering (off: the law alone; on with the interaction's 1.5 m range; on with its own 8 m
# range, as physics/wall-in-the-way.yaml ships it), on physics/wall-in-the-way.yaml (12
# robots in a column, a circle beyond the wall). Where the law alone fails (robots stand in
# the wall's lee, a true local minimum) a steering that senses the wall only 1.5 m away
# turns only the robots that meet it with energy above the barrier at its ends; one that
# senses it 8 m away turns them while they still have that energy (E never increases, so
# the turn has to come early). Measured figures: docs/sweeps.md.
# 4 × 3 × 2 seeds = 24 runs of 200 s simulated.
#   swarm-pymunk sweep scenarios/sweeps/wall-steer.yaml --workers 2
base: ../physics/wall-in-the-way.yaml
parameters:
  obstacles.0:   # the wall x = -6, |y| <= L/2, for L = 4, 7, 10 (the scenario's) and 13 m
    - {kind: segment, a: [-6.0, -2.0], b: [-6.0, 2.0], radius: 0.15}
    - {kind: segment, a: [-6.0, -3.5], b: [-6.0, 3.5], radius: 0.15}
    - {kind: segment, a: [-6.0, -5.0], b: [-6.0, 5.0], radius: 0.15}
    - {kind: segment, a: [-6.0, -6.5], b: [-6.0, 6.5], radius: 0.15}
  control.interactions.1.steer:
    - null
    - {gain: 1.0, scale: pull, direction: local}
    - {gain: 1.0, scale: pull, direction: local, range: 8.0}
overrides:
  robots.start.jitter: 0.25   # m: each seed starts elsewhere
duration: 200
seeds: 2
success:
  on_boundary_fraction: {min: 0.9}
