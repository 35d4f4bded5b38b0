# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig1-superellipse
seed: 1
duration: 60.0
final_time: 60.0
status: completed
robots: 18
removed: []
metrics:
  boundary_error_max: 0.001021874539
  boundary_error_mean: 7.933438744e-05
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 48.5
  coverage: 0.7755957819
  edges_kept: null
  energy_final: 2.485481754e-07
  energy_increase_max: 3.188991222
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.5647707124
  n_alive: 18
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 1.410703026e-07
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.4082258404
positions:
- [-2.371294, 6.809102]
- [-4.467463, 5.980239]
- [-6.889027, -1.914828]
- [6.968233, -1.165289]
- [2.071966, -6.864576]
- [6.996865, 0.462008]
- [-3.471813, 6.487076]
- [-6.988279, -0.783209]
- [-6.063445, -4.334283]
- [6.135215, -4.21189]
- [6.828971, 2.271242]
- [-1.192986, -6.966304]
- [3.438056, -6.500192]
- [1.867295, 6.894904]
- [0.832735, 6.986599]
- [-6.999217, 0.265357]
- [-3.802194, -6.346072]
- [6.030799, 4.387593]
