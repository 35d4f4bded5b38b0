# swarm_pymunk formation golden, written by the formation_regression fixture.
# Regenerate: pytest <this test file> --force-regen   (then review the diff)
format: 1
scenario: image-mask
seed: 11
duration: 10.0
final_time: 10.0
status: completed
robots: 20
removed: []
metrics:
  boundary_error_max: 0.05475018089
  boundary_error_mean: 0.01806536306
  contacts: 3
  contacts_robot_obstacle: 0
  contacts_robot_robot: 3
  converged_time: null
  edges_kept: null
  energy_final: 0.02332461795
  energy_increase_max: 0.03840671837
  exploration_kicks: 0
  final_time: 10.0
  max_edge_length: null
  min_separation: 0.5901758385
  n_alive: 20
  on_boundary_fraction: 1.0
  phi_S: 0.01058469894
  proximity_clips: 0
  repulsion_clips: 0
  spacing_cv: 0.3629763664
positions:
- [-7.531148, -0.379286]
- [1.426037, -6.952323]
- [-6.766779, 6.879847]
- [-5.262887, -3.819852]
- [8.203701, 1.920845]
- [-6.598222, -2.129894]
- [3.577176, -5.434465]
- [-7.875163, 5.123869]
- [6.88835, -1.621541]
- [7.660926, 0.053245]
- [6.403824, -2.430084]
- [5.176859, -3.925549]
- [-8.204547, 1.72145]
- [-5.884808, 7.464724]
- [4.458437, -4.602407]
- [-1.17952, -7.086353]
- [-7.453678, 6.038798]
- [-2.363306, -6.279182]
- [5.827057, -3.202569]
- [-5.966364, -3.024313]
