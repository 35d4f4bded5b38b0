# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4e-beacons
seed: 0
duration: 30.0
final_time: 30.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 6.476673174
  boundary_error_max_belief: 6.47038638
  boundary_error_mean: 0.9689942274
  boundary_error_mean_belief: 0.964256411
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.2622147892
  edges_kept: 1.0
  energy_final: 199.2986873
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 30.0
  localisation_error_max: 0.04562680968
  localisation_error_mean: 0.01557717918
  max_edge_length: 5.348564051
  max_penetration: 0.0
  min_separation: 1.196475815
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 0.55
  phi_S: 194.4742635
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.422550352
positions:
- [3.173867, -26.104056]
- [4.82049, -26.269717]
- [3.068393, -24.85459]
- [6.412179, -26.520719]
- [8.264926, -26.353859]
- [9.732575, -25.650335]
- [11.919864, -22.656906]
- [11.105665, -24.502135]
- [12.925038, -23.435982]
- [13.258574, -21.389599]
- [16.374706, -19.904771]
- [15.970172, -16.243496]
- [20.584146, -14.732131]
- [22.549823, -9.95858]
- [24.893898, -7.719831]
- [23.608909, -6.087953]
- [25.099747, -4.963785]
- [26.266452, -3.749333]
- [27.103223, -2.36398]
- [27.5907, -0.846742]
- [27.629966, 0.745075]
- [27.248997, 2.191606]
- [26.424781, 3.580039]
- [25.288548, 4.820155]
- [23.825845, 5.96584]
- [24.488109, 8.421971]
- [20.881745, 9.701178]
- [18.525972, 14.502997]
- [18.51396, 17.546155]
- [16.770525, 20.142094]
- [13.048668, 20.876887]
- [12.381306, 22.365276]
- [11.626966, 23.892498]
- [10.594413, 25.101521]
- [9.293148, 25.99531]
- [7.867535, 26.538902]
- [6.350607, 26.537551]
- [4.772114, 26.205671]
- [3.234197, 24.838689]
- [3.039111, 26.113248]
