# yaml-language-server: $schema=../../renders/scenario.schema.json
# Fig. 4(e) with grippy robots: contact friction 1.5 between robots and Coulomb floor
# friction μ = 0.02 (robots slower than ~0.2 m/s under weak forces stick to the floor).
base: ../paper/fig4e-star-both.yaml
physics:
  ground_friction: 0.02
robots:
  friction: 1.5
