# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: morph
seed: 6
duration: 60.0
final_time: 60.0
status: completed
robots: 16
removed: []
metrics:
  boundary_error_max: 0.3136117365
  boundary_error_mean: 0.1040655482
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.4948944615
  edges_kept: null
  energy_final: 0.6132948303
  energy_increase_max: 0.04121815419
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.5420929158
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 0.5625
  phi_S: 0.4177363261
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.2825757264
positions:
- [0.7569, -4.077588]
- [-3.412815, -3.503443]
- [4.338678, 1.796501]
- [2.543624, -2.529287]
- [1.72301, -3.770837]
- [-3.680166, 2.117303]
- [-2.505111, 2.946418]
- [3.392823, 2.874598]
- [-4.367779, -2.707384]
- [4.30854, -0.879178]
- [-4.137057, -0.01201]
- [4.846226, 0.729651]
- [-0.60784, 3.543019]
- [-3.124916, 2.783963]
- [3.545322, -1.566823]
- [-3.914119, 1.284254]
