# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest <this test file> --force-regen   (then review the diff)
format: 1
scenario: high-friction
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.8449100185
  boundary_error_mean: 0.2402966851
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  edges_kept: 1.0
  energy_final: 16.34338871
  energy_increase_max: 0.7964808602
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: 5.657143322
  min_separation: 0.6899228427
  n_alive: 40
  on_boundary_fraction: 0.475
  phi_S: 6.016526805
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1377131861
positions:
- [0.269912, -14.268727]
- [1.709052, -15.390006]
- [3.101149, -16.158051]
- [4.544292, -15.976329]
- [5.958016, -16.24376]
- [6.149413, -14.842442]
- [8.195308, -11.71337]
- [7.445153, -14.75653]
- [7.689839, -13.280786]
- [8.38932, -9.794141]
- [8.618706, -7.594602]
- [9.540523, -6.031885]
- [11.031039, -5.312386]
- [15.00185, -3.760762]
- [13.684106, -4.069961]
- [12.438458, -4.763731]
- [17.090138, -1.544236]
- [15.855363, -1.208251]
- [16.234661, -2.66298]
- [14.928382, -2.504043]
- [17.637355, -0.251481]
- [16.395012, 0.051703]
- [17.280712, 1.237896]
- [16.478543, 2.556394]
- [15.125938, 2.561019]
- [15.910658, 1.308991]
- [13.854789, 3.802146]
- [15.157291, 3.804864]
- [12.850385, 4.66866]
- [11.535451, 5.116508]
- [10.176345, 5.657434]
- [8.917122, 6.612088]
- [8.502431, 8.389209]
- [8.256885, 11.225363]
- [7.78928, 13.117549]
- [5.832413, 15.774135]
- [6.962613, 14.635099]
- [2.859553, 15.955048]
- [4.411895, 16.339743]
- [1.250944, 15.084409]
