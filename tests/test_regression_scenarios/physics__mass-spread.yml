# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: mass-spread
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.6218652915
  boundary_error_mean: 0.09650341086
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  edges_kept: null
  energy_final: 8.244433189
  energy_increase_max: 6.354557135
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  min_separation: 0.6332499224
  n_alive: 40
  on_boundary_fraction: 0.8
  phi_S: 1.677885295
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1258965246
positions:
- [-1.37162, -12.465878]
- [-2.756893, -11.021089]
- [1.407548, -15.199766]
- [-0.044212, -13.962631]
- [4.750294, -16.159462]
- [3.024159, -16.006747]
- [7.935521, -12.726494]
- [6.277997, -15.467468]
- [7.318334, -14.20489]
- [8.2623, -11.18706]
- [8.413407, -9.644442]
- [8.524601, -8.118635]
- [8.797588, -6.630889]
- [11.369027, -5.182684]
- [9.998934, -5.747009]
- [15.207545, -3.089483]
- [12.729756, -4.620066]
- [14.036531, -3.958197]
- [17.367055, -0.612954]
- [16.076846, -0.734306]
- [16.335024, -2.171402]
- [15.963547, 1.262777]
- [16.051093, 2.622473]
- [17.212896, 0.908227]
- [13.588843, 4.208083]
- [14.813152, 3.393232]
- [9.469644, 6.003636]
- [12.241764, 4.829949]
- [10.852832, 5.390307]
- [8.617846, 7.263465]
- [8.355239, 10.379006]
- [8.469499, 8.807292]
- [8.124196, 11.967497]
- [7.6436, 13.536362]
- [6.769073, 14.975434]
- [3.549912, 16.126106]
- [5.35536, 15.985408]
- [1.765782, 15.425634]
- [0.190445, 14.191702]
- [-1.160428, 12.717572]
