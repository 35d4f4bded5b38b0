# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4d-star-proximity-path
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.00241936619
  boundary_error_mean: 0.0001091814515
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 12.4
  coverage: 0.3953866883
  edges_kept: 1.0
  energy_final: 0.03017017647
  energy_increase_max: 2.248079273
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: 6.642922025
  max_penetration: 0.0
  min_separation: 0.03935364099
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 7.466615159e-06
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 1.348155235
positions:
- [6.396184, -26.499512]
- [7.031213, -26.511158]
- [5.794171, -26.427468]
- [6.841023, -26.514824]
- [8.362153, -26.300337]
- [9.65244, -25.735108]
- [10.869767, -24.761787]
- [9.187887, -25.985592]
- [9.689409, -25.712647]
- [12.105287, -23.068123]
- [13.509107, -18.669226]
- [14.180791, -12.488725]
- [14.546808, -11.392752]
- [20.190691, -7.889182]
- [25.743189, -4.314907]
- [25.704147, -4.358319]
- [26.732, -3.000931]
- [26.969865, -2.567213]
- [27.558628, -0.664376]
- [27.56786, -0.585667]
- [27.544683, 0.768047]
- [27.551954, 0.715879]
- [27.518027, 0.934545]
- [26.750795, 2.969209]
- [25.87999, 4.163708]
- [24.674459, 5.319779]
- [19.166218, 8.315254]
- [15.689395, 10.007203]
- [14.297181, 12.041405]
- [13.585907, 18.155507]
- [12.361618, 22.569182]
- [11.992546, 23.266828]
- [9.758736, 25.66947]
- [9.957497, 25.537791]
- [9.868283, 25.598368]
- [7.993732, 26.392872]
- [6.496522, 26.505838]
- [6.937089, 26.513751]
- [6.011376, 26.460115]
- [6.386873, 26.498841]
