# A tiny sweep to try the machinery: 2 x 2 grid points x 2 controllers x 2 seeds, 22 s each.
name: smoke
scenario: ../paper/low_dynamic.yaml     # base scenario, relative to this file
controllers: [C1, C4]
seeds: 2                                # seeds per grid point and controller
seed: 7                                 # the sweep seed, from which each run's seed is derived
set: [duration=22]                      # overrides applied to every run
axes:                                   # the grid: the product of the axes
  - {key: wall.stiffness, values: [1000, 5000]}
  - {key: base.motion.forward_speed, range: {from: 0.1, to: 0.2, steps: 2}}
