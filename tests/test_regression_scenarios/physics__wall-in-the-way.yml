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
  boundary_error_max: 9.248185128
  boundary_error_mean: 6.025809496
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.2535524463
  edges_kept: null
  energy_final: 680.8788967
  energy_increase_max: 0.05549583084
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.7562350408
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 0.3333333333
  phi_S: 653.7363498
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.3457581553
positions:
- [2.182283, -1.900642]
- [2.794424, -3.90607]
- [-6.878346, -3.755089]
- [-6.888895, -2.615546]
- [-6.87942, -1.551568]
- [-6.887635, -0.508563]
- [-6.887635, 0.508563]
- [-6.87942, 1.551568]
- [-6.888895, 2.615546]
- [-6.878346, 3.755089]
- [2.794424, 3.90607]
- [2.182283, 1.900642]
