# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: mass-spread
seed: 0
duration: 150.0
final_time: 150.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.9730990581
  boundary_error_mean: 0.2713326489
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.133681331
  edges_kept: null
  energy_final: 11.47335503
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 150.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 1.18075996
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 0.15
  phi_S: 5.763960056
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.488522171
positions:
- [2.887742, -25.556062]
- [4.190559, -26.408492]
- [5.456946, -26.00909]
- [6.764439, -26.625134]
- [8.413499, -26.863044]
- [10.06558, -26.13643]
- [11.024831, -24.200363]
- [11.971379, -24.991625]
- [12.470269, -22.873478]
- [13.263299, -21.065189]
- [13.628374, -19.297375]
- [13.802135, -16.349179]
- [16.646015, -9.883207]
- [21.719693, -7.217433]
- [24.138859, -6.353532]
- [24.412146, -5.096909]
- [25.886358, -4.707102]
- [26.76304, -3.414295]
- [27.498081, -2.187028]
- [27.846225, -0.793232]
- [27.474488, 0.781604]
- [27.280547, 2.224252]
- [26.934433, 3.584302]
- [25.789096, 4.619579]
- [24.336851, 5.615271]
- [23.107182, 6.532706]
- [20.844, 7.894087]
- [14.677253, 12.571357]
- [13.896422, 17.051402]
- [13.566645, 19.25876]
- [13.194332, 20.683737]
- [12.733014, 22.100717]
- [11.873971, 23.6421]
- [10.999791, 24.951544]
- [9.908011, 25.693628]
- [8.074083, 26.628366]
- [6.443064, 26.669531]
- [5.131289, 26.897047]
- [3.904202, 26.004153]
- [2.548139, 25.228224]
