# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: circle-translating-diffdrive
seed: 4
duration: 40.0
final_time: 40.0
status: completed
robots: 16
removed: []
metrics:
  boundary_error_max: 0.2366207636
  boundary_error_mean: 0.09160093983
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.7076426482
  edges_kept: null
  energy_final: 0.107730517
  energy_increase_max: 17.27064184
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4505546273
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 0.875
  phi_S: 0.08829913015
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.4558803632
positions:
- [3.69861, 0.257661]
- [2.825559, -2.093628]
- [1.882294, -2.542617]
- [2.267804, -2.802934]
- [-0.778352, 2.61859]
- [3.507646, -1.068101]
- [2.595049, 2.295357]
- [-2.22173, 0.644781]
- [1.159396, 2.896905]
- [1.138661, -2.899642]
- [3.67644, -0.441454]
- [-0.093424, 2.783681]
- [-1.32629, -2.233173]
- [0.391367, 2.904559]
- [-1.319937, 2.242928]
- [-0.390706, -2.754699]
