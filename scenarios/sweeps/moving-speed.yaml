# How fast may a boundary move before the paper's law loses it? The translating circle of
# scenarios/moving/circle-translating.yaml (radius 3 m, 16 robots, repulsion δ = 0.5 m) at
# boundary speeds 0.025 to 0.4 m/s, for real point robots (top speed 0.22 m/s) and
# TurtleBot3-like diff-drive robots, with the paper's law (no feed-forward; for the law with
# it: moving-speed-feedforward.yaml). Success: every robot within 0.1 m of the moving ∂S at
# the end. 6 × 2 × 2 = 24 runs of 40 s simulated; a few minutes on 2 cores.
#   swarm-pymunk sweep scenarios/sweeps/moving-speed.yaml --workers 2
base: ../moving/circle-translating.yaml
parameters:
  shape.motion.speed: [0.025, 0.05, 0.1, 0.15, 0.2, 0.3]   # m/s
  robots.model: [{kind: point}, {kind: diffdrive}]
overrides:
  control.feedforward: false
duration: 40
seeds: 2
success:
  boundary_error_max: {max: 0.1}
