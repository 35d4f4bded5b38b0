# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest tests/test_regression_scenarios.py --force-regen   (then review the diff)
format: 1
scenario: fig4d-star-proximity-path
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.000954180228
  boundary_error_mean: 5.17311718e-05
  contacts: 477
  contacts_robot_obstacle: 0
  contacts_robot_robot: 477
  converged_time: 45.4
  edges_kept: 1.0
  energy_final: 0.01031448827
  energy_increase_max: 1.237396424
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: 5.785729521
  min_separation: 0.5850588587
  n_alive: 40
  on_boundary_fraction: 1.0
  phi_S: 1.198186161e-06
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.7433254665
positions:
- [3.193764, -16.016471]
- [3.785456, -16.120895]
- [4.3916, -16.131439]
- [5.559256, -15.83306]
- [6.085795, -15.527469]
- [4.991127, -16.035819]
- [7.304084, -14.154956]
- [6.547362, -15.141648]
- [6.972781, -14.65515]
- [8.428791, -9.393562]
- [8.784958, -7.091144]
- [9.185738, -6.427837]
- [13.97988, -3.960492]
- [15.844161, -2.427792]
- [14.985303, -3.265984]
- [14.504539, -3.624669]
- [15.435007, -2.868316]
- [16.689347, -0.845558]
- [16.199965, -1.942696]
- [16.487884, -1.412564]
- [16.790169, -0.253187]
- [16.663757, 0.937731]
- [16.149771, 2.019593]
- [15.785865, 2.496639]
- [16.781281, 0.348755]
- [16.447674, 1.498974]
- [14.919168, 3.318885]
- [15.372859, 2.927781]
- [14.434456, 3.672503]
- [13.904261, 4.005085]
- [9.017854, 6.644998]
- [10.380248, 5.606432]
- [9.418811, 6.198705]
- [8.136396, 11.84052]
- [6.02143, 15.571814]
- [6.495036, 15.191965]
- [5.492314, 15.86328]
- [4.914797, 16.054341]
- [4.31871, 16.135623]
- [3.713102, 16.112968]
