# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: growing-superellipse
seed: 5
duration: 30.0
final_time: 30.0
status: completed
robots: 14
removed: []
metrics:
  boundary_error_max: 0.1332557205
  boundary_error_mean: 0.0122751366
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.7334519067
  edges_kept: null
  energy_final: 0.06610583693
  energy_increase_max: 2.393850142
  exploration_kicks: 0
  final_time: 30.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4810369241
  n_alive: 14
  obstacle_clips: 0
  on_boundary_fraction: 0.9285714286
  phi_S: 0.009527347741
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.6323094179
positions:
- [4.304814, 4.385283]
- [0.150389, -5.732149]
- [-5.668991, -1.029467]
- [-0.866497, -5.712914]
- [-4.219287, 4.465616]
- [-0.620343, 5.724778]
- [-5.599878, -0.131738]
- [1.105797, -5.695367]
- [4.342711, -4.34725]
- [-2.754163, 5.347389]
- [-4.184825, -4.49475]
- [5.67951, -1.279596]
- [-5.716077, 0.809296]
- [0.428909, 5.728315]
