# The summary's findings: each one a finding of a folder below, stated in results/README.md's and
# the top README.md's Findings sections (`mmbench check-claims results --readme README.md`).
findings:
  - see: paper/claim-a
  - see: paper/c2-c3-high
  - see: paper/c1-c2-high
  - see: paper/claim-b
  - see: paper/ok-high
  - see: stress/imu-no-friction
  - see: stress/imu-stop-go-mae
  - see: stress/odometry-no-friction
  - see: stress/c1-friction
  - see: stress/c1-fast-gf1
  - see: stress/c4-no-friction
  - see: stress/realistic-no-friction
  - see: stress/realistic-friction
  - see: stress/sway-outside-the-law
  - see: contenders/ude-beats-standard-paper
  - see: contenders/sway-ok
  - see: contenders/c2-vs-c1-tuned
