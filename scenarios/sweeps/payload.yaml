# Nominal-model mismatch. The plant's tool carries a payload the controllers do not know of
# (robot.tool_extra_mass: its weight reaches the F/T sensor as if it were a contact force, and
# its inertia is missing from the nominal model), against a scale on every nominal link mass and
# inertia (nominal.mass_scale; 1 is UR's published set B, itself already unlike the plant's
# set A). High-dynamic base motion.
name: payload
scenario: ../paper/high_dynamic.yaml
controllers: [C1, C2, C3, C4]
seeds: 2
seed: 1
axes:
  - {key: robot.tool_extra_mass, values: [0, 0.5, 1, 2, 4]}  # kg
  - {key: nominal.mass_scale, values: [0.8, 1, 1.25]}
