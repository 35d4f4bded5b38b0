# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: rotating-star
seed: 2
duration: 40.0
final_time: 40.0
status: completed
robots: 16
removed: []
metrics:
  boundary_error_max: 3.552021884e-05
  boundary_error_mean: 2.316753209e-05
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 10.6
  coverage: 0.8351088914
  edges_kept: null
  energy_final: 0.5121252586
  energy_increase_max: 23.86119769
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.452565356
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 1.075769592e-08
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.2273689409
positions:
- [5.07521, -2.689316]
- [-3.432886, 3.365373]
- [-3.70524, 2.081843]
- [5.135004, -1.633985]
- [3.50939, -3.66658]
- [4.435896, 3.603843]
- [-2.180399, -4.867292]
- [-1.212953, 5.259169]
- [4.271985, 0.251836]
- [2.006454, -3.782669]
- [-2.90548, 4.827352]
- [-2.703135, -3.703707]
- [-0.240818, -5.529058]
- [-4.434775, -2.139637]
- [2.948628, 4.38788]
- [1.059171, 4.141241]
