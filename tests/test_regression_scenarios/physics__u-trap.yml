# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: u-trap
seed: 3
duration: 200.0
final_time: 200.0
status: completed
robots: 12
removed: []
metrics:
  boundary_error_max: 9.119660853
  boundary_error_mean: 4.495288153
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.3009238223
  edges_kept: null
  energy_final: 503.9607674
  energy_increase_max: 0.03817915608
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.8093392204
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 0.5
  phi_S: 485.0376868
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.2625373402
positions:
- [3.475343, -5.227831]
- [2.107697, -1.463672]
- [2.601668, -3.416337]
- [-6.890022, -2.954405]
- [-6.881302, -1.737967]
- [-6.881979, -0.582041]
- [-6.881979, 0.582041]
- [-6.881302, 1.737967]
- [-6.890022, 2.954405]
- [2.601668, 3.416337]
- [2.107697, 1.463672]
- [3.475343, 5.227831]
