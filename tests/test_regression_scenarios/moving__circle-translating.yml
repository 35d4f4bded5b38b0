# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: circle-translating
seed: 4
duration: 40.0
final_time: 40.0
status: completed
robots: 16
removed: []
metrics:
  boundary_error_max: 0.4472642633
  boundary_error_mean: 0.0917776854
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.689046765
  edges_kept: null
  energy_final: 0.612071657
  energy_increase_max: 4.035501667
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.5051369763
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 0.75
  phi_S: 0.4272993883
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.06653829395
positions:
- [6.204942, 1.979472]
- [4.882892, -2.878802]
- [3.87239, -3.027419]
- [5.827657, -2.36926]
- [0.744462, 1.065843]
- [6.52251, -1.56068]
- [5.158935, 2.75139]
- [1.13659, 0.100038]
- [4.174614, 3.008545]
- [2.849365, -2.827827]
- [0.646216, -0.797348]
- [2.212705, 2.507168]
- [1.393531, -1.488564]
- [3.127201, 2.913451]
- [1.526643, 1.74373]
- [1.942137, -2.334357]
