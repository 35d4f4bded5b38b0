# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4b-star-none
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 1.340138548e-07
  boundary_error_mean: 6.692250486e-08
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 11.8
  coverage: 0.3509669854
  edges_kept: null
  energy_final: 9.437160879e-23
  energy_increase_max: 2.248079273
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.03935364099
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 4.732535605e-23
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 1.501471265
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
- [13.4017, -19.276758]
- [14.339692, -11.905638]
- [14.30969, -11.999274]
- [20.016935, -7.963202]
- [26.375972, -3.54217]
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
- [25.542657, 4.527703]
- [18.09204, 8.754109]
- [15.686382, 10.009495]
- [15.193159, 10.447507]
- [13.117507, 20.50511]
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
