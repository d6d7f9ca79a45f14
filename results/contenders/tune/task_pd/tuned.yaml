# task_pd tuned by mmbench tune (docs/tuning.md): objective 15.35 N against 17.91 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 156 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 3ab5878b84e1), MuJoCo 2.2.2
control:
  controller: task_pd
task_pd:
  kp: 2566
  kd: 536.6
  kp_rot: 5.188
  kd_rot: 0.3
