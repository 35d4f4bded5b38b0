# How fast may the star of scenarios/moving/rotating-star.yaml turn before the law loses it,
# with and without feed-forward (ideal point robots: no top speed)? Turning rates 0.01 to
# 0.16 rad/s (the lobes' tips, 5.75 m out, move at 0.06 to 0.92 m/s). Success: every robot within
# 0.05 m of the turning ∂S at the end. 5 × 2 × 2 = 20 runs of 40 s simulated.
#   swarm-pymunk sweep scenarios/sweeps/moving-turn.yaml --workers 2
base: ../moving/rotating-star.yaml
parameters:
  shape.motion.angular_velocity: [0.01, 0.02, 0.04, 0.08, 0.16]   # rad/s
  control.feedforward: [false, true]
duration: 40
seeds: 2
success:
  boundary_error_max: {max: 0.05}
