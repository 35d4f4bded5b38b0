# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: escort
seed: 7
duration: 40.0
final_time: 40.0
status: completed
robots: 30
removed: []
metrics:
  boundary_error_max: 0.08000595195
  boundary_error_mean: 0.05007550429
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.9451454675
  edges_kept: null
  energy_final: 0.3374818906
  energy_increase_max: 0.1053629616
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.3041324507
  n_alive: 30
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 5.001372193e-10
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1939646967
positions:
- [-2.4801, 0.0]
- [-2.599402, 0.778551]
- [-2.710078, 1.069114]
- [-2.922516, 1.450806]
- [-3.271399, 1.86778]
- [-3.708117, 2.208544]
- [-4.205716, 2.448562]
- [-4.716872, 2.574503]
- [-5.225819, 2.595913]
- [-5.733313, 2.516606]
- [-6.221895, 2.335872]
- [-6.674525, 2.053729]
- [-7.074332, 1.668242]
- [-7.396732, 1.180345]
- [-7.607261, 0.61111]
- [-7.6801, 0.0]
- [-7.607261, -0.61111]
- [-7.396732, -1.180345]
- [-7.074332, -1.668242]
- [-6.674525, -2.053729]
- [-6.221895, -2.335872]
- [-5.733313, -2.516606]
- [-5.225819, -2.595913]
- [-4.716872, -2.574503]
- [-4.205716, -2.448562]
- [-3.708117, -2.208544]
- [-3.271399, -1.86778]
- [-2.922516, -1.450806]
- [-2.710078, -1.069114]
- [-2.599402, -0.778551]
