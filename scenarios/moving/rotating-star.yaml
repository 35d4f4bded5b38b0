# yaml-language-server: $schema=../../renders/scenario.schema.json
# A five-lobed star (mean radius 5 m) turning at 0.05 rad/s about its centre, with the
# feed-forward of the turning frame (control.feedforward: true): each robot adds the frame's
# velocity, its centripetal acceleration and the Coriolis-like turn of its own relative
# velocity (docs/moving.md), so that in the star's frame the loop is the static one and the
# swarm stays on the turning boundary. Ideal point robots (no top speed: the tips of the
# lobes move at 0.3 m/s) with contact and repulsion.
name: rotating-star
seed: 2
duration: 60.0
control:
  damping: 1.0
  shape_gain: 1.0
  feedforward: true
  interactions:
    - {kind: repulsion, range: 0.8, exponent: 4}
robots:
  count: 16
  radius: 0.2
  start: {kind: uniform, box: [-2.0, -2.0, 2.0, 2.0]}
  model: {kind: point, max_speed: null, wheel_friction: null}
shape:
  kind: star
  center: [0.0, 0.0]
  radius: 5.0
  amplitude: 0.15
  lobes: 5
  motion: {kind: linear, angular_velocity: 0.05}
record: {every: 0.2}
metrics: {tolerance: 0.05, speed_tolerance: 0.35}
render: {speed: 4.0, trails: 5.0}
