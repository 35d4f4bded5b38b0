# moving-speed.yaml with feed-forward (control.feedforward: true): each robot adds the
# boundary's known velocity to eq. 3, so that in the circle's frame the loop is the static
# one; what is left to break it is the drive (a point robot's top speed 0.22 m/s, a
# TurtleBot3's wheels) and the crowd. 6 × 2 × 2 = 24 runs of 40 s simulated.
#   swarm-pymunk sweep scenarios/sweeps/moving-speed-feedforward.yaml --workers 2
base: ../moving/circle-translating.yaml
parameters:
  shape.motion.speed: [0.025, 0.05, 0.1, 0.15, 0.2, 0.3]   # m/s
  robots.model: [{kind: point}, {kind: diffdrive}]
overrides:
  control.feedforward: true
duration: 40
seeds: 2
success:
  boundary_error_max: {max: 0.1}
