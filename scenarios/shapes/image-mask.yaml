# yaml-language-server: $schema=../../renders/scenario.schema.json
# A shape from a black-and-white mask (dark = inside): heart-mask.png, made by
# make_mask.py beside this file. Its contour is scaled to 16 m tall and fitted by a TPS.
# Capacity (swarm-pymunk check): boundary ≈ 52 m, N_max = 25 for δ = 1 m > N = 20.
name: image-mask
seed: 11
duration: 30.0
control:
  damping: 1.0
  max_force: 10.0
  interactions:
    - {kind: repulsion, range: 1.0, exponent: 4, cutoff: smooth, gain: 0.05}
robots:
  count: 20
  radius: 0.3
  start: {kind: uniform, box: [-9.0, -8.0, 9.0, 8.0], min_spacing: 1.2}
shape:
  kind: image
  path: heart-mask.png
  threshold: 0.5
  height: 16.0
  center: [0.0, 0.0]
metrics:
  tolerance: 0.2
