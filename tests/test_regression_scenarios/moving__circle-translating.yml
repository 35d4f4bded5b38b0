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
  boundary_error_max: 0.1428181395
  boundary_error_mean: 0.07312837891
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.4378051016
  edges_kept: null
  energy_final: 0.3245966621
  energy_increase_max: 33.05232807
  exploration_kicks: 0
  final_time: 40.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 0.4908369864
  n_alive: 16
  obstacle_clips: 0
  on_boundary_fraction: 0.625
  phi_S: 0.1114763543
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.8846780125
positions:
- [6.934229, 0.307323]
- [3.098996, -2.884914]
- [2.044058, -2.387747]
- [2.532293, -2.677191]
- [1.170087, 1.186716]
- [5.706114, -2.433263]
- [2.886998, 2.806567]
- [0.890104, 0.102356]
- [2.193377, 2.431063]
- [1.626051, -2.003685]
- [0.898734, -0.509369]
- [1.798281, 2.089298]
- [1.054999, -1.063139]
- [1.448535, 1.698048]
- [0.98252, 0.716355]
- [1.294562, -1.554007]
