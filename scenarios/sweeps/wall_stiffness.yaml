# How each controller copes with the wall's stiffness. The paper admits its method degrades on
# soft environments; its own code's wall is the soft one (1e3 N/m). From that soft wall to a
# stiff one (1e6 N/m), three decades; the wall's damping stays the paper code's 100 N s/m.
# The high-dynamic base motion of the paper, everything else as in its scenario file.
name: wall_stiffness
scenario: ../paper/high_dynamic.yaml
controllers: [C1, C2, C3, C4]
seeds: 3
seed: 1
axes:
  - {key: wall.stiffness, values: [1000, 3000, 10000, 30000, 100000, 300000, 1000000]}  # N/m
