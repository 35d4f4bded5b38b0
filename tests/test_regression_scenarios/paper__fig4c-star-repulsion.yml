# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest <this test file> --force-regen   (then review the diff)
format: 1
scenario: fig4c-star-repulsion
seed: 0
duration: 60.0
final_time: 60.0
status: completed
robots: 40
removed: []
metrics:
  boundary_error_max: 0.6453363358
  boundary_error_mean: 0.07729941891
  contacts: 0
  contacts_robot_obstacle: 0
  contacts_robot_robot: 0
  converged_time: null
  edges_kept: null
  energy_final: 8.351522998
  energy_increase_max: 1.186432318
  exploration_kicks: 0
  final_time: 60.0
  max_edge_length: null
  min_separation: 0.6775069317
  n_alive: 40
  on_boundary_fraction: 0.85
  phi_S: 1.183158501
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.1278919124
positions:
- [-2.721625, -11.048374]
- [-1.344378, -12.498509]
- [-0.01672, -13.990127]
- [1.443187, -15.224023]
- [3.066464, -16.019384]
- [4.794503, -16.151832]
- [7.947605, -12.685459]
- [6.312399, -15.438827]
- [7.340034, -14.166531]
- [8.267986, -11.147428]
- [8.415604, -9.610147]
- [8.528307, -8.095181]
- [8.782096, -6.622231]
- [12.610035, -4.678113]
- [11.293388, -5.211677]
- [9.963222, -5.761642]
- [17.015419, -1.367315]
- [15.936436, -2.249711]
- [15.050274, -3.310703]
- [13.866325, -4.047323]
- [17.413537, 0.233495]
- [16.141781, -0.26149]
- [14.75278, 3.491198]
- [16.575405, 1.419056]
- [13.542861, 4.22926]
- [15.812989, 2.575959]
- [10.886357, 5.37719]
- [12.238983, 4.832713]
- [9.526219, 5.962854]
- [8.629874, 7.161767]
- [8.47869, 8.687314]
- [8.367336, 10.245947]
- [8.152832, 11.827718]
- [7.699966, 13.399415]
- [6.864814, 14.860361]
- [1.876055, 15.489697]
- [5.491387, 15.929223]
- [3.687406, 16.146945]
- [0.284521, 14.28078]
- [-1.078263, 12.814546]
