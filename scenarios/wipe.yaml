# Wall wiping on the paper's timeline (docs/paper_facts.md#timeline) with the base driving forward
# at 0.2 m/s: free motion 10-20 s, the tool pressing the wall 20-50 s (5, 10, 5 N) while wiping
# a sinusoid in z, release 50-55 s, full motion control to the end.
name: wipe
description: straight drive along a compliant wall, motion/force mode 20-50 s
duration: 65.0             # s
seed: 1
robot:
  scene: ../models/scene.xml
  nominal_urdf: ../models/ur5e_nominal.urdf
control:
  controller: C1
base:
  motion:
    start_time: 10.0       # s
    forward_speed: 0.2     # m/s, the paper
wall:
  # compliant: the force loop is stable at K_f = 5 (docs/paper_facts.md#force-loop-stability)
  stiffness: 5000.0        # N/m
  damping: 50.0            # N s/m
