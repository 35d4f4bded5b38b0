# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: passage
seed: 6
duration: 150.0
final_time: 150.0
status: completed
robots: 20
removed: []
metrics:
  boundary_error_max: 0.06057017654
  boundary_error_mean: 0.01244081474
  contacts: 15
  contacts_robot_obstacle: 0
  contacts_robot_robot: 15
  converged_time: null
  coverage: 0.4285883285
  edges_kept: null
  energy_final: 0.02615166227
  energy_increase_max: 0.0007808818618
  exploration_kicks: 0
  final_time: 150.0
  max_edge_length: null
  max_penetration: 0.001849490233
  min_separation: 0.3981505098
  n_alive: 20
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 0.008403859347
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.008918150657
positions:
- [2.405982, 1.670341]
- [2.600932, -2.116798]
- [4.050672, -3.494628]
- [3.623761, -3.220759]
- [4.056136, 3.499848]
- [3.24785, 2.919499]
- [3.236535, -2.896244]
- [2.365078, -1.680221]
- [2.184661, -1.218197]
- [4.503845, -3.710205]
- [4.517552, 3.71649]
- [2.583221, 2.166542]
- [1.984878, 0.263775]
- [2.06099, -0.738494]
- [2.00212, -0.243173]
- [3.637434, 3.233807]
- [2.090094, 0.752182]
- [2.139177, 1.257886]
- [2.910676, 2.535639]
- [2.898122, -2.531792]
