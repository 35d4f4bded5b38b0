# The translating circle of circle-translating.yaml on differential-drive robots: the same
# swarm, start, boundary and speed (0.04 m/s), each robot a two-wheeled body whose wheels can
# skid, driven through its offset point. It is the diff-drive input of the moving-boundary
# atlas (`swarm-pymunk atlas scenarios/moving/circle-translating-diffdrive.yaml --only speed`),
# beside the point robots' file; the breaking speeds are on the Moving boundaries page.
base: circle-translating.yaml
name: circle-translating-diffdrive
robots:
  model: {kind: diffdrive}
