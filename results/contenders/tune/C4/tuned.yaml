# C4 tuned by mmbench tune (docs/tuning.md): objective 1.2811366000720343 N against 8.032227311278536 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 152 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 44d27babb18d), MuJoCo 2.2.2
control:
  controller: C4
task_control:
  K_d: [1617, 1617, 1617, 200, 200, 200]
  D_d: [2.348, 2.348, 2.348, 0.8217, 0.8217, 0.8217]
task:
  K_f: [0, 15.86, 0, 0, 0, 0]
