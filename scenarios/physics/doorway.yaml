# yaml-language-server: $schema=../../renders/scenario.schema.json
# A wall with a doorway narrower than the swarm: 12 robots (r = 0.3 m) in a column at
# x = -16 m, y from -9 to 9; a wall at x = -6 with a 3 m door (|y| < 1.5) between them and
# the circle (radius 10, centre (12, 0)); repulsion within 2 m, the obstacle interaction
# within 1.5 m with its steering on (local direction). Effect shown: the law funnels the
# column along the wall and through the door two at a time, and the steering does not get
# in its way. On ∂S at 200 s, point robots: 12 of 12 with it (90 % by 122.7 s, converged at
# 137.5 s), 12 of 12 without (90 % by 120.1 s, converged at 134.6 s); diff-drive: 12 of 12
# with (90 % by 152.9 s, converged at 174.5 s), 12 of 12 without (123.0 s, 136.1 s). The
# steering turns robots that meet the wall beside the door away from it (they cannot sense
# it 1.5 m away; the pull slants along the wall towards it as in a wall's lee), but where
# the push balances the pull its turn is as small as the net force, and they slide back.
# It senses the wall 1.5 m away (the interaction's range): sensing it 8 m away, as
# wall-in-the-way does, turns robots along the wall before they find the door (8 of 12
# point robots on ∂S at 200 s, 4 of 12 diff-drive).
# Without steering: --set control.interactions.1.steer=null.
name: doorway
seed: 3
duration: 200.0
control:
  interactions:
    - {kind: repulsion, range: 2.0, exponent: 4, cutoff: smooth}
    - kind: obstacle
      range: 1.5
      steer: {gain: 1.0, scale: pull, direction: local}   # null: the law alone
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
  - {kind: segment, a: [-6.0, -12.0], b: [-6.0, -1.5], radius: 0.15}
  - {kind: segment, a: [-6.0, 1.5], b: [-6.0, 12.0], radius: 0.15}
render: {speed: 8.0, trails: 20.0}
