# yaml-language-server: $schema=../../renders/scenario.schema.json
# Showcase: the 55 robots of Fig. 7 draw every stroke of "G" (the letter on its own, from
# the same uniform start), with repulsion range: auto: δ from the letter's outline length and
# N (swarm_pymunk.laws.autorange), so the robots spread over the whole outline, holes included,
# instead of stopping δ = 0.75 m apart near where they land. The five letters G, R, A, S, P:
# scenarios/showcase/grasp-*.yaml; the picture: renders/showcase/grasp-auto.png.
base: ../paper/fig7-GRASP.yaml
name: grasp-G
duration: 60.0
control:
  interactions:
    - {kind: repulsion, range: auto, exponent: 4}
shape: {kind: text, text: G, height: 22.0, center: [0.0, 0.0]}
schedule: []
