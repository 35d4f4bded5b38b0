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
  boundary_error_max: 0.002052346378
  boundary_error_mean: 0.001336957303
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 137.5
  coverage: 0.4263047096
  edges_kept: null
  energy_final: 0.004051230487
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 1.060853521
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 2.61300513e-05
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.008100391286
positions:
- [2.045003, -0.969068]
- [3.157086, -4.672911]
- [2.419466, -2.872589]
- [5.619554, -7.701057]
- [4.235182, -6.303439]
- [7.264341, -8.807904]
- [7.264341, 8.807904]
- [4.235182, 6.303439]
- [5.619554, 7.701057]
- [2.419466, 2.872589]
- [3.157086, 4.672911]
- [2.045003, 0.969068]
