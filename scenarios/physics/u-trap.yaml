# yaml-language-server: $schema=../../renders/scenario.schema.json
# A U-shaped trap open away from the shape: 12 robots (r = 0.3 m) in a column at x = -16 m,
# y from -9 to 9; a U (its bottom the 10 m wall x = -6, |y| <= 5, its arms 5 m long towards
# the robots) between them and the circle (radius 10, centre (12, 0)); repulsion within 2 m,
# the obstacle interaction within 1.5 m with its steering on, sensing 8 m away. Effect
# shown: a deep trap holds robots. With the steering four robots still end inside the U
# (point: the two nearest the centre line and the two that start just outside its mouth;
# diff-drive: the four outermost, drawn in round the arms' ends): once a robot meets the
# bottom with less energy than the barrier at the arms' ends no force that does no work
# lifts it out.
# On ∂S at 200 s: point robots 8 of 12 with the steering (half of the swarm by 116.6 s),
# 4 of 12 without; diff-drive 8 of 12 with (half by 135.5 s; 2 contacts), 4 of 12 without. Sensing
# only 1.5 m away (range: null): 6 of 12 (point), 4 of 12 (diff-drive).
# Without steering: --set control.interactions.1.steer=null.
name: u-trap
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
  - {kind: segment, a: [-11.0, 5.0], b: [-6.0, 5.0], radius: 0.15}
  - {kind: segment, a: [-11.0, -5.0], b: [-6.0, -5.0], radius: 0.15}
render: {speed: 8.0, trails: 20.0}
