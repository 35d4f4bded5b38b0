# yaml-language-server: $schema=../../renders/scenario.schema.json
# Paper Fig. 4(c): collision avoidance only, g_ij = r^-k1 (eq. 4) within δ = 2, k1 = 4.
# Same star, start and time as fig4b (its base).
base: fig4b-star-none.yaml
control:
  interactions:
    - {kind: repulsion, range: 2.0, exponent: 4, cutoff: hard}
