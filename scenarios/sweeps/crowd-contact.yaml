# Contact that matters: the 40 robots of Fig. 4(b) (no interactions, so nothing keeps them
# apart but their bodies) start packed in one hexagonal cluster beside the star's right lobe
# (centres 0.62 m apart, radius 0.3 m) with robot-robot collisions on, and all rush to the
# same stretch of ∂S, where they pile up in layers: 47 to 13,000 contacts per run (on the
# default drive, a TurtleBot3's 0.22 m/s). Contact friction decides how far the pile slides
# along ∂S, elasticity how often the robots bounce. Measured (this file): success (mean
# distance to ∂S <= 0.18 m) 4 of 6 runs frictionless, none at μ >= 0.5 (median mean distance
# 0.17 → 0.55 → 0.78 m at μ = 0, 0.5, 1); median contacts 295 at e = 0, 394 at 0.5, 1,017 at
# 0.9 (grip keeps the pile touching, so it makes fewer new contacts: 3,143 at μ = 0, 64 at
# μ = 1). The cluster is jittered from the seed, so the two replicates differ.
# 4 × 3 × 2 = 24 runs of 60 s simulated.
#   swarm-pymunk sweep scenarios/sweeps/crowd-contact.yaml --workers 2
base: ../paper/fig4b-star-none.yaml
parameters:
  robots.friction: [0.0, 0.5, 1.0, 2.0]
  robots.elasticity: [0.0, 0.5, 0.9]
overrides:
  physics.collisions: true
  robots.start: {kind: cluster, center: [27.0, 0.0], spacing: 0.62, jitter: 0.5}
duration: 60
seeds: 2
success:
  boundary_error_mean: {max: 0.18}   # the pile's mean distance to ∂S, m (a layer is 0.6 m)
