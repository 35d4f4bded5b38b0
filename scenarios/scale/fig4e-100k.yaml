# yaml-language-server: $schema=../../renders/scenario.schema.json
# Scale (issue 15): fig. 4(e)'s law (repulsion δ = 2, k = 4; proximity ε = 10 in a band of 5 on
# a path graph) on 100,000 colliding point robots with the default real drive, at the spacing of
# `swarm-pymunk bench` (fig4e's 40 robots per 14 m of star radius: R0 = 14 · N / 40 = 35 km, so
# neighbours on the ring start 2.2 m apart, beyond δ). The robots start on the star's mean
# circle, numbered by angle (every path edge starts at 2.2 m < ε), and head for ∂S at the drive's
# top speed. `--set robots.count=N --set shape.radius=R --set robots.start.radius=R` with
# R = 0.35 N gives the same swarm at another size (the test runs N = 400).
name: fig4e-100k
seed: 0
duration: 30.0
physics:
  dt: 0.01
control:
  interactions:
    - {kind: repulsion, range: 2.0, exponent: 4}
    - {kind: proximity, range: 10.0, band: 5.0, exponent: 4, graph: path}
robots:
  count: 100000
  radius: 0.3
  start: {kind: ring, radius: 35000.0, jitter: 0.3}
shape: {kind: star, radius: 35000.0, amplitude: 0.2, lobes: 5}
record: {every: 0.1}
render: {fps: 30, speed: 10.0, trails: 0.0}
