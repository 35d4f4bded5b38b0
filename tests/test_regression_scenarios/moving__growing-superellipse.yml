# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: growing-superellipse
seed: 5
duration: 30.0
final_time: 30.0
status: completed
robots: 24
removed: []
metrics:
  boundary_error_max: 0.001887589889
  boundary_error_mean: 0.0001587573509
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 23.8
  coverage: 0.8950947085
  edges_kept: null
  energy_final: 0.06378758729
  energy_increase_max: 2.434592336
  exploration_kicks: 0
  final_time: 30.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4437411281
  n_alive: 24
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 1.729451578e-06
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1367304181
positions:
- [3.3524, 3.761329]
- [-0.101742, -4.704846]
- [-4.57327, -1.610542]
- [-1.137695, -4.65036]
- [-3.300718, 3.803968]
- [-1.264877, 4.633583]
- [-4.697693, -0.50485]
- [0.913925, -4.673488]
- [2.613637, -4.23787]
- [-2.306919, 4.370493]
- [-3.274275, -3.825189]
- [3.436623, -3.687783]
- [-4.081171, 2.903471]
- [-0.246085, 4.7037]
- [4.68324, -0.787827]
- [-4.5552, 1.693093]
- [4.493423, 1.936114]
- [4.125016, -2.829444]
- [0.667101, 4.69063]
- [4.687478, 0.722476]
- [4.504417, -1.896552]
- [-4.700458, 0.441468]
- [-4.017101, -3.006478]
- [1.925161, 4.494546]
