# C1 tuned by mmbench tune (docs/tuning.md): objective 0.2932218833192418 N against 0.9618883732701453 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 156 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 44d27babb18d), MuJoCo 2.2.2
control:
  controller: C1
task_control:
  K_d: [142.1, 142.1, 142.1, 93.39, 93.39, 93.39]
  D_d: [11.5, 11.5, 11.5, 0.1995, 0.1995, 0.1995]
  G_f2_bandwidth_scale: 3.031
  G_f1_bandwidth_scale: 1.99
task:
  K_f: [0, 15.82, 0, 0, 0, 0]
