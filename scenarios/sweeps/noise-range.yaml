# Robustness to sensing: Gaussian noise on every sensed relative position (m, per axis)
# crossed with the sensing radius, on the Fig. 4(e) star. Below ε = 10 m a robot no longer
# senses every G_d neighbour, so proximity maintenance acts only on the edges it can see;
# below δ = 2 m even repulsion would go blind. Noise is drawn from the run seed, so each cell
# runs two seeds. 4 × 4 × 2 = 32 runs of 30 s simulated; two to three minutes on 2 cores.
#   swarm-pymunk sweep scenarios/sweeps/noise-range.yaml --workers 2
base: ../paper/fig4e-star-both.yaml
parameters:
  sensing.noise_std: [0.0, 0.02, 0.1, 0.3]   # m
  sensing.range: [3.0, 6.0, 10.0, 14.0]      # m
duration: 30
seeds: 2
success:
  on_boundary_fraction: {min: 0.65}
  min_separation: {min: 0.6}
  edges_kept: {min: 1.0}
