# yaml-language-server: $schema=../../renders/scenario.schema.json
# fig4e-odometry.yaml with four UWB-like beacons at the corners of a 70 m square (ranges of
# std 5 cm, 2 Hz), fused with the same odometry by an extended Kalman filter on each robot.
# Effect shown: the estimates stay within centimetres of the truth and the formation holds
# as with perfect localisation (tests/test_localisation_scenarios.py).
base: fig4e-odometry.yaml
name: fig4e-beacons
robots:
  localisation:
    kind: beacons
    anchors: [[-35.0, -35.0], [35.0, -35.0], [35.0, 35.0], [-35.0, 35.0]]
    range_std: 0.05
    rate: 2.0
    encoder_std: 0.002
    heading_std: 0.005
