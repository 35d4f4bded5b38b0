# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4e-star-both
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.0007309764118
  boundary_error_mean: 5.445990729e-05
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: 44.8
  coverage: 0.5247384901
  edges_kept: 1.0
  energy_final: 0.01092700749
  energy_increase_max: 2.247817618
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: 5.970748693
  max_penetration: 0.0
  min_separation: 0.7488793021
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 1.0
  phi_S: 9.375710364e-07
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1876758441
positions:
- [1.955824, -24.693605]
- [0.417508, -23.405956]
- [3.671975, -25.733186]
- [5.568626, -26.385775]
- [7.576959, -26.46518]
- [9.479755, -25.834959]
- [11.042182, -24.57784]
- [12.181282, -22.927421]
- [12.949512, -21.073404]
- [13.429971, -19.127224]
- [13.70776, -17.125803]
- [13.990056, -13.704282]
- [15.313465, -10.327043]
- [18.829315, -8.452371]
- [20.694374, -7.668703]
- [25.680237, -4.383736]
- [22.488203, -6.781389]
- [24.176392, -5.706825]
- [27.526566, -0.880197]
- [26.864137, -2.769281]
- [27.480063, 1.129527]
- [26.736028, 2.994093]
- [25.49841, 4.572677]
- [23.966055, 5.858958]
- [22.260242, 6.905633]
- [20.453341, 7.775484]
- [18.488243, 8.59111]
- [16.418802, 9.535768]
- [14.233344, 12.268845]
- [13.736521, 16.828019]
- [13.48277, 18.828961]
- [13.038743, 20.782511]
- [12.318324, 22.658527]
- [11.240925, 24.348109]
- [9.743934, 25.678806]
- [7.872173, 26.417421]
- [3.943644, 25.859254]
- [2.204665, 24.870553]
- [5.860644, 26.437952]
- [0.643208, 23.615398]
