# parallel_fp tuned by mmbench tune (docs/tuning.md): objective 0.5584 N against 1.614 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 156 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 3ab5878b84e1), MuJoCo 2.2.2
control:
  controller: parallel_fp
parallel_fp:
  K_P: [2000, 2000, 2000, 3.145, 3.145, 3.145]
  D: [280.2, 280.2, 280.2, 0.2, 0.2, 0.2]
  K_F: 10.39
  K_I: 130
