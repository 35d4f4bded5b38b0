# yaml-language-server: $schema=../../renders/scenario.schema.json
# A superellipse fence (Fig. 1's shape, a = b = 4 m, p = 2.5, normalised) that grows about its
# centre at 1.2 % per second (scale exp(0.012 t): twice as large after 58 s), with
# feed-forward: each robot moves out with the point of the shape under it. 14 real point
# robots with contact and repulsion; the boundary grows from 26 m to 53 m long, so the
# spacing opens from 1.9 m to 3.8 m as the fence is enlarged (N_max = 16 at the start, the
# smallest it is).
name: growing-superellipse
seed: 5
duration: 60.0
control:
  damping: 1.0
  shape_gain: 1.0
  feedforward: true
  interactions:
    - {kind: repulsion, range: 0.8, exponent: 4}
robots:
  count: 14
  radius: 0.2
  start: {kind: uniform, box: [-1.5, -1.5, 1.5, 1.5]}
shape:
  kind: superellipse
  center: [0.0, 0.0]
  a: 4.0
  b: 4.0
  exponent: 2.5
  normalize: true
  motion: {kind: linear, scale_rate: 0.012}
arena: {kind: walls, box: [-14.0, -14.0, 14.0, 14.0]}
record: {every: 0.2}
metrics: {tolerance: 0.1, speed_tolerance: 0.1}
render: {speed: 4.0, trails: 5.0}
