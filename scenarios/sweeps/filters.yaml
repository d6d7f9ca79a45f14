# The estimators' filters (docs/paper_facts.md#filters): the bandwidth of the feedback UDE's
# low-pass G_f2 (scale 1: 6 rad/s on the forces, 3 rad/s on the moments, the paper's), from a
# quarter to four times it, against the G_f1 factor: 1 is the theory's unit-DC filter, 3 the
# paper's printed 108 s/(s^2 + 8.485 s + 36). G_f1 enters C1 only; C2 and C3 repeat across the
# factor, which shows the runs' independence. C4 has neither filter. High-dynamic base motion.
name: filters
scenario: ../paper/high_dynamic.yaml
controllers: [C1, C2, C3]
seeds: 3
seed: 1
axes:
  - {key: task_control.G_f2_bandwidth_scale, values: [0.25, 0.5, 1, 2, 4]}
  - {key: task_control.G_f1_factor, values: [1, 3]}
