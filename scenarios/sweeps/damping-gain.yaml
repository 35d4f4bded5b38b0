# The controller's own gains: damping c (1/s) crossed with the shape gain k_s of eq. 3, on
# the Fig. 4(e) star. Low c with high k_s rings around the boundary; high c crawls.
# 5 × 3 = 15 runs of 30 s simulated; about a minute on 2 cores.
#   swarm-pymunk sweep scenarios/sweeps/damping-gain.yaml --workers 2
base: ../paper/fig4e-star-both.yaml
parameters:
  control.damping: [0.25, 0.5, 1.0, 2.0, 4.0]   # 1/s
  control.shape_gain: [0.25, 1.0, 4.0]
duration: 30
seeds: 1
success:
  on_boundary_fraction: {min: 0.65}
  min_separation: {min: 0.6}
  edges_kept: {min: 1.0}
