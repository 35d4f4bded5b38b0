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
  boundary_error_max: 8.984554232
  boundary_error_mean: 2.979529832
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.3341366593
  edges_kept: null
  energy_final: 331.4920863
  energy_increase_max: 0.02550576305
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.6013629989
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 0.6666666667
  phi_S: 319.6019797
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.2480191833
positions:
- [2.050126, -1.0]
- [2.448121, -2.96]
- [-6.884567, -0.55171]
- [4.9468, -7.088891]
- [3.610003, -5.441319]
- [-6.904881, -1.737457]
- [-6.904881, 1.737457]
- [3.610003, 5.441319]
- [4.9468, 7.088891]
- [-6.884567, 0.55171]
- [2.448121, 2.96]
- [2.050126, 1.0]
