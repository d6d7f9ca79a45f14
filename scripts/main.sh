#!/usr/bin/env bash
# The main job on the built-in default: install, build, run the paper's ablation (2 scenarios x
# C1-C4 x 10 seeds) into out/ablation, print its table, plot it (out/ablation/figures) and
# check the paper's claims on it.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
./build/mmbench ablation --out out/ablation --force "$@"  # replaces an earlier run's
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 scripts/plot_ablation.py out/ablation
fi
./build/mmbench check-claims out/ablation ||
  echo "Some of the paper's claims do not reproduce; results/paper/README.md says why."
