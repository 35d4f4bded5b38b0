# Getting around a wall squarely in the way: the wall's length crossed with the gain of the
# obstacle steering (0: the law alone), on physics/wall-in-the-way.yaml (12 robots in a
# column, a circle beyond the wall). Where the law alone fails (robots stand in the wall's
# lee, a true local minimum) the steering turns robots that meet the wall with energy above
# the barrier at its end towards that end; robots that meet it below the barrier stay
# (E never increases). Measured, robots on ∂S at 200 s of 12 (seeds 0, 1), law alone ->
# with steering: L = 4 m 8, 8 -> 8, 8; 7 m 6, 6 -> 6, 6; 10 m 2, 2 -> 2, 3; 13 m 0, 0 -> 2, 1.
# 4 × 2 × 2 seeds = 16 runs of 200 s simulated (about 5 minutes on one core).
#   swarm-pymunk sweep scenarios/sweeps/wall-steer.yaml --workers 2
base: ../physics/wall-in-the-way.yaml
parameters:
  obstacles.0:   # the wall x = -6, |y| <= L/2, for L = 4, 7, 10 (the scenario's) and 13 m
    - {kind: segment, a: [-6.0, -2.0], b: [-6.0, 2.0], radius: 0.15}
    - {kind: segment, a: [-6.0, -3.5], b: [-6.0, 3.5], radius: 0.15}
    - {kind: segment, a: [-6.0, -5.0], b: [-6.0, 5.0], radius: 0.15}
    - {kind: segment, a: [-6.0, -6.5], b: [-6.0, 6.5], radius: 0.15}
  control.interactions.1.steer.gain: [0.0, 1.0]
overrides:
  robots.start.jitter: 0.25   # m: each seed starts elsewhere
duration: 200
seeds: 2
success:
  on_boundary_fraction: {min: 0.9}
