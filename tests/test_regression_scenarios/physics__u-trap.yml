# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: u-trap
seed: 3
duration: 200.0
final_time: 200.0
status: completed
robots: 12
removed: []
metrics:
  boundary_error_max: 9.076226387
  boundary_error_mean: 4.4847342
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.2537515071
  edges_kept: null
  energy_final: 502.9805222
  energy_increase_max: 0.03715351891
  exploration_kicks: 0
  final_time: 200.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.6804097957
  n_alive: 12
  obstacle_clips: 0
  on_boundary_fraction: 0.5
  phi_S: 482.7439648
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.3278766467
positions:
- [3.399275, -5.101718]
- [2.087583, -1.320602]
- [2.552902, -3.279075]
- [-6.901188, -2.578277]
- [-6.877931, -1.482382]
- [-6.889503, -0.50059]
- [-6.889503, 0.50059]
- [-6.877931, 1.482382]
- [-6.901188, 2.578277]
- [2.552902, 3.279075]
- [2.087583, 1.320602]
- [3.399275, 5.101718]
