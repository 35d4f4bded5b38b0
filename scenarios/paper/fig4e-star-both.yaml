# yaml-language-server: $schema=../../renders/scenario.schema.json
# Paper Fig. 4(e): collision avoidance and proximity maintenance together (the sum of eq. 4
# and eq. 5): δ = 2, ε = 10, k1 = k2 = 4, path graph. Same star, start and time as fig4b.
base: fig4b-star-none.yaml
control:
  interactions:
    - {kind: repulsion, range: 2.0, exponent: 4, cutoff: hard}
    - {kind: proximity, range: 10.0, band: 5.0, exponent: 4, graph: path}
