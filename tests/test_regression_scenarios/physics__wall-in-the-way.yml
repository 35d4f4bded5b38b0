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
  boundary_error_max: 0.001705487875
  boundary_error_mean: 0.001108997871
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 129.4
  coverage: 0.4275705976
  edges_kept: null
  energy_final: 0.002816353149
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.6370385199
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 1.799865843e-05
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.006819146637
positions:
- [3.168412, -4.693677]
- [2.424021, -2.886609]
- [2.045835, -0.974014]
- [7.299429, -8.826624]
- [5.64798, -7.724337]
- [4.255042, -6.327477]
- [4.255042, 6.327477]
- [5.64798, 7.724337]
- [7.299429, 8.826624]
- [2.045835, 0.974014]
- [2.424021, 2.886609]
- [3.168412, 4.693677]
