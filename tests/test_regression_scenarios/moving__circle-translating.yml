# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: circle-translating
seed: 4
duration: 40.0
final_time: 40.0
status: completed
robots: 16
removed: []
metrics:
  boundary_error_max: 0.02695482885
  boundary_error_mean: 0.01235838351
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 39.4
  coverage: 0.7799988807
  edges_kept: null
  energy_final: 0.01370722746
  energy_increase_max: 0.02343243256
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4958822598
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 0.003465783539
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.3957267915
positions:
- [4.577074, 0.132485]
- [3.255791, -2.488481]
- [1.654252, -2.999282]
- [2.654835, -2.80103]
- [-0.4823, 2.193089]
- [4.287942, -1.291228]
- [2.770291, 2.753945]
- [-1.368099, 0.555658]
- [1.30464, 2.987537]
- [1.026814, -2.948756]
- [-1.102523, -1.34325]
- [-0.012238, 2.539613]
- [-0.814236, -1.807785]
- [0.59909, 2.831299]
- [-0.947047, 1.635546]
- [-0.177198, -2.43168]
