# admittance tuned by mmbench tune (docs/tuning.md): objective 0.7459 N against 0.8756 N at the published values,
# over 4 runs of low_dynamic, high_dynamic at training seeds 1000001-1000002; 40 evaluations, 156 runs of a budget of 160, seed 1
# mmbench 0.1.0 (git 3ab5878b84e1), MuJoCo 2.2.2
control:
  controller: admittance
admittance:
  stiffness: [96.46, 96.46, 96.46, 2.362, 2.362, 2.362]
  mass: [2, 2, 2, 1.95, 1.95, 1.95]
  damping_ratio: [0.4274, 0.4274, 0.4274, 0.4274, 0.4274, 0.4274]
  force_damping: [51.16, 51.16, 51.16, 8, 8, 8]
