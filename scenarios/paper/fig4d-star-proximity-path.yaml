# yaml-language-server: $schema=../../renders/scenario.schema.json
# Paper Fig. 4(d): proximity maintenance only, g_ij = (ε - r)^-k2 (eq. 5) with ε = 10, k2 = 4,
# on a path graph: robot i keeps robots i-1 and i+1 within ε (no edge between 1 and N).
base: fig4b-star-none.yaml
control:
  interactions:
    - {kind: proximity, range: 10.0, band: 5.0, exponent: 4, graph: path}
