# C2 tuned by mmbench tune (docs/tuning.md): objective 0.28304101444137625 N against 0.9800267475454159 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 152 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 44d27babb18d), MuJoCo 2.2.2
control:
  controller: C2
task_control:
  K_d: [167.4, 167.4, 167.4, 10.02, 10.02, 10.02]
  D_d: [7.653, 7.653, 7.653, 4.328, 4.328, 4.328]
  G_f2_bandwidth_scale: 2.514
task:
  K_f: [0, 15.33, 0, 0, 0, 0]
