# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: wall
seed: 4
duration: 200.0
final_time: 200.0
status: completed
robots: 20
removed: []
metrics:
  boundary_error_max: 6.785070283e-10
  boundary_error_mean: 2.189938009e-10
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 166.1
  coverage: 0.4884056153
  edges_kept: null
  energy_final: 8.457185068e-18
  energy_increase_max: 0.01947689944
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.5166141435
  n_alive: 20
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 1.71100152e-18
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.01365572237
positions:
- [-0.479433, 2.778586]
- [2.780492, 0.151]
- [6.946492, 0.960422]
- [7.961054, 1.948762]
- [-0.761482, 3.474128]
- [5.627514, 0.272295]
- [4.913235, 0.084107]
- [1.455371, 0.695948]
- [8.352821, 2.539726]
- [8.665104, 3.200888]
- [0.338677, 1.594899]
- [-0.106875, 2.148058]
- [0.868448, 1.102131]
- [6.27669, 0.548407]
- [7.488382, 1.417934]
- [8.874359, 3.886166]
- [-0.934245, 4.191775]
- [4.211253, 0.004465]
- [3.481579, 0.026949]
- [2.10206, 0.374222]
