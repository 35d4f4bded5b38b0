# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig3-letter-P
seed: 3
duration: 10.0
final_time: 10.0
status: completed
robots: 30
removed: []
metrics:
  boundary_error_max: 0.2889166257
  boundary_error_mean: 0.01607422515
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.6909678941
  edges_kept: null
  energy_final: 0.1732143508
  energy_increase_max: 0.03355684395
  exploration_kicks: 0
  final_time: 10.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.5141606487
  n_alive: 30
  obstacle_clips: 0
  on_boundary_fraction: 0.9666666667
  phi_S: 0.08998653494
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.4082447487
positions:
- [-5.161486, -4.212813]
- [2.587296, 1.713841]
- [-5.161382, -1.069998]
- [-3.001577, -4.828062]
- [-1.428382, -1.613447]
- [-1.904428, 0.208138]
- [-0.886604, 0.221843]
- [2.691898, 7.472414]
- [-2.998205, 2.275913]
- [1.087415, 0.437535]
- [-5.168154, 7.577797]
- [-2.996162, -2.898852]
- [-0.443644, 6.212699]
- [-5.166282, 3.311441]
- [-2.989985, -6.544039]
- [-3.005758, 3.320671]
- [1.406605, -1.433729]
- [2.856078, 2.679775]
- [2.176509, 5.31267]
- [-0.423848, -1.575331]
- [3.554603, -0.557933]
- [1.961115, 0.917212]
- [0.133429, 0.220897]
- [-2.273045, -1.281349]
- [-2.99166, 4.609504]
- [2.510966, -1.134591]
- [5.058952, 1.988425]
- [1.230684, 7.885894]
- [2.698797, 4.436052]
- [-3.002847, 5.751349]
