# yaml-language-server: $schema=../../renders/scenario.schema.json
# Model mismatch: floor-friction.yaml (Fig. 4(c), bodies, floor friction μ = 0.05) with true
# masses drawn from [0.5, 3.5] kg while every controller assumes the nominal 1 kg
# (F = m_nominal u: robots.nominal_mass is fixed, so changing robots.mass changes the plant,
# not the controller). Effect shown: the floor holds a robot of mass m while 1 kg · u < μ m g,
# so heavier robots stick further from ∂S — final distance to ∂S grows with mass (rank
# correlation > 0.3) and the mean error exceeds the equal-mass run's
# (tests/test_physics_scenarios.py). Without floor friction or contact the default drive hides
# the mismatch: it runs at its top speed whatever the mass, and robots settle on ∂S anyway.
base: ../paper/fig4c-star-repulsion.yaml
name: mass-spread
duration: 150.0
physics:
  collisions: true
  ground_friction: 0.05
robots:
  mass: {mean: 2.0, spread: 1.5}
  nominal_mass: 1.0
render: {speed: 10.0, trails: 20.0, color_by: mass}   # final.png: each robot coloured by its true mass
