# yaml-language-server: $schema=../../renders/scenario.schema.json
# Any word as a target: ROBOT in DejaVu Serif (bundled with matplotlib), 10 m tall.
# Holes (O, B, R) are boundaries too. Change `text`, `font` and `height` to taste; check
# the capacity with `swarm-pymunk check` (N < N_max) and look at the field with
# `swarm-pymunk shape` (capacity: boundary ≈ 285 m, N_max = 172 for δ = 0.75 m > N = 80).
name: your-text
seed: 5
duration: 40.0
control:
  damping: 1.0
  max_force: 10.0
  interactions:
    # gain 0.012 ≈ 0.05 × 0.75^5: the same force at the same fraction of δ as fig6-LUIZ
    - {kind: repulsion, range: 0.75, exponent: 4, cutoff: smooth, gain: 0.012}
robots:
  count: 80
  radius: 0.25
  start: {kind: uniform, box: [-21.0, -5.0, 21.0, 5.0], min_spacing: 1.0}
shape:
  kind: text
  text: ROBOT
  height: 10.0
  center: [0.0, 0.0]
  font: DejaVu Serif
metrics:
  tolerance: 0.2
