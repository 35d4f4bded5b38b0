# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: morph
seed: 6
duration: 60.0
final_time: 60.0
status: completed
robots: 20
removed: []
metrics:
  boundary_error_max: 0.5162699558
  boundary_error_mean: 0.1096517793
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.6776171049
  edges_kept: null
  energy_final: 1.568500107
  energy_increase_max: 1.347176574
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4472929513
  n_alive: 20
  obstacle_clips: 0
  on_boundary_fraction: 0.7
  phi_S: 0.8570343977
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1341230217
positions:
- [-0.721887, -3.466905]
- [-4.425713, -1.234044]
- [4.06164, 1.863145]
- [2.182551, -3.00871]
- [0.454082, -4.11304]
- [-2.730963, 2.992342]
- [-4.015363, 2.611754]
- [2.66575, 3.713487]
- [-4.235156, -3.446227]
- [4.278365, -1.047248]
- [-3.809518, -0.123234]
- [5.172174, 0.608992]
- [-0.004669, 3.876802]
- [-1.34699, 2.975013]
- [3.056163, -1.672574]
- [-3.881028, 1.111095]
- [1.193084, 4.610025]
- [-2.21553, -3.568594]
- [1.773914, -4.252563]
- [3.08164, 2.591077]
