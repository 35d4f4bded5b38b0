# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: circle-translating-diffdrive
seed: 4
duration: 40.0
final_time: 40.0
status: completed
robots: 16
removed: []
metrics:
  boundary_error_max: 0.09992902384
  boundary_error_mean: 0.08926651567
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 26.4
  coverage: 0.7531584177
  edges_kept: null
  energy_final: 0.00820710315
  energy_increase_max: 16.2109833
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4609121639
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 0.002745536312
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.3891154949
positions:
- [4.48994, 0.2422]
- [3.129363, -2.475314]
- [1.840902, -2.908998]
- [2.436203, -2.792394]
- [-0.48844, 2.282187]
- [4.176467, -1.336062]
- [2.838554, 2.63517]
- [-1.460524, 0.491566]
- [1.156158, 2.896775]
- [1.132728, -2.895737]
- [4.449648, -0.539965]
- [-0.061514, 2.60487]
- [-0.889447, -1.840798]
- [0.41592, 2.846712]
- [-0.894774, 1.833629]
- [-0.193672, -2.518154]
