# yaml-language-server: $schema=../../renders/scenario.schema.json
# Fig. 4(e) on 40 diff-drive robots that find themselves by dead reckoning alone: each robot
# integrates its own wheel encoders (noise 0.002 m/√s per wheel) and a heading noise of
# 0.005 rad/√s, from the true start pose (docs/localisation.md). Effect shown: the estimates
# drift, the robots place the believed points on ∂S, and the true formation degrades as the
# drift grows (tests/test_localisation_scenarios.py).
base: ../physics/fig4e-diffdrive.yaml
name: fig4e-odometry
robots:
  localisation: {kind: odometry, encoder_std: 0.002, heading_std: 0.005}
render: {speed: 10.0, trails: 0.0}
