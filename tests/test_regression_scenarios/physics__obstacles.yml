# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: obstacles
seed: 3
duration: 120.0
final_time: 120.0
status: completed
robots: 24
removed: []
metrics:
  boundary_error_max: 7.269931353
  boundary_error_mean: 0.3347680831
  contacts: 68
  contacts_robot_obstacle: 68
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.6839857236
  edges_kept: null
  energy_final: 55.59839886
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 120.0
  max_edge_length: null
  max_penetration: 0.00096097519
  min_separation: 1.020816547
  n_alive: 24
  obstacle_clips: 0
  on_boundary_fraction: 0.9166666667
  phi_S: 52.92759612
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.6323630547
positions:
- [-9.121806, 4.205382]
- [-9.62023, -2.908318]
- [-7.436241, -6.634763]
- [3.655084, 9.308081]
- [-1.279401, 9.917819]
- [-7.538085, 6.640988]
- [-9.633846, 2.842055]
- [-9.931261, -1.48557]
- [-6.589771, -7.815893]
- [8.41719, -5.399158]
- [5.637751, 8.259284]
- [-3.364016, 9.417186]
- [-8.416914, 5.479721]
- [-8.409362, -5.553361]
- [1.308196, -9.914062]
- [2.616002, 0.780903]
- [0.91166, 9.958357]
- [-6.494266, 7.656449]
- [-9.943139, 1.418975]
- [-10.045254, -0.033755]
- [-9.080253, -4.260656]
- [-3.356718, -9.41979]
- [-1.3191, -9.912617]
- [6.562239, -7.545662]
