# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: image-mask
seed: 11
duration: 10.0
final_time: 10.0
status: completed
robots: 20
removed: []
metrics:
  boundary_error_max: 3.388580939
  boundary_error_mean: 0.828043019
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.4262778884
  edges_kept: null
  energy_final: 25.42083937
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 10.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.7762944228
  n_alive: 20
  obstacle_clips: 0
  on_boundary_fraction: 0.5
  phi_S: 25.10920786
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.4690545983
positions:
- [-7.538306, -0.391497]
- [1.425565, -6.925289]
- [-6.588513, 7.167304]
- [-6.094979, -4.461712]
- [8.199262, 1.922631]
- [-4.247561, -0.89932]
- [4.140409, -4.937968]
- [-7.858092, 5.150126]
- [4.976911, -0.85957]
- [7.734651, 0.075269]
- [6.89842, -3.413323]
- [2.485473, -1.804916]
- [-4.768987, 1.674029]
- [-6.107473, 6.558014]
- [5.041592, -4.407966]
- [-1.479939, -5.55364]
- [-7.327434, 6.214542]
- [-1.893625, -6.63284]
- [5.672708, -3.230777]
- [-6.661492, -3.453874]
