# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: failures
seed: 5
duration: 180.0
final_time: 180.0
status: completed
robots: 20
removed:
- 0
- 5
- 8
- 9
- 11
- 12
- 15
- 16
- 22
- 25
metrics:
  boundary_error_max: 0.003230745928
  boundary_error_mean: 0.002183482907
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 67.3
  coverage: 0.9206232324
  edges_kept: null
  energy_final: 0.122445658
  energy_increase_max: 2.109238213e-05
  exploration_kicks: 0
  final_time: 180.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 1.986098663
  n_alive: 20
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 0.000118613079
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1680016273
positions:
- [9.907822, 1.377714]
- [9.167516, 4.001998]
- [7.716391, 6.364776]
- [5.604809, 8.284313]
- [2.90237, 9.571142]
- [-0.328198, 9.995184]
- [-5.013814, 8.652264]
- [-8.745089, 4.850507]
- [-9.904942, 1.379933]
- [-9.793178, -2.029169]
- [-8.704682, -4.926071]
- [-6.912212, -7.229739]
- [-4.614917, -8.874494]
- [-1.996719, -9.801567]
- [0.751889, -9.974675]
- [3.431029, -9.396214]
- [5.842896, -8.119282]
- [7.811574, -6.248433]
- [9.199722, -3.92807]
- [9.914909, -1.326351]
