# yaml-language-server: $schema=../../renders/scenario.schema.json
# A wall squarely in the way: 12 robots (r = 0.3 m) start in a column at x = -16 m, y from
# -9 to 9; a 10 m wall (x = -6, |y| <= 5) stands between them and the circle (radius 10,
# centre (12, 0)). Smooth repulsion within 2 m, the obstacle interaction within 1.5 m, and
# its steering (a force across each robot's velocity near a sensed surface: it does no
# work, E never increases) sensing the wall 8 m away. Effect shown: the shape pull drives
# robots into the wall's lee, a true local minimum of the potential; the steering splits
# the column and turns each half round the nearer end while the robots still have the
# energy to pass it. On ∂S at 200 s, point robots: 12 of 12 with it (90 % by 123.2 s,
# converged at 129.4 s), 2 of 12 without (10 stand in a line behind the wall); diff-drive
# (robots.model: {kind: diffdrive}): 12 of 12 with (90 % by 124.8 s, converged at 130.0 s),
# 2 of 12 without. Sensing the wall only 1.5 m away (range: null) it turns too late: 4 of
# 12 (point), 2 of 12 (diff-drive). Without steering: --set control.interactions.1.steer=null.
name: wall-in-the-way
seed: 3
duration: 200.0
control:
  interactions:
    - {kind: repulsion, range: 2.0, exponent: 4, cutoff: smooth}
    - kind: obstacle
      range: 1.5
      steer: {gain: 1.0, scale: pull, direction: local, range: 8.0}   # null: the law alone
robots:
  count: 12
  radius: 0.3
  start:
    kind: positions
    xy: [[-16.0, -9.0], [-16.0, -7.36], [-16.0, -5.73], [-16.0, -4.09], [-16.0, -2.45],
             [-16.0, -0.82], [-16.0, 0.82], [-16.0, 2.45], [-16.0, 4.09], [-16.0, 5.73],
             [-16.0, 7.36], [-16.0, 9.0]]
shape: {kind: circle, center: [12.0, 0.0], radius: 10.0}
obstacles:
  - {kind: segment, a: [-6.0, -5.0], b: [-6.0, 5.0], radius: 0.15}
render: {speed: 8.0, trails: 20.0}
