# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4c-star-repulsion
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 9.581533703e-05
  boundary_error_mean: 1.132500976e-05
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 44.5
  coverage: 0.5220507833
  edges_kept: null
  energy_final: 1.221074182e-07
  energy_increase_max: 2.247817618
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.7488793021
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 3.271840392e-08
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.174066234
positions:
- [1.954854, -24.692898]
- [0.413702, -23.402362]
- [3.665956, -25.730278]
- [5.566784, -26.385402]
- [7.572762, -26.46574]
- [9.479289, -25.835217]
- [11.042522, -24.577464]
- [12.181546, -22.926921]
- [12.948302, -21.077193]
- [13.429645, -19.128986]
- [13.706631, -17.136988]
- [13.979754, -13.800988]
- [15.304411, -10.335745]
- [18.845712, -8.445712]
- [20.693339, -7.669384]
- [25.682174, -4.381928]
- [22.490581, -6.78007]
- [24.178909, -5.705216]
- [27.52821, -0.874152]
- [26.867576, -2.76276]
- [27.477649, 1.140727]
- [26.733117, 2.999012]
- [25.492286, 4.578943]
- [23.958508, 5.864339]
- [22.248254, 6.912074]
- [20.439171, 7.781682]
- [18.506635, 8.583606]
- [16.430942, 9.52899]
- [14.374144, 11.805132]
- [13.729787, 16.900045]
- [13.469931, 18.903957]
- [13.016384, 20.857582]
- [12.283317, 22.729174]
- [11.192449, 24.405987]
- [9.676975, 25.720245]
- [7.804505, 26.429839]
- [3.872732, 25.827205]
- [2.138739, 24.82444]
- [5.797008, 26.427943]
- [0.584888, 23.562096]
