# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4e-diffdrive
seed: 0
duration: 150.0
final_time: 150.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.07910579577
  boundary_error_mean: 0.01022617331
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 68.8
  coverage: 0.5180579119
  edges_kept: 1.0
  energy_final: 0.06803809443
  energy_increase_max: 0.2497027749
  exploration_kicks: 0
  final_time: 150.0
  max_edge_length: 5.750328838
  max_penetration: 0.0
  min_separation: 1.150383022
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 1.632191068e-06
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.2148932075
positions:
- [0.527752, -23.509446]
- [3.810996, -25.803721]
- [2.082877, -24.786676]
- [5.717752, -26.424589]
- [7.725712, -26.463121]
- [9.618847, -25.785064]
- [12.946224, -21.095198]
- [11.010995, -24.550825]
- [12.181426, -22.943834]
- [13.428701, -19.141814]
- [13.705595, -17.151146]
- [13.867869, -15.150668]
- [15.015119, -10.774919]
- [18.779129, -8.472811]
- [22.428314, -6.815688]
- [20.63026, -7.697854]
- [24.127859, -5.746145]
- [25.642695, -4.432757]
- [26.849265, -2.825939]
- [27.546903, -0.947947]
- [27.551509, 0.918051]
- [26.858057, 2.807377]
- [25.6592, 4.415161]
- [24.148026, 5.731263]
- [22.448045, 6.804746]
- [20.649969, 7.689053]
- [18.685665, 8.510894]
- [14.377362, 11.821911]
- [13.855324, 15.323782]
- [13.686213, 17.337722]
- [13.395099, 19.317914]
- [12.893109, 21.257385]
- [12.092904, 23.104679]
- [10.899704, 24.712005]
- [9.456329, 25.890712]
- [7.540172, 26.488803]
- [5.53545, 26.3889]
- [3.637896, 25.72062]
- [1.930801, 24.676839]
- [0.395701, 23.385549]
