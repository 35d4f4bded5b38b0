# yaml-language-server: $schema=../../renders/scenario.schema.json
# A dense crowd of 120 diff-drive robots (r = 0.2 m) that dead-reckon with noiseless encoders:
# they start packed in a hexagonal cluster and drive to a circle of radius 3 m that holds
# ~47 side by side, so most must press against the others. Effect shown: contact makes the
# wheels slip and the bodies slide sideways, which the encoders cannot see, so the estimates
# drift although no sensor is noisy; the same robots without contact (physics.collisions:
# false) drift far less (tests/test_localisation_scenarios.py).
name: dense-crowd-odometry
seed: 1
duration: 30.0
control:
  interactions: []
robots:
  count: 120
  radius: 0.2
  start: {kind: cluster, center: [0.25, 0.15], spacing: 0.5}
  model: {kind: diffdrive}
  localisation: {kind: odometry}
shape: {kind: circle, center: [0.0, 0.0], radius: 3.0}
record: {every: 0.1}
render: {speed: 3.0, trails: 0.0}
