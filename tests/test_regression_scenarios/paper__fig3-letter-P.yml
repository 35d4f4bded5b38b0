# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest <this test file> --force-regen   (then review the diff)
format: 1
scenario: fig3-letter-P
seed: 3
duration: 10.0
final_time: 10.0
status: completed
robots: 30
removed: []
metrics:
  boundary_error_max: 0.7693721645
  boundary_error_mean: 0.03379590594
  contacts: 5
  contacts_robot_obstacle: 0
  contacts_robot_robot: 5
  converged_time: null
  edges_kept: null
  energy_final: 0.2393028144
  energy_increase_max: 0.03363630521
  exploration_kicks: 0
  final_time: 10.0
  max_edge_length: null
  min_separation: 0.5919539686
  n_alive: 30
  on_boundary_fraction: 0.9666666667
  phi_S: 0.190813808
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.3970400621
positions:
- [-5.161569, -4.212011]
- [2.554517, 1.649031]
- [-5.162017, -1.073937]
- [-3.007375, -4.804718]
- [-1.79898, -1.570296]
- [-2.218763, 0.262369]
- [-0.876079, 0.272107]
- [2.691056, 7.472252]
- [-2.997779, 2.317879]
- [1.036882, 0.418267]
- [-5.165911, 7.567705]
- [-2.996189, -2.885801]
- [-0.44286, 6.217285]
- [-5.166106, 3.311441]
- [-2.990934, -6.532243]
- [-3.003909, 3.340169]
- [1.295073, -1.452629]
- [2.854605, 2.676733]
- [2.176982, 5.312063]
- [-0.186734, -1.575055]
- [3.544419, -0.567154]
- [1.918222, 0.881297]
- [0.076622, 0.215286]
- [-1.527949, -0.283753]
- [-2.997351, 4.546857]
- [2.407658, -1.171039]
- [5.059049, 1.98838]
- [1.231533, 7.885213]
- [2.699781, 4.434994]
- [-2.999987, 5.738443]
