# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: doorway
seed: 3
duration: 200.0
final_time: 200.0
status: completed
robots: 12
removed: []
metrics:
  boundary_error_max: 9.574101783
  boundary_error_mean: 6.153755121
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.2214689683
  edges_kept: null
  energy_final: 707.8482277
  energy_increase_max: 0.1068990525
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 1.037821906
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 0.3333333333
  phi_S: 682.062806
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.2791574058
positions:
- [-6.882166, -5.158417]
- [-6.876397, -3.991707]
- [-6.876661, -2.861525]
- [-6.887447, -1.682899]
- [2.050123, -0.999981]
- [2.448106, -2.959956]
- [2.448106, 2.959956]
- [2.050123, 0.999981]
- [-6.887447, 1.682899]
- [-6.876661, 2.861525]
- [-6.876397, 3.991707]
- [-6.882166, 5.158417]
