# The first scenario: the arm holds its start pose on a still base, no contact.
# Every value not given here takes its default (see the resolved copy a run writes).
name: hold
description: joint PD hold of the start pose for 5 s; base still, tool 0.4 m off the wall
duration: 5.0              # s
seed: 1
robot:
  scene: ../models/scene.xml
  nominal_urdf: ../models/ur5e_nominal.urdf
  # the start pose (docs/paper_facts.md#start-pose)
  initial_q: [0.6051, -1.5177, 2.1652, 2.4940, -0.6051, 0.0]   # rad
control:
  period: 0.008            # s, 125 Hz as in the paper
  controller: joint_pd
