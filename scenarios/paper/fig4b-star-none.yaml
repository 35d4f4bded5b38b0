# yaml-language-server: $schema=../../renders/scenario.schema.json
# Paper Fig. 4(b): a 40-robot team converging to the star-shaped boundary with no
# interactions, g_ij = 0 (Hsieh, Kumar & Chaimowicz 2008, §7). The star is not given in the
# paper; R0 = 14, A = 0.2, k = 5 has boundary length 107 m and smallest radius of curvature
# 2.13 m > δ = 2. Fig. 4(c)-(e) (fig4c/d/e-*.yaml) use this file as their base, so all four
# start from the same positions: 40 robots scattered outside the right half of the star,
# numbered by polar angle (so the path graph of (d) and (e) starts with every edge < ε = 10).
name: fig4b-star-none
seed: 0
duration: 300.0
physics:
  dt: 0.01
  collisions: true
control:
  damping: 1.0
  shape_gain: 1.0
  interactions: []
robots:
  count: 40
  radius: 0.3
  mass: 1.0
  friction: 0.5
  elasticity: 0.0
  start:
    kind: positions
    xy:
      - [2.11, -19.98]
      - [4.05, -17.86]
      - [4.76, -20.37]
      - [6.22, -18.15]
      - [7.68, -18.28]
      - [7.59, -16.13]
      - [9.28, -16.31]
      - [10.25, -17.53]
      - [11.87, -14.48]
      - [15.36, -13.39]
      - [14.01, -11.53]
      - [16.80, -10.71]
      - [16.64, -8.79]
      - [19.15, -8.48]
      - [18.11, -7.56]
      - [16.82, -6.05]
      - [19.51, -6.81]
      - [17.85, -4.96]
      - [20.37, -4.68]
      - [18.02, -2.32]
      - [20.60, -1.51]
      - [19.24, -0.39]
      - [20.79, 0.75]
      - [20.35, 2.88]
      - [20.08, 5.39]
      - [18.32, 5.91]
      - [17.03, 6.19]
      - [18.74, 7.70]
      - [17.39, 8.44]
      - [15.93, 7.96]
      - [16.26, 10.25]
      - [14.23, 10.60]
      - [15.34, 11.78]
      - [13.57, 13.06]
      - [12.91, 15.18]
      - [11.44, 15.17]
      - [4.11, 20.48]
      - [3.58, 18.09]
      - [3.06, 19.73]
      - [1.99, 19.15]
shape: {kind: star, center: [0.0, 0.0], radius: 14.0, amplitude: 0.2, lobes: 5, phase: 0.0}
record: {every: 0.1}
metrics: {tolerance: 0.1, speed_tolerance: 0.05}
render: {fps: 30, speed: 10.0, trails: 20.0}
