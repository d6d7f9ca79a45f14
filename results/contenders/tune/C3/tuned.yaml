# C3 tuned by mmbench tune (docs/tuning.md): objective 0.3048725207352464 N against 1.085077461827806 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 152 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 44d27babb18d), MuJoCo 2.2.2
control:
  controller: C3
task_control:
  K_d: [405.3, 405.3, 405.3, 56.16, 56.16, 56.16]
  D_d: [0.2, 0.2, 0.2, 4.872, 4.872, 4.872]
  G_f2_bandwidth_scale: 4
task:
  K_f: [0, 15.53, 0, 0, 0, 0]
