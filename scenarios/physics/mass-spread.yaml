# yaml-language-server: $schema=../../renders/scenario.schema.json
# Fig. 4(c) with real mass variation: each robot's true mass is drawn from [0.5, 1.5] kg
# while every controller assumes the nominal 1 kg (F = m_nominal u): a model mismatch.
base: ../paper/fig4c-star-repulsion.yaml
robots:
  mass: {mean: 1.0, spread: 0.5}
  nominal_mass: 1.0
