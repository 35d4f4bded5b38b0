# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4e-odometry
seed: 0
duration: 30.0
final_time: 30.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 6.490686031
  boundary_error_max_belief: 6.3626038
  boundary_error_mean: 0.971436493
  boundary_error_mean_belief: 0.9582123484
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  coverage: 0.2530604378
  edges_kept: 1.0
  energy_final: 200.0265077
  energy_increase_max: 0.0
  exploration_kicks: 0
  final_time: 30.0
  localisation_error_max: 0.6715289487
  localisation_error_mean: 0.2139269029
  max_edge_length: 5.313810576
  max_penetration: 0.0
  min_separation: 1.14372249
  n_alive: 40
  obstacle_clips: 0
  on_boundary_fraction: 0.5
  phi_S: 195.1105139
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.4244526577
positions:
- [2.582817, -25.616182]
- [4.838557, -26.592062]
- [3.851473, -25.301978]
- [6.437485, -26.531196]
- [8.303686, -26.279243]
- [9.834567, -25.601112]
- [12.173813, -22.591588]
- [11.151308, -24.385847]
- [12.867778, -23.672439]
- [13.267546, -21.452174]
- [16.473539, -19.527992]
- [16.057867, -15.982704]
- [20.569844, -14.753252]
- [22.313984, -10.137157]
- [24.915075, -7.719343]
- [23.686965, -6.078564]
- [25.15959, -5.0042]
- [26.259792, -3.752745]
- [27.056292, -2.361398]
- [27.64663, -0.883527]
- [27.577546, 0.680855]
- [27.314022, 2.215842]
- [26.43581, 3.565181]
- [25.292734, 4.860573]
- [23.775131, 6.004953]
- [24.572504, 8.372336]
- [20.772867, 9.79077]
- [18.479223, 14.584075]
- [18.434927, 17.750258]
- [16.757805, 20.186806]
- [13.055971, 20.858114]
- [12.361018, 22.379788]
- [11.587266, 23.842676]
- [10.590027, 25.043871]
- [9.357603, 25.964565]
- [7.927287, 26.458177]
- [6.420035, 26.57333]
- [4.901857, 26.169854]
- [3.117478, 24.901757]
- [3.475372, 26.201354]
