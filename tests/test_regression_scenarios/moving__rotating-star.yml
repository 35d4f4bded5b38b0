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
  boundary_error_max: 3.322385851e-05
  boundary_error_mean: 1.789058761e-05
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 9.0
  coverage: 0.8306609101
  edges_kept: null
  energy_final: 0.5167693323
  energy_increase_max: 33.69101899
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.452565356
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 8.069665513e-09
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1679863639
positions:
- [4.610404, -3.48937]
- [-1.931441, 5.563466]
- [-4.319361, 1.332378]
- [4.495453, -0.443612]
- [5.383076, -2.297164]
- [3.903285, 4.391675]
- [-2.38979, -4.568858]
- [-3.373123, 3.854782]
- [4.121413, 1.123012]
- [2.713363, -3.617039]
- [-3.363988, 2.509125]
- [-2.905136, -2.753875]
- [-0.781244, -5.892388]
- [-4.841091, -1.958319]
- [1.993584, 4.205626]
- [-0.716802, 5.075582]
