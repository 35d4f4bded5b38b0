# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4c-diffdrive
seed: 0
duration: 150.0
final_time: 150.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.07910579577
  boundary_error_mean: 0.01185162027
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 67.5
  coverage: 0.5164140841
  edges_kept: null
  energy_final: 2.941581904e-28
  energy_increase_max: 0.3731987797
  exploration_kicks: 0
  final_time: 150.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 1.150383022
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 2.145701662e-28
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.2088086884
positions:
- [0.52282, -23.504868]
- [3.805686, -25.80082]
- [2.081074, -24.785395]
- [5.711552, -26.422902]
- [7.728631, -26.46418]
- [9.618283, -25.786704]
- [12.948076, -21.088807]
- [11.01385, -24.549288]
- [12.182009, -22.9416]
- [13.429719, -19.135592]
- [13.705997, -17.147054]
- [13.867968, -15.149268]
- [15.015119, -10.774919]
- [18.773078, -8.47527]
- [22.419435, -6.820592]
- [20.621853, -7.701612]
- [24.118683, -5.75275]
- [25.632551, -4.442961]
- [26.840545, -2.839533]
- [27.542814, -0.960015]
- [27.554049, 0.908363]
- [26.865761, 2.794666]
- [25.668291, 4.405777]
- [24.152519, 5.727706]
- [22.460546, 6.797935]
- [20.664006, 7.682858]
- [18.814515, 8.458438]
- [14.389322, 11.998245]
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
