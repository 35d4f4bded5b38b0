# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: wall-in-the-way
seed: 3
duration: 200.0
final_time: 200.0
status: completed
robots: 12
removed: []
metrics:
  boundary_error_max: 9.1857834
  boundary_error_mean: 6.002116447
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.228811313
  edges_kept: null
  energy_final: 679.3033376
  energy_increase_max: 0.04474349252
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.7233261807
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 0.3333333333
  phi_S: 648.5639439
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.4021997309
positions:
- [3.026341, -4.412872]
- [2.313953, -2.48606]
- [-6.895639, -3.324019]
- [-6.877845, -2.299555]
- [-6.871433, -1.348723]
- [-6.884425, -0.45731]
- [-6.884425, 0.45731]
- [-6.871433, 1.348723]
- [-6.877845, 2.299555]
- [-6.895639, 3.324019]
- [2.313953, 2.48606]
- [3.026341, 4.412872]
