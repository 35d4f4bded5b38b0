# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: floor-friction
seed: 0
duration: 150.0
final_time: 150.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.6536063022
  boundary_error_mean: 0.1605862651
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.3406346552
  edges_kept: null
  energy_final: 8.449790108
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 150.0
  max_edge_length: null
  max_penetration: 0.0
  min_separation: 1.136363578
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 0.425
  phi_S: 2.543526733
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.4913603438
positions:
- [2.759995, -25.282726]
- [4.05242, -26.209608]
- [5.354541, -25.952435]
- [6.544748, -26.716918]
- [8.231945, -26.520611]
- [9.916105, -25.736615]
- [11.483125, -23.529765]
- [11.230288, -24.912652]
- [12.554292, -22.559739]
- [13.043348, -20.974593]
- [13.469147, -19.206857]
- [13.832552, -16.351345]
- [16.498327, -9.618729]
- [21.731011, -7.240061]
- [24.388517, -6.360597]
- [23.73126, -5.408235]
- [25.579129, -4.609264]
- [26.635175, -3.304377]
- [27.508119, -2.197244]
- [27.686688, -0.78147]
- [27.538678, 0.907652]
- [27.262953, 2.277181]
- [26.653497, 3.550103]
- [25.596727, 4.545084]
- [24.283789, 5.452182]
- [23.063472, 6.504148]
- [20.758189, 7.69798]
- [14.305034, 12.481928]
- [13.769354, 17.040164]
- [13.484306, 19.063427]
- [12.944749, 20.579116]
- [12.671107, 22.074835]
- [11.91792, 23.708963]
- [10.721337, 24.610739]
- [9.691866, 25.647459]
- [8.096313, 26.545249]
- [6.507441, 26.462394]
- [5.136398, 26.470744]
- [3.920336, 25.624699]
- [2.436013, 25.120328]
