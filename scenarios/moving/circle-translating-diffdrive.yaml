# The translating circle of circle-translating.yaml on differential-drive robots: the same
# swarm, start and boundary, each robot a two-wheeled body whose wheels can skid, driven
# through its offset point. The boundary moves at 0.02 m/s, half the point robots' 0.04: at
# 0.04 m/s the diff-drive swarm trails ∂S by about the 0.1 m tolerance and fails 2 of 3 seeds. It is the diff-drive input of the moving-boundary
# atlas (`swarm-pymunk atlas scenarios/moving/circle-translating-diffdrive.yaml --only speed`),
# beside the point robots' file; the breaking speeds are on the Moving boundaries page.
base: circle-translating.yaml
name: circle-translating-diffdrive
robots:
  model: {kind: diffdrive}
shape:
  motion: {velocity: [0.02, 0.0]}
