# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest <this test file> --force-regen   (then review the diff)
format: 1
scenario: fig4b-star-none
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 5.469077522e-05
  boundary_error_mean: 7.525802806e-06
  contacts: 470
  contacts_robot_obstacle: 0
  contacts_robot_robot: 470
  converged_time: 45.6
  edges_kept: null
  energy_final: 2.29548503e-08
  energy_increase_max: 1.192544502
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  min_separation: 0.5850588587
  n_alive: 40
  on_boundary_fraction: 1.0
  phi_S: 1.04106026e-08
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.6832877008
positions:
- [3.201375, -16.018377]
- [3.794522, -16.121791]
- [4.400466, -16.130824]
- [5.008933, -16.031217]
- [6.094244, -15.521491]
- [5.576402, -15.825028]
- [7.286385, -14.185276]
- [6.555039, -15.134109]
- [6.951434, -14.683558]
- [8.438058, -9.265824]
- [8.783606, -7.094565]
- [9.114281, -6.512943]
- [13.999287, -3.948939]
- [15.843794, -2.428264]
- [14.984994, -3.26623]
- [14.504233, -3.624885]
- [15.434641, -2.86867]
- [16.689234, -0.846012]
- [16.199701, -1.94308]
- [16.487664, -1.413048]
- [16.790126, -0.253455]
- [16.66387, 0.937272]
- [16.150115, 2.019071]
- [15.786274, 2.496164]
- [16.781328, 0.348431]
- [16.447997, 1.498338]
- [14.919771, 3.318394]
- [15.373465, 2.927215]
- [14.435159, 3.672023]
- [13.927398, 3.991561]
- [8.984776, 6.695416]
- [10.381386, 5.605892]
- [9.489157, 6.138939]
- [8.095948, 12.03059]
- [6.571426, 15.117881]
- [5.535939, 15.84379]
- [6.094235, 15.521497]
- [4.948819, 16.046325]
- [4.324187, 16.135362]
- [3.700858, 16.111491]
