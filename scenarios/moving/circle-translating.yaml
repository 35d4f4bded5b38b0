# yaml-language-server: $schema=../../renders/scenario.schema.json
# A circle of radius 3 m drifting at 0.04 m/s (a slick, a vehicle): 16 real point robots
# (contact, the TurtleBot-like drive: top speed 0.22 m/s) with repulsion follow its boundary.
# The paper's law (control.feedforward: false) sees only the current s(q, t): in steady state
# every robot trails the moving boundary by c (V·n) / (2 k_s) along its normal n, 2 cm at the
# trailing point here (docs/moving.md derives it); set control.feedforward: true to remove it.
#   swarm-pymunk atlas scenarios/moving/circle-translating.yaml --quick --only speed
# varies shape.motion.speed and finds the speed at which the law loses the boundary
# (docs/moving.md shows it).
name: circle-translating
seed: 4
duration: 80.0
control:
  damping: 1.0
  shape_gain: 1.0
  feedforward: false
  interactions:
    - {kind: repulsion, range: 0.5, exponent: 4}
robots:
  count: 16
  radius: 0.2
  start: {kind: uniform, box: [-2.0, -2.0, 2.0, 2.0]}
shape:
  kind: circle
  center: [0.0, 0.0]
  radius: 3.0
  motion: {kind: linear, velocity: [0.04, 0.0]}
record: {every: 0.2}
metrics: {tolerance: 0.1, speed_tolerance: 0.15}
render: {speed: 4.0, trails: 10.0}
