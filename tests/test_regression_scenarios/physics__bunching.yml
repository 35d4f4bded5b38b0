# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: bunching
seed: 8
duration: 90.0
final_time: 90.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 1.159836937
  boundary_error_mean: 0.4700110895
  contacts: 590
  contacts_robot_obstacle: 0
  contacts_robot_robot: 590
  converged_time: null
  coverage: 0.1751378069
  edges_kept: null
  energy_final: 12.78615368
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 90.0
  max_edge_length: null
  max_penetration: 0.002866476006
  min_separation: 0.597133524
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 0.2
  phi_S: 12.76691352
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.0006406365092
positions:
- [-4.240344, -3.561259]
- [-3.408939, -4.236838]
- [-3.160322, -4.782893]
- [-3.641049, -3.563692]
- [-3.879785, 3.2761]
- [-4.472837, 3.185715]
- [-4.835827, -3.499224]
- [-3.995831, -4.112649]
- [-3.514354, -5.267278]
- [-2.249614, -4.551781]
- [-3.645425, 3.953623]
- [-4.217267, 3.772014]
- [-5.066448, 3.09916]
- [-3.763553, -4.720178]
- [-2.598652, -5.039583]
- [-3.067979, -3.743619]
- [-4.005796, 4.432693]
- [-4.829666, 3.668001]
- [-5.433739, -3.470047]
- [-4.592198, -4.047253]
- [-4.350378, -4.596313]
- [-3.880091, -5.742817]
- [-2.967006, -5.513051]
- [-2.36315, -5.590792]
- [-1.998202, -5.115525]
- [-3.20758, 4.363735]
- [-3.488959, 4.893466]
- [-4.391334, 4.891872]
- [-4.603862, 4.230799]
- [-5.42377, 3.586769]
- [-5.662661, 3.036397]
- [-4.128136, -5.196353]
- [-2.730687, -6.06453]
- [-2.812004, -4.294566]
- [-3.874678, 5.352818]
- [-5.19724, 4.14217]
- [-6.031977, -3.485914]
- [-5.015901, -4.47167]
- [-3.332616, -5.98855]
- [-1.783738, -5.746191]
