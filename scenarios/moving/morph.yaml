# yaml-language-server: $schema=../../renders/scenario.schema.json
# A GRASP-style sequence without jumps: a circle morphs into a five-lobed star over 10 s
# (schedule blend: the field (1 − β) s_circle + β s_star, β = 3x² − 2x³ of the time since the
# switch over the blend time), which then morphs into an ellipse turned by 0.5 rad, while the
# whole ellipse drifts along waypoints. 16 real point robots with contact and repulsion.
name: morph
seed: 6
duration: 90.0
control:
  damping: 1.0
  shape_gain: 1.0
  interactions:
    - {kind: repulsion, range: 0.6, exponent: 4}
robots:
  count: 16
  radius: 0.2
  start: {kind: uniform, box: [-2.0, -2.0, 2.0, 2.0]}
shape: {kind: circle, center: [0.0, 0.0], radius: 4.0}
schedule:
  - at: 25.0
    blend: 10.0
    shape: {kind: star, center: [0.0, 0.0], radius: 4.5, amplitude: 0.12, lobes: 5}
  - at: 55.0
    blend: 10.0
    shape:
      kind: ellipse
      center: [0.0, 0.0]
      a: 5.5
      b: 3.0
      angle: 0.5
      motion:
        kind: waypoints
        interpolation: cubic
        points:
          - {t: 0.0, offset: [0.0, 0.0]}
          - {t: 35.0, offset: [1.5, 1.0]}
record: {every: 0.2}
metrics: {tolerance: 0.1, speed_tolerance: 0.05}
render: {speed: 4.0, trails: 5.0}
