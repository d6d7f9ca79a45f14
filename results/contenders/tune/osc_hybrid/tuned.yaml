# osc_hybrid tuned by mmbench tune (docs/tuning.md): objective 0.6628 N against 1.54 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 148 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 3ab5878b84e1), MuJoCo 2.2.2
control:
  controller: osc_hybrid
osc_hybrid:
  motion_stiffness_task: [142.7, 142.7, 142.7, 16.45, 16.45, 16.45]
  motion_damping_ratio_task: [1.231, 1.231, 1.231, 1.231, 1.231, 1.231]
  contact_wrench_stiffness_task: 6.341
  contact_wrench_integral_task: 200
  contact_damping_task: 33.56
