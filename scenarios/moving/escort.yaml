# yaml-language-server: $schema=../../renders/scenario.schema.json
# Escort: 30 TurtleBot3-like diff-drive robots encircle a 1 m box that waits 20 s, then moves
# along waypoints at 0.15 m/s through a 6.8 m doorway between two walls and out the other
# side. The target circle (radius 2.6 m) rides on the box (motion: follow), with
# feed-forward of its motion; the box is a kinematic body (it pushes the robots it meets,
# they cannot push it), sensed like the walls by the obstacle interaction; contact and
# repulsion keep the ring spaced.
name: escort
seed: 7
duration: 150.0
control:
  damping: 1.0
  shape_gain: 1.0
  feedforward: true
  interactions:
    - {kind: repulsion, range: 0.25, exponent: 4}
    - {kind: obstacle, range: 0.4}
robots:
  count: 30
  radius: 0.105
  start: {kind: ring, center: [-8.0, 0.0], radius: 3.2}
  model: {kind: diffdrive}
shape:
  kind: circle
  center: [-8.0, 0.0]
  radius: 2.6
  motion: {kind: follow, obstacle: 0}
obstacles:
  - kind: box
    center: [-8.0, 0.0]
    size: [1.0, 1.0]
    motion:
      kind: waypoints
      points:
        - {t: 0.0, offset: [0.0, 0.0]}
        - {t: 20.0, offset: [0.0, 0.0]}
        - {t: 126.67, offset: [16.0, 0.0]}
  - {kind: segment, a: [0.0, -7.0], b: [0.0, -3.4], radius: 0.1}
  - {kind: segment, a: [0.0, 3.4], b: [0.0, 7.0], radius: 0.1}
arena: {kind: walls, box: [-12.0, -7.0, 12.0, 7.0]}
record: {every: 0.25}
metrics: {tolerance: 0.1, speed_tolerance: 0.05}
render: {speed: 6.0, trails: 6.0}
