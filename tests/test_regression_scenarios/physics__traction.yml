# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: traction
seed: 2
duration: 80.0
final_time: 80.0
status: completed
robots: 16
removed: []
metrics:
  boundary_error_max: 0.08
  boundary_error_mean: 0.06094668075
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 44.8
  coverage: 0.8365418942
  edges_kept: null
  energy_final: 5.52099975e-19
  energy_increase_max: 1.087692094
  exploration_kicks: 0
  final_time: 80.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4407559059
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 4.706863862e-19
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.3228683351
positions:
- [5.42, 0.0]
- [4.389621, 3.181101]
- [3.522082, 4.224396]
- [1.247749, 5.43837]
- [-0.043473, 5.54897]
- [-2.250991, 4.931985]
- [-4.379838, 3.202943]
- [-5.314284, 1.096851]
- [-5.58, 0.0]
- [-5.211565, -1.536706]
- [-4.275688, -3.388695]
- [-1.285575, -5.282912]
- [-0.104853, -5.495419]
- [1.810803, -5.257852]
- [4.341234, -3.500409]
- [4.793943, -2.558402]
