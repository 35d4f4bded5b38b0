# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest <this test file> --force-regen   (then review the diff)
format: 1
scenario: fig4e-star-both
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.6646559535
  boundary_error_mean: 0.09777868478
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  edges_kept: 1.0
  energy_final: 8.702159332
  energy_increase_max: 1.233135985
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: 7.799831067
  min_separation: 0.6775069317
  n_alive: 40
  on_boundary_fraction: 0.775
  phi_S: 1.749899112
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1292863086
positions:
- [-2.711748, -11.056061]
- [-1.337212, -12.5071]
- [-0.006685, -14.000234]
- [1.459019, -15.23447]
- [3.0912, -16.026134]
- [4.827023, -16.144631]
- [7.964163, -12.625521]
- [6.343403, -15.410725]
- [7.364088, -14.121378]
- [8.277793, -11.072086]
- [8.422125, -9.516338]
- [8.534943, -7.976753]
- [8.901019, -6.493796]
- [12.869172, -4.56258]
- [11.52568, -5.120394]
- [10.169584, -5.668739]
- [16.902242, -1.730632]
- [15.641476, -1.843332]
- [15.406613, -3.19064]
- [14.134588, -3.862052]
- [17.388126, -0.300018]
- [16.133562, 0.096974]
- [14.902288, 3.393601]
- [16.904816, 1.33743]
- [13.669338, 4.158262]
- [15.896184, 2.352948]
- [10.979875, 5.338835]
- [12.348751, 4.786436]
- [9.605974, 5.92486]
- [8.648698, 7.086172]
- [8.483729, 8.616262]
- [8.373066, 10.178597]
- [8.165243, 11.763275]
- [7.723698, 13.338978]
- [6.90556, 14.809206]
- [3.759006, 16.156738]
- [5.552475, 15.901611]
- [0.342346, 14.334161]
- [1.943537, 15.527837]
- [-1.025943, 12.875958]
