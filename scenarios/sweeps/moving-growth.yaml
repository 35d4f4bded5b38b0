# How fast may the fence of scenarios/moving/growing-superellipse.yaml grow before the law
# loses it, with and without feed-forward (real point robots, top speed 0.22 m/s)? Growth
# rates 0.003 to 0.03 1/s (over 40 s: 1.13 to 3.3 times larger). Success: every robot within
# 0.1 m of the growing ∂S at the end. 5 × 2 × 2 = 20 runs of 40 s simulated.
#   swarm-pymunk sweep scenarios/sweeps/moving-growth.yaml --workers 2
base: ../moving/growing-superellipse.yaml
parameters:
  shape.motion.scale_rate: [0.003, 0.006, 0.012, 0.02, 0.03]   # 1/s
  control.feedforward: [false, true]
duration: 40
seeds: 2
success:
  boundary_error_max: {max: 0.1}
